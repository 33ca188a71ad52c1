// Artificial stress of Gray, Monaghan & Swift (2001) against the tensile instability.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "iksph/base/types.hpp"
#include "iksph/stabilisation/concept.hpp"

namespace iksph {

/// Gray, Monaghan & Swift, CMAME 190 (2001) 6641, Sect. 4: in the principal
/// frame of sigma, R'_a = -epsilon sigma'_a / rho^2 for tensile sigma'_a > 0,
/// else 0; R = Q R' Q^T. The pair term is f^n (R_i + R_j), f = W(r)/W(dx).
/// Defaults epsilon = 0.3, n = 4 (the paper's values) and dx = h / 1.3 (the
/// spacing of W(dx), given as the ratio dx/h). Units of R: sigma/rho^2.
template <int Dim, std::floating_point Scalar = double>
  requires SpatialDimension<Dim>
struct gray_monaghan_swift {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr bool enabled = true;
  using tensor_type = tensor_t<Scalar, Dim>;

  /// epsilon (>= 0); n: exponent in [1, 16]; dx_over_h: spacing / smoothing length (> 0).
  explicit gray_monaghan_swift(Scalar epsilon = Scalar(0.3), int n = 4,
                               Scalar dx_over_h = Scalar(1) / Scalar(1.3))
      : dx_over_h_(dx_over_h), eps_(epsilon), n_(n) {
    if (!(dx_over_h > 0) || !std::isfinite(dx_over_h))
      throw std::invalid_argument("gray_monaghan_swift: 'dx_over_h' must be finite and > 0");
    if (!(epsilon >= 0) || !std::isfinite(epsilon))
      throw std::invalid_argument("gray_monaghan_swift: 'epsilon' must be finite and >= 0");
    if (n < 1 || n > 16) throw std::invalid_argument("gray_monaghan_swift: 'n' must be in [1, 16]");
  }

  [[nodiscard]] tensor_type particle_term(const tensor_type& sigma, Scalar rho) const {
    Eigen::SelfAdjointEigenSolver<tensor_type> es;
    es.computeDirect(sigma);
    const auto& l = es.eigenvalues();
    if (l.maxCoeff() <= 0) return tensor_type::Zero();
    const Scalar k = -eps_ / (rho * rho);
    vector_t<Scalar, Dim> r;
    for (int a = 0; a < Dim; ++a) r[a] = l[a] > 0 ? k * l[a] : Scalar(0);
    return es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
  }

  [[nodiscard]] Scalar pair_factor(Scalar w_ratio) const noexcept {
    Scalar f = 1;
    for (int k = 0; k < n_; ++k) f *= w_ratio;
    return f;
  }
  [[nodiscard]] Scalar spacing(Scalar h) const noexcept { return dx_over_h_ * h; }
  [[nodiscard]] Scalar epsilon() const noexcept { return eps_; }
  [[nodiscard]] int exponent() const noexcept { return n_; }

 private:
  Scalar dx_over_h_, eps_;
  int n_;
};

static_assert(ArtificialStress<gray_monaghan_swift<2>>);
static_assert(ArtificialStress<gray_monaghan_swift<3>>);

}  // namespace iksph
