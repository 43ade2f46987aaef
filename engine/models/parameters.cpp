#include "models/parameters.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace sphlua {

namespace {
// The shortest text that reads back as v, as the Lua layer prints numbers.
std::string num(double v) { return fmt::format("{}", v); }
}  // namespace

double ModelParams::number(const std::string& key) const {
  const auto it = numbers.find(key);
  if (it == numbers.end()) throw std::logic_error("model parameter '" + key + "' read before it was checked");
  return it->second;
}

const std::string& ModelParams::word(const std::string& key) const {
  const auto it = words.find(key);
  if (it == words.end()) throw std::logic_error("model parameter '" + key + "' read before it was checked");
  return it->second;
}

namespace {
ParamSpec named(const char* key, const char* units, const char* meaning) {
  ParamSpec s;
  s.key = key;
  s.units = units;
  s.meaning = meaning;
  return s;
}
}  // namespace

ParamSpec positive(const char* key, const char* units, const char* meaning, std::optional<double> fallback) {
  ParamSpec s = named(key, units, meaning);
  s.lo = 0;
  s.lo_open = true;
  s.fallback = fallback;
  return s;
}
ParamSpec non_negative(const char* key, const char* units, const char* meaning, std::optional<double> fallback) {
  ParamSpec s = named(key, units, meaning);
  s.lo = 0;
  s.fallback = fallback;
  return s;
}
ParamSpec above(double lo, const char* key, const char* units, const char* meaning, std::optional<double> fallback) {
  ParamSpec s = named(key, units, meaning);
  s.lo = lo;
  s.lo_open = true;
  s.fallback = fallback;
  return s;
}
ParamSpec at_least(double lo, const char* key, const char* units, const char* meaning, std::optional<double> fallback) {
  ParamSpec s = named(key, units, meaning);
  s.lo = lo;
  s.fallback = fallback;
  return s;
}
ParamSpec one_of(const char* key, const char* meaning, std::vector<const char*> words) {
  ParamSpec s = named(key, "-", meaning);
  s.words = std::move(words);
  return s;
}

ParamSpec plausible(ParamSpec spec, Plausible band) {
  spec.plausible = band;
  return spec;
}

namespace {
}  // namespace

std::string short_number(double v) {
  std::string t = fmt::format("{:.3g}", v);
  const auto e = t.find('e');
  if (e == std::string::npos) return t;
  std::string exponent = t.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, exponent[0] == '+' || exponent[0] == '-' ? 1 : 0);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return t.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

namespace {

struct Slip {
  const char* unit;
  double factor;  // SI value = deck value x factor, had the deck meant this unit
};
std::vector<Slip> slips_of(const std::string& units) {
  if (units == "Pa") return {{"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}};
  if (units == "kg/m^3") return {{"g/cm^3", 1e3}};
  if (units == "m/s") return {{"km/s", 1e3}};
  return {};
}
}  // namespace

std::string band_text(const Plausible& band, const char* units) {
  return short_number(band.lo) + " " + units + " to " + short_number(band.hi) + " " + units;
}

std::string implausibility(const std::string& key, const char* units, const Plausible& band, double v) {
  if (v >= band.lo && v <= band.hi) return {};
  std::string text = key + " = " + num(v) + " " + units + " is " + (v < band.lo ? "below " : "above ") + band.of + " (" +
                     band_text(band, units) + ")";
  const Slip* meant = nullptr;
  double nearest = 0;
  const auto slips = slips_of(units);
  if (v > 0 && v < band.lo)
    for (const Slip& s : slips) {
      const double si = v * s.factor;
      const double distance = std::abs(std::log(si / band.typical));
      if (si >= band.lo && si <= band.hi && (!meant || distance < nearest)) {
        meant = &s;
        nearest = distance;
      }
    }
  if (meant) text += std::string("; is it in ") + meant->unit + "?";
  return text + " (the deck's units are SI)";
}

std::vector<std::string> implausible_params(const std::vector<ParamSpec>& schema, const ModelParams& p) {
  std::vector<std::string> out;
  for (const auto& s : schema) {
    if (!s.plausible || !s.words.empty()) continue;
    const auto it = p.numbers.find(s.key);
    if (it == p.numbers.end()) continue;
    if (std::string w = implausibility(s.key, s.units, *s.plausible, it->second); !w.empty()) out.push_back(std::move(w));
  }
  return out;
}

std::string range_text(const ParamSpec& s) {
  if (!s.words.empty()) {
    std::string t = "one of ";
    for (std::size_t k = 0; k < s.words.size(); ++k) t += (k ? ", '" : "'") + std::string(s.words[k]) + "'";
    return t;
  }
  const bool lo = std::isfinite(s.lo), hi = std::isfinite(s.hi);
  if (lo && hi)
    return "in " + std::string(s.lo_open ? "(" : "[") + num(s.lo) + ", " + num(s.hi) + (s.hi_open ? ")" : "]");
  if (lo) return (s.lo_open ? "> " : ">= ") + num(s.lo);
  if (hi) return (s.hi_open ? "< " : "<= ") + num(s.hi);
  return "any finite number";
}

void check_params(const std::vector<ParamSpec>& schema, ModelParams& p, const std::string& who) {
  auto spec = [&](const std::string& key) -> const ParamSpec& {
    for (const auto& c : schema)
      if (key == c.key) return c;
    throw ParamError(who, key, "is not a parameter of this model");
  };
  for (const auto& [key, v] : p.numbers) {
    const ParamSpec& s = spec(key);
    if (!s.words.empty()) throw ParamError(who, key, "must be " + range_text(s) + ", got " + num(v));
    const bool ok = std::isfinite(v) && (s.lo_open ? v > s.lo : v >= s.lo) && (s.hi_open ? v < s.hi : v <= s.hi);
    if (!ok) throw ParamError(who, key, "must be " + range_text(s) + ", got " + num(v));
  }
  for (const auto& [key, w] : p.words) {
    const ParamSpec& s = spec(key);
    if (s.words.empty()) throw ParamError(who, key, "must be a number " + range_text(s) + ", got '" + w + "'");
    bool known = false;
    for (const char* c : s.words) known = known || w == c;
    if (!known) throw ParamError(who, key, "must be " + range_text(s) + ", got '" + w + "'");
  }
  for (const auto& s : schema) {
    if (p.has(s.key)) continue;
    if (!s.words.empty()) p.words[s.key] = s.words.front();
    else if (s.fallback) p.numbers[s.key] = *s.fallback;
    else throw ParamError(who, s.key, "(a number " + range_text(s) + ", " + s.units + ") is required", true);
  }
}

}  // namespace sphlua
