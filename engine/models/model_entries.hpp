// A registry entry from a model type (the contract of materials/eos/*.hpp
// and materials/strength/*.hpp): its declaration, and its passes for each
// dimension, instantiated where the entry is made (models/builtin.cpp, or a
// host's or test's own file).
#pragma once
#include <memory>
#include <type_traits>

#include "models/registry.hpp"
#include "physics/constitutive_pass.hpp"
#include "physics/plane_stress.hpp"

namespace sphlua {

namespace detail {
template <class E>
concept InvertibleEos = requires(const E& e, Real rho, Real p) { e.energy_for_pressure(rho, p); };
template <class E>
concept DensityFromPressure = requires(const E& e, Real p) { e.density_for_pressure(p); };
template <class S>
concept ThermalStrength = requires(const ModelParams& p) { S::thermal(p); };
template <class E>
concept NamedTakesStrength = requires { E::takes_strength; };
template <class S>
concept CheckedStrength = requires(const ModelParams& p, std::string* k) { S::check(p, k); };

template <int D, class E>
std::unique_ptr<Pass<D>> eos_pass(const MaterialPassArgs& a) {
  return std::make_unique<EosPass<D, E>>(a.material, E(*a.params, a.rho0), a.mu, a.idx, E::title, a.plane_stress);
}

// The strength pass of the yield model S picks for these parameters.
template <int D, class S>
std::unique_ptr<Pass<D>> strength_pass(const MaterialPassArgs& a) {
  std::unique_ptr<Pass<D>> out;
  const Real mu = a.params->number("mu");
  S::yield_model(*a.params, [&](auto yield) {
    using Y = decltype(yield);
    if constexpr (D == 2)
      if (a.plane_stress) {
        out = std::make_unique<PlaneStressPass<Y>>(a.material, mu, yield, a.idx);
        return;
      }
    out = std::make_unique<StrengthPass<D, Y>>(a.material, mu, yield, a.idx);
  });
  return out;
}
}  // namespace detail

template <class E>
EosModel eos_entry() {
  EosModel m;
  m.kind = E::kind;
  m.title = E::title;
  m.summary = E::summary;
  m.params = E::params();
  if constexpr (detail::NamedTakesStrength<E>) m.takes_strength = E::takes_strength;
  m.value = [](const ModelParams& p, double rho0, double rho, double e) {
    const EosState s = E(p, rho0)(rho, e);
    return EosValue{s.p, s.dpdrho};
  };
  if constexpr (detail::InvertibleEos<E>)
    m.energy_for_pressure = [](const ModelParams& p, double rho0, double rho, double pressure) -> std::optional<double> {
      return E(p, rho0).energy_for_pressure(rho, pressure);
    };
  if constexpr (detail::DensityFromPressure<E>)
    m.density_for_pressure = [](const ModelParams& p, double rho0, double pressure) -> std::optional<double> {
      return E(p, rho0).density_for_pressure(pressure);
    };
  m.pass1 = &detail::eos_pass<1, E>;
  m.pass2 = &detail::eos_pass<2, E>;
  m.pass3 = &detail::eos_pass<3, E>;
  return m;
}

template <class S>
StrengthModel strength_entry() {
  StrengthModel m;
  m.kind = S::kind;
  m.title = S::title;
  m.summary = S::summary;
  m.params = S::params();
  if constexpr (detail::CheckedStrength<S>) m.check = &S::check;
  if constexpr (detail::ThermalStrength<S>) m.thermal = &S::thermal;
  m.pass1 = &detail::strength_pass<1, S>;
  m.pass2 = &detail::strength_pass<2, S>;
  m.pass3 = &detail::strength_pass<3, S>;
  return m;
}

}  // namespace sphlua
