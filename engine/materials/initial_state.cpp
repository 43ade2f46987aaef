// Initial state per particle: the rules of materials/initial_state.hpp,
// asked of the material's registered EOS and strength model (which of them
// can turn a pressure into a density or an energy, and which defines a
// temperature).
#include "materials/initial_state.hpp"

#include <cmath>
#include <cstdio>

#include "models/registry.hpp"

namespace sphlua {
namespace {

std::string six_digits(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

const EosModel& eos_of(const MaterialSpec& m) {
  const EosModel* eos = find_eos(m.eos.kind);
  if (!eos) throw InitialStateError("eos", "material '" + m.name + "': unknown EOS kind '" + m.eos.kind + "'");
  return *eos;
}

std::optional<Thermal> thermal_of(const MaterialSpec& m) {
  const StrengthModel* s = find_strength(m.strength.kind);
  if (!s || !s->thermal) return std::nullopt;
  return s->thermal(m.strength.params);
}

// The EOS gives p from rho alone (p cannot set e; it sets rho).
bool pressure_sets_density(const EosModel& eos) { return eos.density_for_pressure != nullptr; }

// A gas (no strength) may start at any density; a condensed material near rho0.
bool condensed(const EosModel& eos) { return eos.takes_strength; }

}  // namespace

void check_state_keys(const MaterialSpec& m, const StateKeys& k) {
  const EosModel& eos = eos_of(m);
  const std::string who = "material '" + m.name + "' (" + eos.title + " EOS): ";
  if ((k.e && k.p) || (k.e && k.T) || (k.p && k.T)) {
    const std::string two = k.e && k.p ? "e and p" : k.e && k.T ? "e and T" : "p and T";
    throw InitialStateError(k.p ? "p" : "T", "give one of e, p and T, not " + two + ": each fixes the internal energy");
  }
  if (k.T && !thermal_of(m))
    throw InitialStateError("T", who + "T needs a material that defines a temperature, Johnson-Cook strength with "
                                       "cv > 0 (T = T_room + e / cv); give e" +
                                       (pressure_sets_density(eos) ? "" : " or p") + " instead");
  if (k.p && pressure_sets_density(eos) && k.rho)
    throw InitialStateError("p", who + "the pressure depends on the density alone, so p sets rho: give rho or p, "
                                       "not both (and e or T for the internal energy)");
  if (k.p && !pressure_sets_density(eos) &&
      !(eos.energy_for_pressure && eos.energy_for_pressure(m.eos.params, m.rho0, m.rho0, 0.0)))
    throw InitialStateError("p", who + "with these parameters the pressure does not depend on e (" +
                                       params_text(eos.params, m.eos.params) +
                                       "), so p cannot set it; give rho (and e) instead");
}

InitialState resolve_state(const MaterialSpec& m, const StateKeys& k, const StateValues& v) {
  const EosModel& eos = eos_of(m);
  InitialState s{m.rho0, 0.0};
  if (k.rho) {
    if (!(std::isfinite(v.rho) && v.rho > 0)) throw InitialStateError("rho", "rho must be > 0, got " + six_digits(v.rho));
    s.rho = v.rho;
  }
  if (k.p) {
    if (!std::isfinite(v.p)) throw InitialStateError("p", "p must be a finite number, got " + six_digits(v.p));
    if (pressure_sets_density(eos)) {
      const auto rho = eos.density_for_pressure(m.eos.params, m.rho0, v.p);
      if (!rho || !(*rho > 0))
        throw InitialStateError("p", "p = " + six_digits(v.p) + " is below what the " + eos.title +
                                         " EOS reaches at any density > 0 (its cut-off, zero density)");
      s.rho = *rho;
    }
  }
  if (condensed(eos) && !(s.rho >= 0.5 * m.rho0 && s.rho <= 2.0 * m.rho0))
    throw InitialStateError(k.rho ? "rho" : "p",
                            "rho = " + six_digits(s.rho) + (k.rho ? "" : " (from p = " + six_digits(v.p) + ")") +
                                " is more than a factor 2 from rho0 = " + six_digits(m.rho0) +
                                ": a condensed material starts near its reference density");
  if (k.e) {
    if (!(std::isfinite(v.e) && v.e >= 0)) throw InitialStateError("e", "e must be >= 0, got " + six_digits(v.e));
    s.e = v.e;
  } else if (k.T) {
    const Thermal t = *thermal_of(m);
    if (!(std::isfinite(v.T) && v.T >= t.T_room))
      throw InitialStateError("T", "T = " + six_digits(v.T) + " is below T_room = " + six_digits(t.T_room) +
                                       " (the temperature at e = 0; e must be >= 0)");
    s.e = t.cv * (v.T - t.T_room);
  } else if (k.p && !pressure_sets_density(eos)) {
    if (!condensed(eos) && !(v.p >= 0)) throw InitialStateError("p", "a gas has p >= 0, got " + six_digits(v.p));
    const double e = *eos.energy_for_pressure(m.eos.params, m.rho0, s.rho, v.p);
    if (!(e >= 0)) {
      const double cold = eos.value(m.eos.params, m.rho0, s.rho, 0.0).p;
      throw InitialStateError("p", "p = " + six_digits(v.p) + " is below the cold pressure " + six_digits(cold) + " at rho = " +
                                       six_digits(s.rho) + ": e would be negative");
    }
    s.e = e;
  }
  return s;
}

}  // namespace sphlua
