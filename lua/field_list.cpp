// Markdown, so that docs/fields.md is this output under a heading
// (tools/reference_docs writes it; a test checks the two agree).
#include "field_list.hpp"

#include <string>

#include "api/simulation.hpp"

namespace sphlua::lua {

namespace {
std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + ("`" + x + "`");
  return s;
}
}  // namespace

void print_field_list(std::ostream& out) {
  const auto all = field_catalogue();
  out << "| name | kind | units | meaning | allocated with | scalar names (s:max, s:values, output.fields) | in snapshots by default |\n"
         "|---|---|---|---|---|---|---|\n";
  for (const bool stored : {true, false})
    for (const auto& f : all) {
      if (f.stored != stored) continue;
      out << "| `" << f.name << "` | " << (f.stored ? f.storage : "derived") << " | " << f.units << " | " << f.meaning
          << " | " << f.effect << " | " << (f.scalars.empty() ? "(not offered)" : joined(f.scalars)) << " | "
          << joined(f.in_snapshots) << " |\n";
    }
}

}  // namespace sphlua::lua
