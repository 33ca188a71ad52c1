// Kick-drift-kick (velocity Verlet) leapfrog with an optional damping term.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include "iksph/integrate/concept.hpp"

namespace iksph {

/// Velocity Verlet: v^{n+1/2} = v^n + dt/2 a^n; x^{n+1} = x^n + dt v^{n+1/2};
/// the velocity gradient at (x^{n+1}, v^{n+1/2}) advances density and stress
/// from n to n+1 (so, for linear elasticity, sigma^{n+1} is a function of
/// x^{n+1} and the scheme is symplectic and second order); a^{n+1} from
/// sigma^{n+1}; v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}.
/// `damping` gamma (1/s) adds -gamma v to the acceleration: dynamic
/// relaxation for quasi-static loading; 0 (the default) is the undamped,
/// paper-faithful scheme. `cfl` C: default 0.25 (stable up to about 0.5 for
/// the elastic solid, see docs/theory.md).
template <std::floating_point Scalar = double>
struct kick_drift_kick {
  using scalar_type = Scalar;

  explicit kick_drift_kick(Scalar cfl = Scalar(0.25), Scalar damping = 0)
      : cfl_(cfl), damping_(damping) {
    if (!(cfl > 0 && cfl <= 1))
      throw std::invalid_argument("kick_drift_kick: 'cfl' must lie in (0, 1]");
    if (!(damping >= 0) || !std::isfinite(damping))
      throw std::invalid_argument("kick_drift_kick: 'damping' must be finite and >= 0 1/s");
  }

  template <StepperOperations Ops>
  void advance(Ops& s, Scalar dt) const {
    s.kick(dt / 2);
    s.drift(dt);
    s.update_material(dt);
    s.compute_forces();
    s.kick(dt / 2);
  }

  [[nodiscard]] Scalar cfl() const noexcept { return cfl_; }
  [[nodiscard]] Scalar damping() const noexcept { return damping_; }
  void set_damping(Scalar gamma) {
    if (!(gamma >= 0) || !std::isfinite(gamma))
      throw std::invalid_argument("kick_drift_kick: 'damping' must be finite and >= 0 1/s");
    damping_ = gamma;
  }

  /// The run-time state (base/hooks.hpp): the damping, which a driver may change between steps.
  template <class V>
  void fields(V& v) {
    v("damping", damping_);
  }
  template <class V>
  void fields(V& v) const {
    v("damping", damping_);
  }

 private:
  Scalar cfl_, damping_;
};

static_assert(TimeIntegrator<kick_drift_kick<double>>);

}  // namespace iksph
