#include "model_params.hpp"

namespace sphlua::lua {

ModelParams read_params(OptionReader& t, const std::vector<ParamSpec>& schema, const std::string& who) {
  ModelParams p;
  for (const auto& s : schema) {
    if (!s.words.empty()) {
      const std::vector<std::string> words(s.words.begin(), s.words.end());
      if (auto w = t.one_of(s.key, words)) p.words[s.key] = *w;
    } else if (auto v = t.number(s.key)) {
      p.numbers[s.key] = *v;
    }
  }
  try {
    check_params(schema, p, who);
  } catch (const ParamError& e) {
    if (!e.missing) t.fail(e.key.c_str(), e.reason);
    for (const auto& s : schema)
      if (e.key == s.key)
        throw OptionError("missing required " + t.name(s.key) + " (a number " + range_text(s) + ", " + s.units + ")");
    throw;
  }
  return p;
}

}  // namespace sphlua::lua
