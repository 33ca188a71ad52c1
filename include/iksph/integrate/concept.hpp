// The time-integration slot: how one step sequences the stepper's operations.
#pragma once

#include <concepts>

namespace iksph {

/// Operations a stepper offers to an integrator (all in SI units):
/// - `s.kick(dt)`: v += dt (a - gamma v); constraints re-applied.
/// - `s.drift(dt)`: x += dt v; time advanced; boundaries and neighbour lists refreshed.
/// - `s.update_material(dt)`: velocity gradient pass, then density, stress,
///   energy advanced by dt and the derived fields (pressure, sigma/rho^2) refreshed.
/// - `s.compute_forces()`: momentum pass, a = dv/dt at the current state.
template <class S>
concept StepperOperations = requires(S s, typename S::scalar_type dt) {
  s.kick(dt);
  s.drift(dt);
  s.update_material(dt);
  s.compute_forces();
};

/// An integrator advances a stepper by one time step.
///
/// Required, for `const I in`: `typename I::scalar_type`; `in.cfl()` -> S,
/// the Courant number C of dt = C h / (c_p + max|v|) (also dt <= C sqrt(h/max|a|));
/// `in.damping()` -> S, a viscous damping rate gamma in 1/s (0 = none; used by
/// `kick`); `in.advance(ops, dt)` with `ops` modelling StepperOperations.
/// Integrators assume the forces a(x, v) of the current state are known at entry
/// and leave them known at exit (first-same-as-last), so one step costs one
/// velocity-gradient pass and one force pass.
template <class I>
concept TimeIntegrator = requires(const I in) {
  typename I::scalar_type;
  { in.cfl() } -> std::same_as<typename I::scalar_type>;
  { in.damping() } -> std::same_as<typename I::scalar_type>;
};

}  // namespace iksph
