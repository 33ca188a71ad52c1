// Principal stresses s1 >= s2 >= s3 of a particle's full (3D) stress, tension positive.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "iksph/base/types.hpp"

namespace iksph {

/// Largest eigenvalue of a symmetric tensor (closed form in 2D): the largest principal stress
/// in the plane of the model (in 2D without plane strain's sigma_zz).
template <class Scalar, int Dim>
[[nodiscard]] Scalar max_eigenvalue(const tensor_t<Scalar, Dim>& a) {
  if constexpr (Dim == 2) {
    const Scalar m = (a(0, 0) + a(1, 1)) / 2, d = (a(0, 0) - a(1, 1)) / 2;
    return m + std::sqrt(d * d + a(0, 1) * a(0, 1));
  } else {
    return Eigen::SelfAdjointEigenSolver<tensor_t<Scalar, Dim>>(a, Eigen::EigenvaluesOnly)
        .eigenvalues()(Dim - 1);
  }
}

/// Sorted principal stresses {s1, s2, s3}, s1 >= s2 >= s3 (Pa, tension
/// positive) of the in-plane stress `sigma` and, in 2D plane strain, the
/// out-of-plane stress `sigma_zz` (ignored in 3D).
template <class Scalar, int Dim>
std::array<Scalar, 3> principal_stresses(const tensor_t<Scalar, Dim>& sigma, Scalar sigma_zz) {
  std::array<Scalar, 3> s{};
  if constexpr (Dim == 2) {
    const Scalar mean = (sigma(0, 0) + sigma(1, 1)) / 2, half = (sigma(0, 0) - sigma(1, 1)) / 2;
    const Scalar rad = std::sqrt(half * half + sigma(0, 1) * sigma(0, 1));
    s = {mean + rad, mean - rad, sigma_zz};
  } else {
    Eigen::SelfAdjointEigenSolver<tensor_t<Scalar, 3>> es;
    es.computeDirect(sigma, Eigen::EigenvaluesOnly);
    s = {es.eigenvalues()[0], es.eigenvalues()[1], es.eigenvalues()[2]};
  }
  std::sort(s.begin(), s.end(), [](Scalar a, Scalar b) { return a > b; });
  return s;
}

}  // namespace iksph
