// The reductions of the step view (api/simulation.hpp StepView) over a
// range [a, b) of owned particles: energies, momentum, a field's min, max,
// sum or mean, and the body's fragments. Ghosts never count.
#pragma once
#include <algorithm>
#include <limits>
#include <map>
#include <vector>

#include "api/simulation.hpp"
#include "diagnostics/field_access.hpp"
#include "neighbors/pair_list.hpp"

namespace sphlua {

template <int D>
double kinetic_energy(const Particles<D>& P, std::size_t a, std::size_t b) {
  double k = 0;
  for (std::size_t i = a; i < b; ++i) k += 0.5 * P.m[i] * P.v[i].squaredNorm();
  return k;
}

template <int D>
double internal_energy(const Particles<D>& P, std::size_t a, std::size_t b) {
  double u = 0;
  for (std::size_t i = a; i < b; ++i) u += P.m[i] * P.e[i];
  return u;
}

template <int D>
Vec3 momentum(const Particles<D>& P, std::size_t a, std::size_t b) {
  typename Dim<D>::Vec p = Dim<D>::Vec::Zero();
  for (std::size_t i = a; i < b; ++i) p += P.m[i] * P.v[i];
  Vec3 out{0, 0, 0};
  for (int d = 0; d < D; ++d) out[d] = p[d];
  return out;
}

inline double reduce_field(const ScalarGetter& g, Reduce op, std::size_t a, std::size_t b) {
  double acc = op == Reduce::Min ? std::numeric_limits<double>::infinity()
             : op == Reduce::Max ? -std::numeric_limits<double>::infinity() : 0.0;
  for (std::size_t i = a; i < b; ++i) {
    const double v = g(i);
    if (op == Reduce::Min) acc = std::min(acc, v);
    else if (op == Reduce::Max) acc = std::max(acc, v);
    else acc += v;
  }
  return op == Reduce::Mean ? acc / double(b - a) : acc;
}

// Particles of [b0, b1) outside its largest cluster, clusters linking pairs
// closer than link x dx_ij (dx = h / hdx): a union-find over the pair list.
template <int D>
long detached_particles(const Particles<D>& P, const PairList<D>& pairs, std::size_t b0, std::size_t b1, double link,
                        double hdx) {
  std::vector<long> parent(b1 - b0);
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<long>(k);
  auto find = [&](long a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  pairs.for_each([&](std::size_t, const Pair<D>& pr) {
    const std::size_t i = pr.i, j = pr.j;
    if (i < b0 || i >= b1 || j < b0 || j >= b1) return;
    const Real reach = link * 0.5 * (P.h[i] + P.h[j]) / hdx;
    if (pr.xij.squaredNorm() > reach * reach) return;
    parent[find(static_cast<long>(i - b0))] = find(static_cast<long>(j - b0));
  });
  std::map<long, long> size;
  for (std::size_t k = 0; k < parent.size(); ++k) ++size[find(static_cast<long>(k))];
  long largest = 0;
  for (const auto& [root, n] : size) largest = std::max(largest, n);
  return static_cast<long>(parent.size()) - largest;
}

}  // namespace sphlua
