// Run-time options of the stepper that belong to no single policy.
#pragma once

#include <cmath>
#include <stdexcept>

#include "iksph/base/types.hpp"

namespace iksph {

/// Run-time options of a stepper that belong to no single policy.
template <class Scalar, int Dim>
struct stepper_options {
  /// Verlet skin added to the kernel support, as a multiple of h (>= 0).
  /// Lists are rebuilt when a particle moved more than half the skin.
  Scalar skin_factor = Scalar(0.3);
  /// Fixed time step in s; 0 selects the CFL step of the integrator.
  Scalar fixed_dt = 0;
  /// Radius of the water particle discrimination (paper Sect. 4.2: twice the
  /// particle spacing), as a multiple of the spacing dx = (m/rho0)^(1/Dim).
  Scalar discrimination_factor = 2;
  /// Clean rows (no failed neighbour, no cut pair) take the branch-free sweeps of
  /// core/pair_sweeps.hpp; false sends every row through the general loop (same results to
  /// round-off: tests/unit/test_fast_path.cpp; slower).
  bool clean_sweeps = true;
  /// Body force per unit mass (gravity), m/s^2.
  vector_t<Scalar, Dim> body_force = vector_t<Scalar, Dim>::Zero();

  /// Throws std::invalid_argument naming the first field out of its range.
  void validate() const {
    if (!(skin_factor >= 0) || !std::isfinite(skin_factor))
      throw std::invalid_argument("stepper: 'skin_factor' must be finite and >= 0");
    if (!(fixed_dt >= 0) || !std::isfinite(fixed_dt))
      throw std::invalid_argument("stepper: 'fixed_dt' must be finite and >= 0 s (0 = CFL)");
    if (!(discrimination_factor > 0) || !std::isfinite(discrimination_factor))
      throw std::invalid_argument("stepper: 'discrimination_factor' must be finite and > 0");
    if (!body_force.allFinite())
      throw std::invalid_argument("stepper: 'body_force' must be finite (m/s^2)");
  }
};

}  // namespace iksph
