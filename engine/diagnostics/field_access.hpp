// Named, read-only access to per-particle quantities, shared by the step
// view of hooks (reductions, values) and the snapshot writer. Only the
// quantities of fields the scene allocated are listed.
#pragma once
#include <functional>
#include <map>
#include <string>

#include "particles/particles.hpp"

namespace sphlua {

using ScalarGetter = std::function<Real(std::size_t)>;

template <int D>
std::map<std::string, ScalarGetter> scalar_fields(const Particles<D>& P) {
  std::map<std::string, ScalarGetter> f;
  const char* axes[3] = {"x", "y", "z"};
  for (int d = 0; d < D; ++d) {
    f[axes[d]] = [&P, d](std::size_t i) { return P.x[i][d]; };
    f[std::string("v") + axes[d]] = [&P, d](std::size_t i) { return P.v[i][d]; };
    f[std::string("a") + axes[d]] = [&P, d](std::size_t i) { return P.a[i][d]; };
  }
  f["speed"] = [&P](std::size_t i) { return P.v[i].norm(); };
  f["m"] = [&P](std::size_t i) { return P.m[i]; };
  f["rho"] = [&P](std::size_t i) { return P.rho[i]; };
  f["p"] = [&P](std::size_t i) { return P.p[i]; };
  f["e"] = [&P](std::size_t i) { return P.e[i]; };
  f["c"] = [&P](std::size_t i) { return P.c[i]; };
  f["h"] = [&P](std::size_t i) { return P.h[i]; };
  f["drho"] = [&P](std::size_t i) { return P.drho[i]; };
  f["body"] = [&P](std::size_t i) { return static_cast<Real>(P.body[i]); };
  f["material"] = [&P](std::size_t i) { return static_cast<Real>(P.material[i]); };
  f["fixed"] = [&P](std::size_t i) { return static_cast<Real>(P.fixed[i]); };
  f["id"] = [&P](std::size_t i) { return static_cast<Real>(P.id[i]); };
  // Cauchy stress (tension positive): -p I + S
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      const std::string ab = std::string(axes[a]) + axes[b];
      const bool diag = a == b;
      const bool strength = P.fields.strength;
      f["sigma_" + ab] = [&P, a, b, diag, strength](std::size_t i) {
        Real s = diag ? -P.p[i] : 0.0;
        if (strength) s += P.S[i](a, b);
        return s;
      };
      if (strength) f["s_" + ab] = [&P, a, b](std::size_t i) { return P.S[i](a, b); };
    }
  if (P.fields.strength) {
    f["eps_p"] = [&P](std::size_t i) { return P.eps_p[i]; };
    f["von_mises"] = [&P](std::size_t i) {
      const Mat3& S = P.S[i];
      return std::sqrt(1.5 * (S.array() * S.array()).sum());
    };
  }
  if (P.fields.viscosity) {
    for (int d = 0; d < D; ++d)
      f[std::string("a_av_") + axes[d]] = [&P, d](std::size_t i) { return P.a_av[i][d]; };
    f["de_av"] = [&P](std::size_t i) { return P.de_av[i]; };
  }
  if (P.fields.plane_stress) f["thickness"] = [&P](std::size_t i) { return P.thickness[i]; };
  if (P.fields.friction) f["friction_power"] = [&P](std::size_t i) { return P.friction_power[i]; };
  if (P.fields.av_switch) f["alpha_av"] = [&P](std::size_t i) { return P.alpha_av[i]; };
  if (P.fields.artificial_stress) {
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b)
        f[std::string("r_") + axes[a] + axes[b]] = [&P, a, b](std::size_t i) { return P.R[i](a, b); };
  }
  if (P.fields.correction) {
    for (int d = 0; d < D; ++d)
      f[std::string("a_av_smooth_") + axes[d]] = [&P, d](std::size_t i) { return P.a_av_smooth[i][d]; };
    f["de_av_smooth"] = [&P](std::size_t i) { return P.de_av_smooth[i]; };
  }
  return f;
}

}  // namespace sphlua
