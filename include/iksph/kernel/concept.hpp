// The Kernel concept: what a smoothing kernel W(r, h) must provide to be used by iksph.
//
// How to write your own kernel: a class template over the dimension and scalar type with
// `scalar_type`, `static constexpr int dimension` and `static constexpr scalar_type
// support_factor` (support radius / h); an explicit constructor taking h that validates it with
// `detail::checked_smoothing_length`; and const noexcept `h()`, `support()`, `value(r)` and
// `gradient_over_r(r)` as documented on `Kernel` below. Normalise W in `dimension` dimensions,
// precompute the constants that depend on h in the constructor, return exactly 0 from `value`
// and `gradient_over_r` for r >= support(), give `gradient_over_r` a finite limit at r -> 0
// (factor r out of dW/dr analytically instead of dividing by r), and end the header with
// `static_assert(Kernel<my_kernel<2>>)` and `<3>`. Add the model to the type list of
// tests/unit/test_kernels.cpp, which checks the whole contract.
#pragma once

#include <concepts>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "iksph/base/types.hpp"

namespace iksph {

/// A radially symmetric SPH smoothing kernel W(r; h) with compact support.
///
/// Required, for `const K k` and `typename K::scalar_type r`:
/// - `K::scalar_type`: floating-point type of lengths and kernel values.
/// - `K::dimension`: spatial dimension (2 or 3) in which W is normalised to unit integral.
/// - `K::support_factor`: kappa = support radius / h, dimensionless (2 for the cubic spline and
///   Wendland C2, 3 for the quintic spline).
/// - `k.h()`: smoothing length h, m; finite and > 0.
/// - `k.support()`: support radius kappa * h, m; W and its gradient are 0 for r >= support().
/// - `k.value(r)`: W(r), 1/m^Dim, with r = |x_i - x_j| in m; precondition r >= 0. W >= 0 and
///   W integrates to 1 over R^Dim.
/// - `k.gradient_over_r(r)`: (1/r) dW/dr, 1/m^(Dim+2); precondition r >= 0. The kernel gradient
///   is grad_i W_ij = gradient_over_r(r_ij) * (x_i - x_j). Finite at r = 0 (its limit r -> 0),
///   0 for r >= support().
template <class K>
concept Kernel = requires(const K k, typename K::scalar_type r) {
  typename K::scalar_type;
  { K::dimension } -> std::convertible_to<int>;
  { K::support_factor } -> std::convertible_to<typename K::scalar_type>;
  { k.h() } -> std::same_as<typename K::scalar_type>;
  { k.support() } -> std::same_as<typename K::scalar_type>;
  { k.value(r) } -> std::same_as<typename K::scalar_type>;
  { k.gradient_over_r(r) } -> std::same_as<typename K::scalar_type>;
  requires std::floating_point<typename K::scalar_type>;
  requires SpatialDimension<K::dimension>;
};

namespace detail {

/// Throws the std::invalid_argument of a kernel constructed with a bad smoothing length.
[[noreturn]] inline void throw_invalid_smoothing_length(const char* model, long double h) {
  char shown[48];
  std::snprintf(shown, sizeof shown, "%Lg", h);
  throw std::invalid_argument(
      std::string("iksph::") + model +
      ": smoothing length h must be finite and positive (0 < h < inf), got h = " + shown);
}

/// Returns `h` if 0 < h < inf, otherwise throws std::invalid_argument naming `model` and h.
template <std::floating_point Scalar>
[[nodiscard]] constexpr Scalar checked_smoothing_length(Scalar h, const char* model) {
  if (!(h > Scalar(0) && h <= std::numeric_limits<Scalar>::max())) {
    throw_invalid_smoothing_length(model, static_cast<long double>(h));
  }
  return h;
}

}  // namespace detail

}  // namespace iksph
