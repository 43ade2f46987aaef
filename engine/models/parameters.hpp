// The parameters of a material model or an optional pass as a deck gives
// them, and what a model declares of each: key, units, meaning, range,
// default or the words it may take. The Lua reader, the engine's checks,
// the error messages and the docs' option tables all read these
// declarations (models/registry.hpp); a range is checked in one place,
// check_params().
#pragma once
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphlua {

struct ModelParams {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> words;
  // The value of a checked parameter (check_params() filled the defaults).
  double number(const std::string& key) const;
  const std::string& word(const std::string& key) const;
  bool has(const std::string& key) const { return numbers.count(key) || words.count(key); }
};

struct ParamSpec {
  const char* key = "";
  const char* units = "";
  const char* meaning = "";
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;  // > lo instead of >= lo; < hi instead of <= hi
  std::optional<double> fallback;         // the default; none: the deck must give it
  std::vector<const char*> words;         // a word parameter's choices (empty: a number); the first is the default
};

// Number parameters by the shape of their range.
ParamSpec positive(const char* key, const char* units, const char* meaning, std::optional<double> fallback = {});
ParamSpec non_negative(const char* key, const char* units, const char* meaning, std::optional<double> fallback = {});
ParamSpec above(double lo, const char* key, const char* units, const char* meaning, std::optional<double> fallback = {});
ParamSpec at_least(double lo, const char* key, const char* units, const char* meaning, std::optional<double> fallback = {});
ParamSpec one_of(const char* key, const char* meaning, std::vector<const char*> words);

// A parameter the deck got wrong: `key` names it (the deck option is the
// model's table and this key), `reason` says what is wrong with it
// ("must be > 0, got -1"), `missing` when it was not given at all.
struct ParamError : std::runtime_error {
  ParamError(const std::string& who, std::string k, std::string why, bool absent = false)
      : std::runtime_error(who + ": " + k + " " + why), key(std::move(k)), reason(std::move(why)), missing(absent) {}
  std::string key, reason;
  bool missing;
};

// Checks p against schema and fills the defaults: every required key given,
// every number finite and in its range, every word among its choices, no key
// the schema does not know. Throws ParamError naming the key ("who" opens
// its message: "material 'steel', linear EOS").
void check_params(const std::vector<ParamSpec>& schema, ModelParams& p, const std::string& who);

// "> 0", "in [0, 1)", "one of 'linear', 'cubic'": the range as the docs and messages state it.
std::string range_text(const ParamSpec& s);

// A material's temperature scale, T = T_room + e / cv, for the strength
// models that define one (StrengthModel::thermal).
struct Thermal {
  double cv;
  double T_room;
};

}  // namespace sphlua
