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

// The values a parameter plausibly takes, wider than any real material's
// but narrower than its valid range: outside it a value is accepted and the
// deck is warned, as a unit slip is the likely cause (mu = 80 meant in GPa,
// rho0 = 7.85 in g/cm^3).
struct Plausible {
  double lo, hi;    // the band, bounds included
  double typical;   // a representative value: the unit slip guessed is the one that brings the value nearest it
  const char* of;   // what the band is of: "any solid's shear modulus"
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
  std::optional<Plausible> plausible;     // none: every valid value is plausible
};

// Number parameters by the shape of their range.
ParamSpec positive(const char* key, const char* units, const char* meaning, std::optional<double> fallback = {});
ParamSpec non_negative(const char* key, const char* units, const char* meaning, std::optional<double> fallback = {});
ParamSpec above(double lo, const char* key, const char* units, const char* meaning, std::optional<double> fallback = {});
ParamSpec at_least(double lo, const char* key, const char* units, const char* meaning, std::optional<double> fallback = {});
ParamSpec one_of(const char* key, const char* meaning, std::vector<const char*> words);
// The spec with its plausible band.
ParamSpec plausible(ParamSpec spec, Plausible band);

// "" when v lies in the band, else the warning: "mu = 80 Pa is below any
// solid's shear modulus (1e5 Pa to 1e13 Pa); is it in GPa? (the deck's units
// are SI)". The unit guessed is a multiple of `units` (kPa, MPa, GPa of Pa;
// g/cm^3 of kg/m^3; km/s of m/s) that brings v into the band, nearest its
// typical value.
std::string implausibility(const std::string& key, const char* units, const Plausible& band, double v);
// The warnings of those of p's numbers that lie outside their spec's band.
std::vector<std::string> implausible_params(const std::vector<ParamSpec>& schema, const ModelParams& p);
// "1e5 Pa to 1e13 Pa": a band as the docs and warnings state it.
std::string band_text(const Plausible& band, const char* units);
// 1e5 -> "1e5", 1.013e5 -> "1.01e5", 0.5 -> "0.5": three figures, short.
std::string short_number(double v);

// The bands of a solid, the material of every strength model but "none"
// (models/registry.hpp): its reference density, and its shear wave speed
// sqrt(mu / rho0), which a unit slip in rho0 or mu moves out of any solid's
// (diamond's is 1.3e4 m/s) even where each lies in its own band.
inline constexpr Plausible kShearModulus{1e5, 1e13, 5e10, "any solid's shear modulus"};
inline constexpr Plausible kYieldStress{1e3, 1e11, 3e8, "any solid's yield stress"};
inline constexpr Plausible kSolidDensity{1.0, 1e6, 5e3, "a solid's density"};
inline constexpr Plausible kSolidShearWaveSpeed{1.0, 2e4, 3e3, "any solid's shear wave speed"};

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
