// Fixed-size linear algebra per compile-time dimension.
#pragma once
// Core only: the few files that invert or diagonalise include LU or
// Eigenvalues themselves, and every other unit is spared parsing the rest of Dense.
#include <Eigen/Core>
#include <cstdint>

namespace sphlua {

using Real = double;

template <int D>
struct Dim {
  static_assert(D >= 1 && D <= 3, "sphlua supports dimension 1, 2 and 3");
  static constexpr int dim = D;
  using Vec = Eigen::Matrix<Real, D, 1>;
  using Mat = Eigen::Matrix<Real, D, D>;
};

// Deviatoric stress lives in 3x3 in every dimension: in 1-D (uniaxial strain)
// and 2-D plane strain the out-of-plane components are real, evolving
// unknowns (S_zz in plane strain), and keeping them makes the Jaumann update
// and the radial return one formula for all dimensions.
using Mat3 = Eigen::Matrix<Real, 3, 3>;

template <int D>
inline Mat3 embed(const typename Dim<D>::Mat& m) {
  Mat3 out = Mat3::Zero();
  out.template topLeftCorner<D, D>() = m;
  return out;
}

template <int D>
inline typename Dim<D>::Mat in_plane(const Mat3& m) {
  return m.template topLeftCorner<D, D>();
}

}  // namespace sphlua
