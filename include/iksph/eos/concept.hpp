// The equation-of-state slot: pressure from density (and internal energy).
#pragma once

#include <concepts>

namespace iksph {

/// An equation of state gives the pressure of a particle.
///
/// Required expressions, for `const E eos`, `S rho` (kg/m^3), `S e` (J/kg):
/// - `typename E::scalar_type`: the floating-point type S.
/// - `E::uses_energy` (constexpr bool): whether `pressure` reads `e`. When
///   false the stepper neither stores nor integrates the energy equation.
/// - `eos.pressure(rho, e)` -> S: pressure, Pa, compression positive
///   (sigma = -p I + tau). Pre: rho > 0.
/// - `eos.reference_density()` -> S: rho0, kg/m^3, the density at p = 0, e = 0.
/// - `eos.bulk_modulus()` -> S: K = rho0 dp/drho at rho0, Pa; the stepper uses
///   it for the P-wave speed of the time-step limit.
///
/// Write your own: a struct with these members, then
/// `static_assert(iksph::EquationOfState<my_eos>);`.
template <class E>
concept EquationOfState = requires(const E eos, typename E::scalar_type s) {
  typename E::scalar_type;
  { E::uses_energy } -> std::convertible_to<bool>;
  { eos.pressure(s, s) } -> std::same_as<typename E::scalar_type>;
  { eos.reference_density() } -> std::same_as<typename E::scalar_type>;
  { eos.bulk_modulus() } -> std::same_as<typename E::scalar_type>;
};

}  // namespace iksph
