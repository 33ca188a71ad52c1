// Wendland C2 smoothing kernel (Wendland 1995), support 2h.
#pragma once

#include <algorithm>
#include <concepts>
#include <numbers>

#include "iksph/kernel/concept.hpp"

namespace iksph {

/// Wendland C2 kernel, support 2h; positive definite in up to three dimensions.
///
/// With q = r / h:
///   W(r) = alpha * (1 - q/2)^4 (2q + 1)   for 0 <= q < 2, 0 for q >= 2;
///   alpha = 7 / (4 pi h^2) in 2D, 21 / (16 pi h^3) in 3D;
///   (1/r) dW/dr = -5 alpha / h^2 * (1 - q/2)^3   for 0 <= q < 2, 0 beyond
/// (dW/dq = -5 alpha q (1 - q/2)^3, so no division is needed).
///
/// Reference: H. Wendland, "Piecewise polynomial, positive definite and compactly supported
/// radial functions of minimal degree", Adv. Comput. Math. 4 (1995) 389-396 (psi_{3,1} with
/// s = q/2).
///
/// Units: h, r in m; value() in 1/m^Dim; gradient_over_r() in 1/m^(Dim+2).
template <int Dim, class Scalar = double>
  requires SpatialDimension<Dim> && std::floating_point<Scalar>
struct wendland_c2 {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr Scalar support_factor = 2;

  /// Kernel of smoothing length `h` (m); throws std::invalid_argument unless 0 < h < inf.
  constexpr explicit wendland_c2(Scalar h)
      : h_{detail::checked_smoothing_length(h, "wendland_c2")},
        inv_h_{Scalar(1) / h_},
        support_{support_factor * h_},
        alpha_{Dim == 2 ? Scalar(7) * inv_h_ * inv_h_ / (Scalar(4) * std::numbers::pi_v<Scalar>)
                        : Scalar(21) * inv_h_ * inv_h_ * inv_h_ /
                              (Scalar(16) * std::numbers::pi_v<Scalar>)},
        grad_{Scalar(-5) * alpha_ * inv_h_ * inv_h_} {}

  /// Smoothing length h, m.
  [[nodiscard]] constexpr Scalar h() const noexcept { return h_; }

  /// Support radius 2h, m.
  [[nodiscard]] constexpr Scalar support() const noexcept { return support_; }

  /// W(r), 1/m^Dim, for r >= 0 (m).
  [[nodiscard]] constexpr Scalar value(Scalar r) const noexcept {
    if (r >= support_) return Scalar(0);
    const Scalar q = r * inv_h_;
    const Scalar t = std::max(Scalar(1) - Scalar(0.5) * q, Scalar(0));
    const Scalar t2 = t * t;
    return alpha_ * t2 * t2 * (Scalar(2) * q + Scalar(1));
  }

  /// (1/r) dW/dr, 1/m^(Dim+2), for r >= 0 (m); finite at r = 0.
  [[nodiscard]] constexpr Scalar gradient_over_r(Scalar r) const noexcept {
    if (r >= support_) return Scalar(0);
    const Scalar t = std::max(Scalar(1) - Scalar(0.5) * r * inv_h_, Scalar(0));
    return grad_ * t * t * t;
  }

 private:
  Scalar h_;
  Scalar inv_h_;
  Scalar support_;
  Scalar alpha_;
  Scalar grad_;
};

static_assert(Kernel<wendland_c2<2>>);
static_assert(Kernel<wendland_c2<3>>);

}  // namespace iksph
