// Johnson & Cook (1983): Y = (A + B eps_p^n) (1 + C ln(epsdot / epsdot0)) (1 - T*^m),
// T* = (T - T_room) / (T_melt - T_room), T = T_room + e / cv (thermal
// softening only with a heat capacity cv > 0).
#pragma once
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "materials/strength.hpp"
#include "models/parameters.hpp"

namespace sphlua {

struct JohnsonCookStrength {
  static constexpr const char* kind = "johnson-cook";
  static constexpr const char* title = "Johnson-Cook";
  static constexpr const char* summary = "strain, strain-rate and thermal softening of the yield stress";
  static std::vector<ParamSpec> params() {
    return {plausible(positive("mu", "Pa", "shear modulus"), kShearModulus),
            plausible(positive("A", "Pa", "yield stress at zero plastic strain"), kYieldStress),
            non_negative("B", "Pa", "strain hardening coefficient"),
            positive("n", "-", "strain hardening exponent"),
            non_negative("C", "-", "strain-rate coefficient", 0.0),
            positive("epsdot0", "1/s", "reference strain rate", 1.0),
            positive("m", "-", "thermal softening exponent", 1.0),
            positive("T_room", "K", "room temperature", 293.0),
            non_negative("T_melt", "K", "melting temperature (needed when cv > 0)", 0.0),
            non_negative("cv", "J/(kg K)", "specific heat; 0: no thermal softening", 0.0)};
  }
  static std::string check(const ModelParams& p, std::string* key) {
    if (!(p.number("cv") > 0)) return {};
    *key = "T_melt";
    if (p.number("T_melt") == 0) return "is required: thermal softening is on (cv > 0)";
    if (!(p.number("T_melt") > p.number("T_room")))
      return "must exceed T_room (" + number(p.number("T_room")) + "), got " + number(p.number("T_melt"));
    return {};
  }
  static std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }
  // The temperature the model uses, T = T_room + e / cv, where it has one (cv > 0).
  static std::optional<Thermal> thermal(const ModelParams& p) {
    if (!(p.number("cv") > 0)) return std::nullopt;
    return Thermal{p.number("cv"), p.number("T_room")};
  }
  template <class Use>
  static void yield_model(const ModelParams& p, Use&& use) {
    use(JohnsonCook{p.number("A"), p.number("B"), p.number("n"), p.number("C"), p.number("epsdot0"), p.number("m"),
                    p.number("T_room"), p.number("T_melt"), p.number("cv")});
  }
};

}  // namespace sphlua
