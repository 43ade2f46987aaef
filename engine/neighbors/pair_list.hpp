// The symmetric pair list (i < j) of a force evaluation, with the kernel
// value and gradient factor stored per pair so that every pair pass reads
// them instead of recomputing, built from a Verlet list with a skin and laid
// out for threads without atomics.
//
// Verlet list: the candidates of particle i are the j within
// (1 + skin) support h_ij, found with the cell grid; they serve until some
// particle has moved more than skin/2 support h_min since, so every pair
// within the support is still among them. Each step only the distances, W
// and grad W of the candidates are recomputed (update()).
//
// Threads: the owned particles are cut into index blocks of B particles.
// The "near" pairs of block b have i in b and j in b or b + 1 (same body,
// j owned), so the blocks of one parity touch disjoint particles and run in
// parallel, scattering to i and j without locks: first all even blocks,
// then all odd ones. The remaining "far" pairs (j beyond block b + 1,
// between two bodies, with ghosts) run serially after them. The lattice
// fill numbers neighbours close together, so B, chosen as the 99th
// percentile of the index reach of a particle's candidates, leaves about 1 %
// of the pairs far. The order of every sum depends on the positions only,
// not on the thread count: results are bitwise equal for any thread count.
//
// Pair index k (for per-pair data: contact activity, Pi_ij) runs over the
// near pairs of blocks 0, 1, ... and then the far pairs of blocks 0, 1, ...
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/types.hpp"
#include "neighbors/cell_grid.hpp"

namespace sphlua {

template <int D>
struct Pair {
  using Vec = typename Dim<D>::Vec;
  int i, j;
  Real W;   // W(r_ij, h_ij)
  Real F;   // (dW/dr) / r: grad_i W_ij = F x_ij
  Vec xij;  // x_i - x_j
};

template <int D>
class PairList {
 public:
  using Vec = typename Dim<D>::Vec;

  struct Block {
    std::vector<Pair<D>> near, far;
    std::size_t near_offset = 0, far_offset = 0;
  };

  // Candidate reach beyond the support, as a fraction of it; 0: the list is
  // rebuilt every step and holds exactly the pairs.
  Real skin = 0.0;
  // Set: the next update rebuilds the candidates whatever the displacement.
  // A checkpoint is written right after such a rebuild, so that a restarted
  // run, which rebuilds from the same positions, has the same pairs in the
  // same order (engine_checkpoint.hpp).
  bool force_rebuild = false;

  std::size_t size() const { return total_; }
  std::size_t blocks() const { return nblocks_; }
  const Block& block(std::size_t b) const { return blocks_[b]; }
  std::size_t block_size() const { return block_size_; }
  long rebuilds() const { return rebuilds_; }
  std::size_t candidates() const { return cand_j_.size(); }
  std::size_t far_pairs() const { return total_ - far_start_; }

