// The symmetric pair list (i < j) of a force evaluation, stored compactly:
// one 32-bit neighbour index per pair and nothing else. The distance, W and
// grad W of a pair are recomputed by every pass that visits it (pair()):
// a few dozen flops against the 48 bytes per pair that storing them cost
// in memory and in memory traffic (5.8 kB per particle on the 3-D bar; see
// README, Performance).
//
// Verlet list: the candidates of particle i are the j within
// (1 + skin) support h_ij, found with the cell grid; they serve until some
// particle has moved more than skin/2 support h_min since, so every pair
// within the support is still among them. With a variable smoothing length
// (track_h) h may also grow: if no h has grown by more than a fraction g
// since the build, h_ij <= (1 + g) h0_ij, and a pair within the support now
// (r < support h_ij) was within r + 2 d_max < support (1 + skin) h0_ij at the
// build as long as 2 d_max <= (skin - g) support h0_min: the list is rebuilt
// when that fails. Each step (update()) the
// candidates within the support are copied, in candidate order, into the
// pair slots of particle i: the "near" ones forwards from the start of i's
// slot range, the "far" ones backwards from its end (then put back in
// candidate order). A pair's index k (for per-pair data: contact activity)
// is its slot; slots() bounds k, size() counts the pairs.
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
// Candidates and slots live in chunks of 512 particles, filled in parallel
// and never concatenated (a concatenation would hold both copies at once,
// the peak the memory target counts).
//
// The positions and smoothing lengths given to update() are read again by
// pair(): they must not change between the update and the pair passes that
// follow it (true of both integrators: positions move only before a
// neighbour update, and the leapfrog's work pass reads the pairs before the
// drift).
#pragma once
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "core/types.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/kernel_batch.hpp"
#include "kernels/wendland_c2.hpp"
#include "neighbors/cell_grid.hpp"
#include "neighbors/pair_store.hpp"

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
  static constexpr std::size_t kChunk = 512;

  // Candidate reach beyond the support, as a fraction of it; 0: the list is
  // rebuilt every step and holds exactly the pairs.
  Real skin = 0.0;
  // Set: the next update rebuilds the candidates whatever the displacement.
  // A checkpoint is written right after such a rebuild, so that a restarted
  // run, which rebuilds from the same positions, has the same pairs in the
  // same slots (engine_checkpoint.hpp).
  bool force_rebuild = false;
  // The smoothing lengths may change between rebuilds (a variable smoothing
  // length): their growth since the build counts against the skin too.
  bool track_h = false;

  std::size_t size() const { return total_; }
  std::size_t slots() const { return slots_; }
  std::size_t blocks() const { return nblocks_; }
  std::size_t block_size() const { return block_size_; }
  std::size_t owned() const { return owned_built_; }
  long rebuilds() const { return rebuilds_; }
  std::size_t candidates() const { return slots_; }
  std::size_t far_pairs() const { return far_; }
  bool wendland() const { return wendland_; }

  // The pair (i, j) of slot k, its geometry from the positions of the last
  // update and the kernel it was made for.
  Pair<D> pair(int i, int j) const {
    const Vec xij = (*x_)[i] - (*x_)[j];
    const Real hij = 0.5 * ((*h_)[i] + (*h_)[j]);
    Real W, F;
    kernel_W_F_r2<D>(wendland_, xij.squaredNorm(), 1.0 / hij, W, F);
    return {i, j, W, F, xij};
  }

  // The pair (i, j) with W and F given (kept per slot by an earlier pass at
  // the same positions, neighbors/pair_store.hpp): x_ij is the same
  // subtraction as in pair(), so the result is bitwise pair()'s.
  Pair<D> stored_pair(int i, int j, Real W, Real F) const { return {i, j, W, F, (*x_)[i] - (*x_)[j]}; }

  // f(k, geom(k, i, j)) over i's near pairs, then over its far pairs; geom
  // gives the pair of slot k (the kernel's, or the stored one).
  // flatten: everything a pass does per pair is inlined into this loop. GCC
  // otherwise left small calls out of line in the big pair bodies (measured
  // on the rings: Eigen's scalar x vector assignment, the kernel and the
  // artificial-stress weight, 11 % of the run as calls per pair).
  template <class G, class F>
  [[gnu::flatten]] void visit_near_with(std::size_t i, G&& geom, F&& f) const {
    const Slots& s = slot_[i];
    const int* pj = pj_[i / kChunk].data();
    const std::size_t base = base_[i / kChunk];
    for (int c = s.begin; c < s.near_end; ++c) f(base + c, geom(base + c, static_cast<int>(i), pj[c]));
  }
  template <class G, class F>
  [[gnu::flatten]] void visit_far_with(std::size_t i, G&& geom, F&& f) const {
    const Slots& s = slot_[i];
    const int* pj = pj_[i / kChunk].data();
    const std::size_t base = base_[i / kChunk];
    for (int c = s.far_begin; c < s.end; ++c) f(base + c, geom(base + c, static_cast<int>(i), pj[c]));
  }
  // The same with the kernel's geometry.
  template <class F>
  void visit_near(std::size_t i, F&& f) const {
    visit_near_with(i, [this](std::size_t, int a, int b) { return pair(a, b); }, f);
  }
  template <class F>
  void visit_far(std::size_t i, F&& f) const {
    visit_far_with(i, [this](std::size_t, int a, int b) { return pair(a, b); }, f);
  }

  // f(k, pair) over every pair, serially: the near pairs by i, then the far ones by i.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < owned_built_; ++i) visit_near(i, f);
    for (std::size_t i = 0; i < owned_built_; ++i) visit_far(i, f);
  }
  // f(k, pair) over the far pairs only: every pair between two bodies is one.
  template <class F>
  void for_each_far(F&& f) const {
    for (std::size_t i = 0; i < owned_built_; ++i) visit_far(i, f);
  }
  // Every pair, in the order of for_each (tests, diagnostics).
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

  // The particles were renumbered (particles/reorder.hpp): the candidates
  // and their reference positions mean nothing now; rebuild_due() says so
  // until the next update rebuilds.
  void invalidate() { n_built_ = static_cast<std::size_t>(-1); }

  // Whether the candidates must be rebuilt before the next update: the
  // particle count changed, or a particle moved more than the skin allows.
  bool rebuild_due(const std::vector<Vec>& x, const std::vector<Real>& h, std::size_t owned) const {
    if (skin <= 0 || x.size() != n_built_ || owned != owned_built_) return true;
    Real margin = skin;
    const long n = static_cast<long>(owned);
    if (track_h) {
      Real growth = 0;  // the largest h_i / h0_i - 1
#pragma omp parallel for schedule(static) reduction(max : growth)
      for (long i = 0; i < n; ++i) growth = std::max(growth, h[i] / h0_[i] - 1.0);
      margin -= growth;
      if (!(margin > 0)) return true;
    }
    const Real lim = 0.5 * margin * support_ * hmin_;
    const Real lim2 = lim * lim;
    Real worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (long i = 0; i < n; ++i) worst = std::max(worst, (x[i] - x0_[i]).squaredNorm());
    return worst > lim2;
  }

  // The pairs at positions x: the candidates are rebuilt when due (or when
  // `force`), then those within the support fill the pair slots.
  // `body` (may be null: one body) keeps pairs between bodies far, so that
  // per-body sums in the pair loops stay serial.
  // With `store` (the "store" policy, neighbors/pair_store.hpp) the same
  // loop also keeps r^2 and 1/h_ij of each pair it lists, where the filter
  // has them in hand (ih: 1/h per particle, inverse_h()), and the kernel of
  // the whole chunk follows in one vectorised loop (kernels/kernel_batch.hpp)
  // into the store's W and F: the first pair pass would have loaded and
  // computed all that again. The arithmetic is KernelGeometry's
  // (parallel/pair_loop.hpp), so W and F are bitwise what that pass computed.
  // (A branch-free filter, each candidate written at both open ends, was
  // measured slower: 0.29 -> 0.36 s of neighbour search per 100 steps on the
  // effects deck at dx 0.1 mm.)
  template <class Kernel>
  void update(const std::vector<Vec>& x, const std::vector<Real>& h, const std::vector<int>* body, std::size_t owned,
              bool force = false, PairStore<D>* store = nullptr, const Real* ih = nullptr) {
    static_assert(std::is_same_v<Kernel, CubicSpline<D>> || std::is_same_v<Kernel, WendlandC2<D>>,
                  "the pair list knows the cubic spline and Wendland C2 only (kernel_W_F_r2)");
    wendland_ = std::is_same_v<Kernel, WendlandC2<D>>;
    x_ = &x;
    h_ = &h;
    if (force || force_rebuild || rebuild_due(x, h, owned)) {
      rebuild<Kernel>(x, h, body, owned);
      force_rebuild = false;
    }
    if (store) {
      store->invalidate();
      store->W.resize(slots_);
      store->F.resize(slots_);
      emit<Kernel, true>(x, h, body, owned, store->W.data(), store->F.data(), ih);
      store->geometry = true;
    } else {
      emit<Kernel, false>(x, h, body, owned, nullptr, nullptr, nullptr);
    }
  }

 private:
  // Chunk-local slot ranges of one particle: near pairs in [begin, near_end),
  // far pairs in [far_begin, end); [begin, end) are its candidates.
  struct Slots {
    int begin = 0, near_end = 0, far_begin = 0, end = 0;
  };

  template <class Kernel>
  void rebuild(const std::vector<Vec>& x, const std::vector<Real>& h, const std::vector<int>* body, std::size_t owned) {
    ++rebuilds_;
    const std::size_t n = x.size();
    n_built_ = n;
    owned_built_ = owned;
    support_ = Kernel::support;
    x0_.assign(x.begin(), x.begin() + static_cast<long>(owned));
    if (track_h) h0_.assign(h.begin(), h.begin() + static_cast<long>(owned));
    slot_.assign(owned, Slots{});
    const std::size_t nchunks = (owned + kChunk - 1) / kChunk;
    cj_.resize(nchunks);
    pj_.resize(nchunks);
    base_.assign(nchunks + 1, 0);
    slots_ = 0;
    if (n == 0 || owned == 0) { nblocks_ = 0; return; }
    const Real hmax = *std::max_element(h.begin(), h.end());
    hmin_ = *std::min_element(h.begin(), h.end());
    const Real grow = 1.0 + skin;
    grid_.bin(x, Kernel::support * grow * hmax);

    // candidates in chunks of particles, in parallel
    const long nc = static_cast<long>(nchunks);
#pragma omp parallel for schedule(dynamic, 1)
    for (long c = 0; c < nc; ++c) {
      auto& out = cj_[c];
      out.clear();
      const std::size_t i1 = std::min(owned, (c + 1) * kChunk);
      for (std::size_t i = c * kChunk; i < i1; ++i) {
        const int ii = static_cast<int>(i);
        slot_[i].begin = static_cast<int>(out.size());
        grid_.visit(x[i], [&](int j) {
          if (j <= ii) return;
          const Real reach = Kernel::support * grow * 0.5 * (h[i] + h[j]);
          if ((x[i] - x[j]).squaredNorm() < reach * reach) out.push_back(j);
        });
        slot_[i].end = static_cast<int>(out.size());
      }
      // push_back leaves up to twice the candidates' memory reserved; per
      // chunk the exact copy costs little and holds no second full list
      if (out.capacity() > out.size() + out.size() / 8 + 64) out.shrink_to_fit();
      pj_[c].resize(out.size());
      pj_[c].shrink_to_fit();
    }
    for (std::size_t c = 0; c < nchunks; ++c) base_[c + 1] = base_[c] + cj_[c].size();
    slots_ = base_[nchunks];

    // block size: the 99th percentile of how far (in index) a particle's
    // same-body candidates reach
    std::vector<int> reach(owned, 0);
    for (std::size_t i = 0; i < owned; ++i) {
      const int* cj = cj_[i / kChunk].data();
      for (int c = slot_[i].begin; c < slot_[i].end; ++c) {
        const int j = cj[c];
        if (static_cast<std::size_t>(j) < owned && (!body || (*body)[i] == (*body)[j]))
          reach[i] = std::max(reach[i], j - static_cast<int>(i));
      }
    }
    std::size_t bs = 64;
    const std::size_t q = std::min(owned - 1, static_cast<std::size_t>(0.99 * static_cast<double>(owned)));
    std::nth_element(reach.begin(), reach.begin() + static_cast<long>(q), reach.end());
    bs = std::max<std::size_t>(bs, static_cast<std::size_t>(reach[q]) + 1);
    block_size_ = bs;
    nblocks_ = std::max<std::size_t>(1, (owned + bs - 1) / bs);
  }

  // Geometry: W and F of each listed pair into Wk, Fk (by slot).
  template <class Kernel, bool Geometry>
  void emit(const std::vector<Vec>& x, const std::vector<Real>& h, const std::vector<int>* body, std::size_t owned,
            Real* Wk, Real* Fk, const Real* ih) {
    const std::size_t bs = block_size_;
    const long nc = static_cast<long>(cj_.size());
    std::size_t total = 0, far = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : total, far)
    for (long c = 0; c < nc; ++c) {
      const int* cj = cj_[c].data();
      int* pj = pj_[c].data();
      Real* W = Geometry ? Wk + base_[c] : nullptr;
      Real* F = Geometry ? Fk + base_[c] : nullptr;
      const std::size_t i1 = std::min(owned, (c + 1) * kChunk);
      for (std::size_t i = c * kChunk; i < i1; ++i) {
        const Vec xi = x[i];
        const Real hi = h[i];
        // j below this: block b or b + 1
        const std::size_t near_end = std::min(owned, (i / bs + 2) * bs);
        Slots& s = slot_[i];
        int front = s.begin, back = s.end;
        for (int k = s.begin; k < s.end; ++k) {
          const int j = cj[k];
          const Vec xij = xi - x[j];
          const Real r2 = xij.squaredNorm();
          const Real hj = h[j];
          const Real reach = Kernel::support * (0.5 * (hi + hj));
          if (r2 >= reach * reach) continue;
          const bool near = static_cast<std::size_t>(j) < near_end && (!body || (*body)[i] == (*body)[j]);
          const int slot = near ? front++ : --back;
          pj[slot] = j;
          if constexpr (Geometry) {  // the kernel's arguments; W_F_r2_batch below evaluates it
            W[slot] = r2;
            F[slot] = hi == hj ? ih[i] : 1.0 / (0.5 * (hi + hj));
          }
        }
        s.near_end = front;
        s.far_begin = back;
        std::reverse(pj + back, pj + s.end);  // far pairs in candidate order too
        if constexpr (Geometry) {
          std::reverse(W + back, W + s.end);
          std::reverse(F + back, F + s.end);
        }
        total += static_cast<std::size_t>(front - s.begin + s.end - back);
        far += static_cast<std::size_t>(s.end - back);
      }
      // the whole chunk, the slots between a particle's near and far pairs
      // too (they hold stale values; no pass reads them)
      if constexpr (Geometry) W_F_r2_batch<Kernel>(W, F, cj_[c].size());
    }
    total_ = total;
    far_ = far;
  }

  CellGrid<D> grid_;
  std::size_t nblocks_ = 0, block_size_ = 64, total_ = 0, far_ = 0, slots_ = 0;
  std::vector<Slots> slot_;
  std::vector<std::vector<int>> cj_, pj_;  // per chunk: candidates, pair slots (same size)
  std::vector<std::size_t> base_;          // per chunk: its first slot
  std::vector<Vec> x0_;
  std::vector<Real> h0_;  // track_h: the smoothing lengths at the build
  const std::vector<Vec>* x_ = nullptr;
  const std::vector<Real>* h_ = nullptr;
  std::size_t n_built_ = static_cast<std::size_t>(-1), owned_built_ = 0;
  Real hmin_ = 0, support_ = 2;
  bool wendland_ = false;
  long rebuilds_ = 0;
};

}  // namespace sphlua
