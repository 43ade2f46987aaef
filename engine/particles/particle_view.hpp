// Raw pointers to the particle fields that the hot pair loops read, taken
// once per pass. Why not read Particles directly: Eigen's packet stores
// (a[j] += ...) go through __m128d, a may_alias type, so after every such
// store GCC must assume any memory changed and reloads each field's vector
// object and then its data pointer (seen in `perf annotate`: two extra loads
// per field and pair). A view copied into the loop's own frame holds the
// pointers in registers or spill slots, which no store can touch.
// The member names are those of Particles, so templated pair functions
// (pair_force(), pair_stress_scale()) take either.
// An absent field (not allocated in this scene) is a null pointer.
#pragma once
#include "particles/particles.hpp"

namespace sphlua {

template <int D>
struct ParticleView {
  using Vec = typename Dim<D>::Vec;
  using Mat = typename Dim<D>::Mat;
  const Vec* x;
  const Vec* v;
  const Real* m;
  const Real* rho;
  const Real* h;
  const Real* c;
  const Mat* R;
  const Real* alpha_av;
  const int* body;

  explicit ParticleView(const Particles<D>& P)
      : x(P.x.data()), v(P.v.data()), m(P.m.data()), rho(P.rho.data()), h(P.h.data()), c(P.c.data()),
        R(P.R.data()), alpha_av(P.alpha_av.data()), body(P.body.data()) {}
};

}  // namespace sphlua
