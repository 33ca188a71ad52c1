// The fracture-criterion slot: when an intact particle fails, and in which mode.
#pragma once

#include <concepts>

#include "iksph/base/state.hpp"

namespace iksph {

/// A fracture criterion reads the principal stresses of a particle,
/// s1 >= s2 >= s3 (Pa, TENSION POSITIVE; in 2D plane strain the three are the
/// two in-plane values and sigma_zz, sorted), and says whether it fails.
///
/// Required, for `const F f` and scalars `s1, s2, s3` of `F::scalar_type`:
/// - `F::enabled` (constexpr bool): false for `no_fracture` (compiled out).
/// - `f.evaluate(s1, s2, s3)` -> failure_mode: none, tensile or shear.
///
/// Write your own (e.g. Drucker-Prager, Hoek-Brown): see
/// examples/custom_criterion/ (its README.md lists what the stepper passes and expects; the type
/// must also be default constructible, as stepper<Config>::policies default-initialises the slot).
template <class F>
concept FractureCriterion = requires(const F f, typename F::scalar_type s) {
  typename F::scalar_type;
  { F::enabled } -> std::convertible_to<bool>;
  { f.evaluate(s, s, s) } -> std::same_as<failure_mode>;
};

/// No fracture (empty; particles never fail, state arrays are not read).
template <std::floating_point Scalar = double>
struct no_fracture {
  using scalar_type = Scalar;
  static constexpr bool enabled = false;
  [[nodiscard]] constexpr failure_mode evaluate(Scalar, Scalar, Scalar) const noexcept {
    return failure_mode::none;
  }
};

static_assert(FractureCriterion<no_fracture<double>>);

}  // namespace iksph
