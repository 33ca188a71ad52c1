// Mohr-Coulomb with tension cut-off (paper Eq. 10-11) and the Rankine criterion.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include "iksph/fracture/concept.hpp"

namespace iksph {

/// Mohr-Coulomb with a tension cut-off, principal-stress form (paper Eq.
/// 10-11 as ../shared/METHOD.md reads them), tension positive, s1 >= s2 >= s3:
///   tensile  when s1 >= sigma_t;
///   shear    when (s1 - s3)/2 >= c cos(phi) - (s1 + s3)/2 sin(phi).
/// The tensile branch is tested first. c cohesion (Pa), phi friction angle
/// (rad), sigma_t tensile strength (Pa). With the paper's c = 25 MPa,
/// phi = 45 deg, sigma_t = 25.5 MPa the shear branch fires first in
/// uniaxial tension, at 2 c cos(phi) / (1 + sin(phi)) = 20.7 MPa.
template <std::floating_point Scalar = double>
struct mohr_coulomb {
  using scalar_type = Scalar;
  static constexpr bool enabled = true;

  /// Defaults: the paper's rock, c = 25 MPa, phi = 45 deg, sigma_t = 25.5 MPa.
  mohr_coulomb() : mohr_coulomb(Scalar(25e6), Scalar(0.7853981633974483), Scalar(25.5e6)) {}
  mohr_coulomb(Scalar cohesion, Scalar friction_angle, Scalar tensile_strength)
      : c_(cohesion),
        phi_(friction_angle),
        st_(tensile_strength),
        ccos_(cohesion * std::cos(friction_angle)),
        sin_(std::sin(friction_angle)) {
    if (!(cohesion >= 0) || !std::isfinite(cohesion))
      throw std::invalid_argument("mohr_coulomb: 'cohesion' must be finite and >= 0 Pa");
    if (!(friction_angle >= 0 && friction_angle < Scalar(1.5707963267948966)))
      throw std::invalid_argument("mohr_coulomb: 'friction_angle' must lie in [0, pi/2) rad");
    if (!(tensile_strength >= 0) || !std::isfinite(tensile_strength))
      throw std::invalid_argument("mohr_coulomb: 'tensile_strength' must be finite and >= 0 Pa");
  }

  [[nodiscard]] failure_mode evaluate(Scalar s1, Scalar /*s2*/, Scalar s3) const noexcept {
    if (s1 >= st_) return failure_mode::tensile;
    if ((s1 - s3) / 2 >= ccos_ - (s1 + s3) / 2 * sin_) return failure_mode::shear;
    return failure_mode::none;
  }
  [[nodiscard]] Scalar cohesion() const noexcept { return c_; }
  [[nodiscard]] Scalar friction_angle() const noexcept { return phi_; }
  [[nodiscard]] Scalar tensile_strength() const noexcept { return st_; }

 private:
  Scalar c_, phi_, st_, ccos_, sin_;
};

/// Rankine (maximum principal stress): tensile when s1 >= sigma_t (Pa).
template <std::floating_point Scalar = double>
struct rankine {
  using scalar_type = Scalar;
  static constexpr bool enabled = true;

  /// Default: the paper's tensile strength, 25.5 MPa.
  explicit rankine(Scalar tensile_strength = Scalar(25.5e6)) : st_(tensile_strength) {
    if (!(tensile_strength >= 0) || !std::isfinite(tensile_strength))
      throw std::invalid_argument("rankine: 'tensile_strength' must be finite and >= 0 Pa");
  }
  [[nodiscard]] failure_mode evaluate(Scalar s1, Scalar, Scalar) const noexcept {
    return s1 >= st_ ? failure_mode::tensile : failure_mode::none;
  }
  [[nodiscard]] Scalar tensile_strength() const noexcept { return st_; }

 private:
  Scalar st_;
};

static_assert(FractureCriterion<mohr_coulomb<double>>);
static_assert(FractureCriterion<rankine<double>>);

}  // namespace iksph
