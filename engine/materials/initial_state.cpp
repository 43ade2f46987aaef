// Initial state per particle: the rules of materials/initial_state.hpp.
#include "materials/initial_state.hpp"

#include <cmath>
#include <cstdio>

#include "materials/eos.hpp"

namespace sphlua {
namespace {

std::string num(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

const char* eos_text(EosKind k) {
  switch (k) {
    case EosKind::Linear: return "the linear EOS";
    case EosKind::MieGruneisen: return "Mie-Grueneisen";
    case EosKind::Tait: return "Tait";
    case EosKind::IdealGas: return "the ideal gas";
  }
  return "the EOS";
}

// The EOS gives p from rho alone (p cannot set e; it sets rho).
bool pressure_sets_density(const MaterialSpec& m) {
  return m.eos.kind == EosKind::Linear || m.eos.kind == EosKind::Tait;
}

bool has_temperature(const MaterialSpec& m) {
  return m.strength.kind == StrengthKind::JohnsonCook && m.strength.jc.cv > 0;
}

double cold_pressure(const MaterialSpec& m, double rho) {
  return std::visit([&](const auto& eos) { return double(eos(rho, 0.0).p); }, make_eos(m));
}

}  // namespace

void check_state_keys(const MaterialSpec& m, const StateKeys& k) {
  const std::string who = "material '" + m.name + "' (" + eos_text(m.eos.kind) + "): ";
  if ((k.e && k.p) || (k.e && k.T) || (k.p && k.T)) {
    const std::string two = k.e && k.p ? "e and p" : k.e && k.T ? "e and T" : "p and T";
    throw InitialStateError(k.p ? "p" : "T", "give one of e, p and T, not " + two + ": each fixes the internal energy");
  }
  if (k.T && !has_temperature(m))
    throw InitialStateError("T", who + "T needs a material that defines a temperature, Johnson-Cook strength with "
                                       "cv > 0 (T = T_room + e / cv); give e" +
                                       (pressure_sets_density(m) ? "" : " or p") + " instead");
  if (k.p && pressure_sets_density(m) && k.rho)
    throw InitialStateError("p", who + "the pressure depends on the density alone, so p sets rho: give rho or p, "
                                       "not both (and e or T for the internal energy)");
  if (k.p && m.eos.kind == EosKind::MieGruneisen && !(m.eos.Gamma > 0))
    throw InitialStateError("p", who + "with Gamma = 0 the pressure does not depend on e, so p cannot set it; "
                                       "give rho (and e) instead");
}

InitialState resolve_state(const MaterialSpec& m, const StateKeys& k, const StateValues& v) {
  InitialState s{m.rho0, 0.0};
  const bool gas = m.eos.kind == EosKind::IdealGas;
  if (k.rho) {
    if (!(std::isfinite(v.rho) && v.rho > 0)) throw InitialStateError("rho", "rho must be > 0, got " + num(v.rho));
    s.rho = v.rho;
  }
  if (k.p) {
    if (!std::isfinite(v.p)) throw InitialStateError("p", "p must be a finite number, got " + num(v.p));
    if (m.eos.kind == EosKind::Linear) {
      s.rho = m.rho0 * (1.0 + v.p / m.eos.K);
    } else if (m.eos.kind == EosKind::Tait) {
      const double B = m.rho0 * m.eos.c0 * m.eos.c0 / m.eos.gamma;
      if (!(v.p > -B))
        throw InitialStateError("p", "p = " + num(v.p) + " is below Tait's cut-off -B = " + num(-B) + " (zero density)");
      s.rho = m.rho0 * std::pow(1.0 + v.p / B, 1.0 / m.eos.gamma);
    }
  }
  if (!gas && !(s.rho >= 0.5 * m.rho0 && s.rho <= 2.0 * m.rho0))
    throw InitialStateError(k.rho ? "rho" : "p",
                            "rho = " + num(s.rho) + (k.rho ? "" : " (from p = " + num(v.p) + ")") +
                                " is more than a factor 2 from rho0 = " + num(m.rho0) +
                                ": a condensed material starts near its reference density");
  if (k.e) {
    if (!(std::isfinite(v.e) && v.e >= 0)) throw InitialStateError("e", "e must be >= 0, got " + num(v.e));
    s.e = v.e;
  } else if (k.T) {
    const auto& jc = m.strength.jc;
    if (!(std::isfinite(v.T) && v.T >= jc.T_room))
      throw InitialStateError("T", "T = " + num(v.T) + " is below T_room = " + num(jc.T_room) +
                                       " (the temperature at e = 0; e must be >= 0)");
    s.e = jc.cv * (v.T - jc.T_room);
  } else if (k.p && !pressure_sets_density(m)) {
    double e = 0;
    if (gas) {
      if (!(v.p >= 0)) throw InitialStateError("p", "an ideal gas has p >= 0, got " + num(v.p));
      e = v.p / ((m.eos.gamma - 1.0) * s.rho);
    } else {  // Mie-Grueneisen: p = p_cold(rho) + Gamma rho e
      const double cold = cold_pressure(m, s.rho);
      e = (v.p - cold) / (m.eos.Gamma * s.rho);
      if (!(e >= 0))
        throw InitialStateError("p", "p = " + num(v.p) + " is below the cold pressure " + num(cold) + " at rho = " +
                                         num(s.rho) + ": e would be negative");
    }
    s.e = e;
  }
  return s;
}

}  // namespace sphlua
