// Inverse of a symmetric moment matrix with its eigenvalues clamped from below.
#pragma once

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "iksph/base/types.hpp"

namespace iksph::detail {

/// (M)^-1 for a symmetric positive semi-definite kernel moment M, each eigenvalue clamped below
/// at `min_eigenvalue` first (relative to 1: a full support has M = I), so the result stays
/// bounded where a particle has few neighbours (tips, corners). Returns I if M is not finite.
template <class Scalar, int Dim>
[[nodiscard]] tensor_t<Scalar, Dim> bounded_inverse(const tensor_t<Scalar, Dim>& m,
                                                    Scalar min_eigenvalue = Scalar(0.25)) {
  using tensor_type = tensor_t<Scalar, Dim>;
  if (!m.allFinite()) return tensor_type::Identity();
  const Eigen::SelfAdjointEigenSolver<tensor_type> eig(m);
  vector_t<Scalar, Dim> inv;
  for (int a = 0; a < Dim; ++a) inv[a] = 1 / std::max(eig.eigenvalues()[a], min_eigenvalue);
  return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace iksph::detail
