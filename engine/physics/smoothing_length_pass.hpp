// The variable smoothing length (docs/smoothing.md): each particle's h
// follows its density so that it keeps its number of neighbours as the
// material compresses or expands,
//   h_i = (h_rho_i / rho_i)^(1/D),   h_rho_i = h_i^D rho_i of the first state,
// i.e. h = hdx (m / rho)^(1/D) for a particle of the cubic lattice (m =
// rho dx^D) and h proportional to the particle spacing on any lattice. The
// density is the one the continuity equation integrates, so this is the
// exact integral of dh/dt = -(h / D) div v with div v = -(1/rho) drho/dt:
// no second rate to integrate, and no drift of h away from the density.
// Pair terms take the mean h_ij = (h_i + h_j) / 2 (neighbors/pair_list.hpp,
// physics/artificial_viscosity.hpp): grad_i W(r_ij, h_ij) stays
// antisymmetric, so momentum and energy remain conserved to round-off. The
// grad-h terms of the fully consistent form are left out (docs/smoothing.md
// says why).
// Runs first in the neighbour stage, on the density of the last update: the
// mirror ghosts (their rho synced, h_rho copied when made) and the pair
// list see the new h, and h then stays fixed through the evaluation's pair
// passes, as the pair list requires.
// Reads: rho, h_rho. Writes: h (owned particles and ghosts).
#pragma once
#include <cmath>

#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D>
class SmoothingLengthPass final : public Pass<D> {
 public:
  std::string name() const override { return "smoothing_length"; }
  Stage stage() const override { return Stage::Neighbours; }
  std::string terms() const override { return "variable h = (h_rho / rho)^(1/D), h^D rho constant per particle"; }
  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    for_each_particle(P.size(), [&](std::size_t i) { P.h[i] = smoothing_length(P.h_rho[i], P.rho[i]); });
  }

  static Real smoothing_length(Real h_rho, Real rho) {
    const Real q = h_rho / rho;
    if constexpr (D == 1) return q;
    else if constexpr (D == 2) return std::sqrt(q);
    else return std::cbrt(q);
  }
};

}  // namespace sphlua