  // f(k, pair) over every pair, serially, in pair-index order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t b = 0; b < nblocks_; ++b) {
      std::size_t k = blocks_[b].near_offset;
      for (const auto& pr : blocks_[b].near) f(k++, pr);
    }
    for (std::size_t b = 0; b < nblocks_; ++b) {
      std::size_t k = blocks_[b].far_offset;
      for (const auto& pr : blocks_[b].far) f(k++, pr);
    }
  }
  // f(k, pair) over the far pairs only: every pair between two bodies is one.
  template <class F>
  void for_each_far(F&& f) const {
    for (std::size_t b = 0; b < nblocks_; ++b) {
      std::size_t k = blocks_[b].far_offset;
      for (const auto& pr : blocks_[b].far) f(k++, pr);
    }
  }
  // Every pair, in pair-index order (tests, diagnostics).
  std::vector<Pair<D>> all() const {
    std::vector<Pair<D>> out;
    out.reserve(total_);
    for_each([&](std::size_t, const Pair<D>& p) { out.push_back(p); });
    return out;
  }

  // A fresh list for positions x and smoothing lengths h, for a kernel with
  // compact support `support * h`. Only pairs with i < owned are kept:
  // entries past `owned` are ghosts, which act on owned particles but not on
  // each other.
  template <class Kernel>
  void build(const std::vector<Vec>& x, const std::vector<Real>& h, std::size_t owned) {
    update<Kernel>(x, h, nullptr, owned, true);
  }

  // Whether the candidates must be rebuilt before the next update: the
  // particle count changed, or a particle moved more than the skin allows.
  bool rebuild_due(const std::vector<Vec>& x, std::size_t owned) const {
    if (skin <= 0 || x.size() != n_built_ || owned != owned_built_) return true;
    const Real lim = 0.5 * skin * support_ * hmin_;
    const Real lim2 = lim * lim;
    Real worst = 0;
    const long n = static_cast<long>(owned);
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (long i = 0; i < n; ++i) worst = std::max(worst, (x[i] - x0_[i]).squaredNorm());
    return worst > lim2;
  }

  // The pairs at positions x: the candidates are rebuilt when due (or when
  // `force`), then W and grad W are evaluated for those within the support.
  // `body` (may be null: one body) keeps pairs between bodies far, so that
  // per-body sums in the pair loops stay serial.
  template <class Kernel>
  void update(const std::vector<Vec>& x, const std::vector<Real>& h, const std::vector<int>* body, std::size_t owned,
              bool force = false) {
    if (force || force_rebuild || rebuild_due(x, owned)) {
      rebuild<Kernel>(x, h, body, owned);
      force_rebuild = false;
    }
    emit<Kernel>(x, h, body, owned);
  }

 private:
  template <class Kernel>
  void rebuild(const std::vector<Vec>& x, const std::vector<Real>& h, const std::vector<int>* body, std::size_t owned) {
    ++rebuilds_;
    const std::size_t n = x.size();
    n_built_ = n;
    owned_built_ = owned;
    support_ = Kernel::support;
    x0_.assign(x.begin(), x.begin() + static_cast<long>(owned));
    cand_off_.assign(owned + 1, 0);
    cand_j_.clear();
    if (n == 0) { nblocks_ = 0; return; }
    const Real hmax = *std::max_element(h.begin(), h.end());
    hmin_ = *std::min_element(h.begin(), h.end());
    const Real grow = 1.0 + skin;
    grid_.bin(x, Kernel::support * grow * hmax);

    // candidates in chunks of particles, in parallel, then concatenated
    const std::size_t chunk = 512;
    const std::size_t nchunks = (owned + chunk - 1) / chunk;
    if (chunk_j_.size() < nchunks) chunk_j_.resize(nchunks);
    const long nc = static_cast<long>(nchunks);
#pragma omp parallel for schedule(dynamic, 1)
    for (long c = 0; c < nc; ++c) {
      auto& out = chunk_j_[c];
      out.clear();
      const std::size_t i1 = std::min(owned, (c + 1) * chunk);
      for (std::size_t i = c * chunk; i < i1; ++i) {
        const int ii = static_cast<int>(i);
        grid_.visit(x[i], [&](int j) {
          if (j <= ii) return;
          const Real reach = Kernel::support * grow * 0.5 * (h[i] + h[j]);
          if ((x[i] - x[j]).squaredNorm() < reach * reach) out.push_back(j);
        });
        cand_off_[i + 1] = static_cast<int>(out.size());  // chunk-local for now
      }
    }
    std::size_t total = 0;
    for (std::size_t c = 0; c < nchunks; ++c) total += chunk_j_[c].size();
    cand_j_.resize(total);
    std::size_t base = 0;
    for (std::size_t c = 0; c < nchunks; ++c) {
      std::copy(chunk_j_[c].begin(), chunk_j_[c].end(), cand_j_.begin() + static_cast<long>(base));
      const std::size_t i1 = std::min(owned, (c + 1) * chunk);
      for (std::size_t i = c * chunk; i < i1; ++i) cand_off_[i + 1] += static_cast<int>(base);
      base += chunk_j_[c].size();
    }

    // block size: the 99th percentile of how far (in index) a particle's
    // same-body candidates reach
    reach_.assign(owned, 0);
    for (std::size_t i = 0; i < owned; ++i)
      for (int c = cand_off_[i]; c < cand_off_[i + 1]; ++c) {
        const int j = cand_j_[c];
        if (static_cast<std::size_t>(j) < owned && (!body || (*body)[i] == (*body)[j]))
          reach_[i] = std::max(reach_[i], j - static_cast<int>(i));
      }
    std::size_t bs = 64;
    if (owned > 0) {
      const std::size_t q = std::min(owned - 1, static_cast<std::size_t>(0.99 * static_cast<double>(owned)));
      std::nth_element(reach_.begin(), reach_.begin() + static_cast<long>(q), reach_.end());
      bs = std::max<std::size_t>(bs, static_cast<std::size_t>(reach_[q]) + 1);
    }
    block_size_ = bs;
    nblocks_ = std::max<std::size_t>(1, (owned + bs - 1) / bs);
    if (blocks_.size() < nblocks_) blocks_.resize(nblocks_);
  }

  template <class Kernel>
  void emit(const std::vector<Vec>& x, const std::vector<Real>& h, const std::vector<int>* body, std::size_t owned) {
    const std::size_t bs = block_size_;
    const long nb = static_cast<long>(nblocks_);
#pragma omp parallel for schedule(dynamic, 1)
    for (long b = 0; b < nb; ++b) {
      Block& blk = blocks_[b];
      blk.near.clear();
      blk.far.clear();
      const std::size_t i0 = b * bs, i1 = std::min(owned, (b + 1) * bs);
      const std::size_t near_end = std::min(owned, (b + 2) * bs);  // j below this: block b or b + 1
      for (std::size_t i = i0; i < i1; ++i) {
        const Vec xi = x[i];
        const Real hi = h[i];
        for (int c = cand_off_[i]; c < cand_off_[i + 1]; ++c) {
          const int j = cand_j_[c];
          const Vec xij = xi - x[j];
          const Real r2 = xij.squaredNorm();
          const Real hij = 0.5 * (hi + h[j]);
          const Real reach = Kernel::support * hij;
          if (r2 >= reach * reach) continue;
          const Real r = std::sqrt(r2);
          const Real F = r > 0 ? Kernel::dWdr(r, hij) / r : 0.0;
          const bool near = static_cast<std::size_t>(j) < near_end && (!body || (*body)[i] == (*body)[j]);
          (near ? blk.near : blk.far).push_back({static_cast<int>(i), j, Kernel::W(r, hij), F, xij});
        }
      }
    }
    std::size_t k = 0;
    for (std::size_t b = 0; b < nblocks_; ++b) { blocks_[b].near_offset = k; k += blocks_[b].near.size(); }
    far_start_ = k;
    for (std::size_t b = 0; b < nblocks_; ++b) { blocks_[b].far_offset = k; k += blocks_[b].far.size(); }
    total_ = k;
  }

  CellGrid<D> grid_;
  std::vector<Block> blocks_;
  std::size_t nblocks_ = 0, block_size_ = 64, total_ = 0, far_start_ = 0;
  std::vector<int> cand_off_, cand_j_, reach_;
  std::vector<std::vector<int>> chunk_j_;
  std::vector<Vec> x0_;
  std::size_t n_built_ = static_cast<std::size_t>(-1), owned_built_ = 0;
  Real hmin_ = 0, support_ = 2;
  long rebuilds_ = 0;
};

}  // namespace sphlua
