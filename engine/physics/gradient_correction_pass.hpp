// Kernel-gradient correction of the velocity gradient (docs/formulation.md 3;
// Randles & Libersky 1996, Bonet & Lok 1999), option, off by default:
//   B_i = sum_j (m_j/rho_j) (x_j - x_i) (x) grad_i W_ij
//   L_i <- L_i B_i^-1
// For a linear field v = A x the uncorrected sum gives L_i = A B_i, so the
// corrected one is A at every particle, free surfaces included, where the
// truncated kernel makes B_i far from I (about diag(1/2, 1) on a flat face).
// It runs after the continuity pass, on the same pairs, and changes only L:
// the strain rate, the spin and the trace of L the strength model reads.
// The continuity equation and the momentum equation keep their symmetric
// forms, so mass and momentum stay conserved to round-off and the energy
// equation still mirrors the momentum forces (correcting d rho/dt too would
// break that pairing). Guard: where B_i is nearly singular (a particle with
// few neighbours on one side, a filament, a lone particle) its inverse
// amplifies noise, so the particle keeps the uncorrected gradient
// (B_i^-1 = I) when det B_i <= 0 or the 1-norm condition number of B_i
// exceeds 100; the count of such particles is kept (fallbacks()).
// Reads: x, m, rho, pairs, (active), L. Writes: L.
#pragma once
#include <Eigen/LU>  // determinant() and inverse() of the D x D moment matrix
#include <vector>

#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

// Contact: pairs the compression-only contact made inactive are left out.
template <int D>
class GradientCorrectionPass final : public Pass<D> {
 public:
  using Mat = typename Dim<D>::Mat;
  static constexpr Real max_condition = 100.0;
  explicit GradientCorrectionPass(bool contact = false) : contact_(contact) {}

  std::string name() const override { return "gradient_correction"; }
  Stage stage() const override { return Stage::Pair1; }
  std::string terms() const override {
    return "kernel-gradient correction L <- L B^-1, B = sum V_j x_ji (x) grad W (Randles-Libersky; B^-1 = I where cond B > 100)";
  }
  long fallbacks() const { return fallbacks_; }

  void run(StepContext<D>& ctx) override {
    using Vec = typename Dim<D>::Vec;
    auto& P = ctx.P;
    B_.assign(P.size(), Mat::Zero());
    for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
      if (contact_ && !ctx.active[k]) return;
      const int i = pr.i, j = pr.j;
      const Vec g = pr.F * pr.xij;
      // x_ji (x) grad_i W_ij = -x_ij g^T, and the same for j (x_ij, grad_j W = -g)
      const Mat xg = pr.xij * g.transpose();
      B_[i] -= (P.m[j] / P.rho[j]) * xg;
      B_[j] -= (P.m[i] / P.rho[i]) * xg;
    });
    long fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks) if (P.owned > 1024)
    for (long i = 0; i < static_cast<long>(P.owned); ++i) {
      const Mat& B = B_[i];
      const Real det = B.determinant();
      bool ok = det > 0;
      Mat Binv = Mat::Identity();
      if (ok) {
        Binv = B.inverse();
        const Real cond = B.cwiseAbs().colwise().sum().maxCoeff() * Binv.cwiseAbs().colwise().sum().maxCoeff();
        ok = cond <= max_condition;
      }
      if (ok) {
        const Mat Lc = P.L[i] * Binv;
        P.L[i] = Lc;
      } else {
        ++fallbacks;
      }
    }
    fallbacks_ += fallbacks;
  }

 private:
  bool contact_;
  std::vector<Mat> B_;
  long fallbacks_ = 0;
};

}  // namespace sphlua
