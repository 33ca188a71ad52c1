// The artificial-viscosity slot: the pair term Pi_ij of the momentum equation.
#pragma once

#include <concepts>

namespace iksph {

/// An artificial viscosity adds -Pi_ij I to sigma_i/rho_i^2 + sigma_j/rho_j^2.
///
/// Required expressions, for `const A a` and scalars of `A::scalar_type`:
/// - `A::enabled` (constexpr bool): false for `no_viscosity`; the stepper then
///   compiles the term out.
/// - `a.pi(vr, r2, h, c, rho_bar)` -> S: Pi_ij in m^2/s^2 / (kg/m^3) units of
///   sigma/rho^2 (i.e. Pa m^6/kg^2), where vr = (v_i - v_j).(x_i - x_j)
///   (m^2/s), r2 = |x_i - x_j|^2 (m^2), h the smoothing length (m), c the
///   sound speed (m/s) and rho_bar = (rho_i + rho_j)/2 (kg/m^3). Must return 0
///   for separating pairs (vr >= 0) so that it only dissipates.
template <class A>
concept ArtificialViscosity = requires(const A a, typename A::scalar_type s) {
  typename A::scalar_type;
  { A::enabled } -> std::convertible_to<bool>;
  { a.pi(s, s, s, s, s) } -> std::same_as<typename A::scalar_type>;
};

}  // namespace iksph
