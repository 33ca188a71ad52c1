// Quintic spline smoothing kernel of Morris (1997), support 3h.
#pragma once

#include <algorithm>
#include <concepts>
#include <numbers>

#include "iksph/kernel/concept.hpp"

namespace iksph {

/// Quintic spline kernel, C4, support 3h.
///
/// With q = r / h:
///   W(r) = sigma * ((3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5)   for 0 <= q < 1,
///          sigma * ((3-q)^5 - 6 (2-q)^5)                for 1 <= q < 2,
///          sigma * (3-q)^5                              for 2 <= q < 3, 0 for q >= 3;
///   sigma = 7 / (478 pi h^2) in 2D, 1 / (120 pi h^3) in 3D.
/// On 0 <= q < 1 the polynomial is 66 - 60 q^2 + 30 q^4 - 10 q^5, so dW/dq vanishes at q = 0
/// and factors as dW/dq = sigma q (-120 + 120 q^2 - 50 q^3), giving
///   (1/r) dW/dr = sigma / h^2 * (-120 + 120 q^2 - 50 q^3)              for 0 <= q < 1,
///                 sigma / h^2 * (-5 ((3-q)^4 - 6 (2-q)^4)) / q         for 1 <= q < 2,
///                 sigma / h^2 * (-5 (3-q)^4) / q                       for 2 <= q < 3.
/// The outer branches are rational in q and cost one division by q >= 1.
///
/// Reference: J. P. Morris, P. J. Fox, Y. Zhu, "Modeling low Reynolds number incompressible
/// flows using SPH", J. Comput. Phys. 136 (1997) 214-226.
///
/// Units: h, r in m; value() in 1/m^Dim; gradient_over_r() in 1/m^(Dim+2).
template <int Dim, class Scalar = double>
  requires SpatialDimension<Dim> && std::floating_point<Scalar>
struct quintic_spline {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr Scalar support_factor = 3;

  /// Kernel of smoothing length `h` (m); throws std::invalid_argument unless 0 < h < inf.
  constexpr explicit quintic_spline(Scalar h)
      : h_{detail::checked_smoothing_length(h, "quintic_spline")},
        inv_h_{Scalar(1) / h_},
        support_{support_factor * h_},
        sigma_{Dim == 2 ? Scalar(7) * inv_h_ * inv_h_ / (Scalar(478) * std::numbers::pi_v<Scalar>)
                        : inv_h_ * inv_h_ * inv_h_ / (Scalar(120) * std::numbers::pi_v<Scalar>)},
        grad_{sigma_ * inv_h_ * inv_h_} {}

  /// Smoothing length h, m.
  [[nodiscard]] constexpr Scalar h() const noexcept { return h_; }

  /// Support radius 3h, m.
  [[nodiscard]] constexpr Scalar support() const noexcept { return support_; }

  /// W(r), 1/m^Dim, for r >= 0 (m).
  [[nodiscard]] constexpr Scalar value(Scalar r) const noexcept {
    if (r >= support_) return Scalar(0);
    const Scalar q = r * inv_h_;
    if (q < Scalar(1)) {
      const Scalar q2 = q * q;
      return sigma_ * (Scalar(66) + q2 * (Scalar(-60) + q2 * (Scalar(30) - Scalar(10) * q)));
    }
    const Scalar a = std::max(Scalar(3) - q, Scalar(0));
    const Scalar a5 = a * a * a * a * a;
    if (q < Scalar(2)) {
      const Scalar b = Scalar(2) - q;
      return sigma_ * (a5 - Scalar(6) * b * b * b * b * b);
    }
    return sigma_ * a5;
  }

  /// (1/r) dW/dr, 1/m^(Dim+2), for r >= 0 (m); finite at r = 0.
  [[nodiscard]] constexpr Scalar gradient_over_r(Scalar r) const noexcept {
    if (r >= support_) return Scalar(0);
    const Scalar q = r * inv_h_;
    if (q < Scalar(1)) {
      return grad_ * (Scalar(-120) + q * q * (Scalar(120) - Scalar(50) * q));
    }
    const Scalar a = std::max(Scalar(3) - q, Scalar(0));
    const Scalar a4 = a * a * a * a;
    if (q < Scalar(2)) {
      const Scalar b = Scalar(2) - q;
      return grad_ * Scalar(-5) * (a4 - Scalar(6) * b * b * b * b) / q;
    }
    return grad_ * Scalar(-5) * a4 / q;
  }

 private:
  Scalar h_;
  Scalar inv_h_;
  Scalar support_;
  Scalar sigma_;
  Scalar grad_;
};

static_assert(Kernel<quintic_spline<2>>);
static_assert(Kernel<quintic_spline<3>>);

}  // namespace iksph
