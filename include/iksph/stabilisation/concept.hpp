// The artificial-stress slot: tensile-instability control added to the momentum pair term.
#pragma once

#include <concepts>

#include "iksph/base/types.hpp"

namespace iksph {

/// An artificial stress adds f_ij^n (R_i + R_j) to sigma_i/rho_i^2 + sigma_j/rho_j^2
/// (Monaghan 2000; Gray, Monaghan & Swift 2001).
///
/// Required expressions, for `const A a`, `tensor_t sigma` (Pa, tension
/// positive) and scalars of `A::scalar_type`:
/// - `A::enabled` (constexpr bool): false compiles the term out.
/// - `a.particle_term(sigma, rho)` -> tensor_t: R_i, units of sigma/rho^2.
/// - `a.pair_factor(w_ratio)` -> S: f^n, where w_ratio = W(r_ij)/W(dx) >= 0.
/// - `a.spacing(h)` -> S: the reference particle spacing dx of W(dx), m, given
///   the smoothing length h (m).
///
/// Optional: `a.active()` -> bool. A policy that can be switched off at run time (the app's)
/// returns false then, and the stepper's intact rows keep the sweep without the term.
template <class A>
concept ArtificialStress = requires(const A a,
                                    const tensor_t<typename A::scalar_type, A::dimension> t,
                                    typename A::scalar_type s) {
  typename A::scalar_type;
  { A::dimension } -> std::convertible_to<int>;
  { A::enabled } -> std::convertible_to<bool>;
  { a.particle_term(t, s) } -> std::same_as<tensor_t<typename A::scalar_type, A::dimension>>;
  { a.pair_factor(s) } -> std::same_as<typename A::scalar_type>;
  { a.spacing(s) } -> std::same_as<typename A::scalar_type>;
};

/// No artificial stress (empty; compiled out).
template <int Dim, std::floating_point Scalar = double>
struct no_artificial_stress {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr bool enabled = false;
  [[nodiscard]] tensor_t<Scalar, Dim> particle_term(const tensor_t<Scalar, Dim>&, Scalar) const {
    return tensor_t<Scalar, Dim>::Zero();
  }
  [[nodiscard]] constexpr Scalar pair_factor(Scalar) const noexcept { return 0; }
  [[nodiscard]] constexpr Scalar spacing(Scalar h) const noexcept { return h; }
};

static_assert(ArtificialStress<no_artificial_stress<2>>);
static_assert(ArtificialStress<no_artificial_stress<3>>);

}  // namespace iksph
