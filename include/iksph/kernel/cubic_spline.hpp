// Cubic B-spline (M4) smoothing kernel of Monaghan & Lattanzio (1985), support 2h.
#pragma once

#include <algorithm>
#include <concepts>
#include <numbers>

#include "iksph/kernel/concept.hpp"

namespace iksph {

/// Cubic B-spline (M4) kernel, C2, support 2h.
///
/// With q = r / h:
///   W(r) = sigma * (1 - 3/2 q^2 + 3/4 q^3)   for 0 <= q < 1,
///          sigma * 1/4 (2 - q)^3              for 1 <= q < 2,
///          0                                  for q >= 2;
///   sigma = 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D;
///   (1/r) dW/dr = sigma / h^2 * (-3 + 9/4 q)            for 0 <= q < 1,
///                 sigma / h^2 * (-3/4 (2 - q)^2 / q)    for 1 <= q < 2, 0 beyond.
/// The outer branch of (1/r) dW/dr is rational in q and costs one division by q >= 1.
///
/// Reference: J. J. Monaghan, J. C. Lattanzio, "A refined particle method for astrophysical
/// problems", Astron. Astrophys. 149 (1985) 135-143.
///
/// Units: h, r in m; value() in 1/m^Dim; gradient_over_r() in 1/m^(Dim+2).
template <int Dim, class Scalar = double>
  requires SpatialDimension<Dim> && std::floating_point<Scalar>
struct cubic_spline {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr Scalar support_factor = 2;

  /// Kernel of smoothing length `h` (m); throws std::invalid_argument unless 0 < h < inf.
  constexpr explicit cubic_spline(Scalar h)
      : h_{detail::checked_smoothing_length(h, "cubic_spline")},
        inv_h_{Scalar(1) / h_},
        support_{support_factor * h_},
        sigma_{Dim == 2 ? Scalar(10) * inv_h_ * inv_h_ / (Scalar(7) * std::numbers::pi_v<Scalar>)
                        : inv_h_ * inv_h_ * inv_h_ / std::numbers::pi_v<Scalar>},
        grad_{sigma_ * inv_h_ * inv_h_} {}

  /// Smoothing length h, m.
  [[nodiscard]] constexpr Scalar h() const noexcept { return h_; }

  /// Support radius 2h, m.
  [[nodiscard]] constexpr Scalar support() const noexcept { return support_; }

  /// W(r), 1/m^Dim, for r >= 0 (m).
  [[nodiscard]] constexpr Scalar value(Scalar r) const noexcept {
    if (r >= support_) return Scalar(0);
    const Scalar q = r * inv_h_;
    if (q < Scalar(1)) return sigma_ * (Scalar(1) + q * q * (Scalar(-1.5) + Scalar(0.75) * q));
    const Scalar t = std::max(Scalar(2) - q, Scalar(0));
    return sigma_ * Scalar(0.25) * t * t * t;
  }

  /// (1/r) dW/dr, 1/m^(Dim+2), for r >= 0 (m); finite at r = 0.
  [[nodiscard]] constexpr Scalar gradient_over_r(Scalar r) const noexcept {
    if (r >= support_) return Scalar(0);
    const Scalar q = r * inv_h_;
    if (q < Scalar(1)) return grad_ * (Scalar(-3) + Scalar(2.25) * q);
    const Scalar t = std::max(Scalar(2) - q, Scalar(0));
    return grad_ * Scalar(-0.75) * t * t / q;
  }

 private:
  Scalar h_;
  Scalar inv_h_;
  Scalar support_;
  Scalar sigma_;
  Scalar grad_;
};

static_assert(Kernel<cubic_spline<2>>);
static_assert(Kernel<cubic_spline<3>>);

}  // namespace iksph
