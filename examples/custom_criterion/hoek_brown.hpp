// A second user fracture criterion written outside the library: generalised Hoek-Brown with a
// tension cut-off. It meets iksph::FractureCriterion (iksph/fracture/concept.hpp).
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include <iksph/base/state.hpp>
#include <iksph/fracture/concept.hpp>

namespace rocklab {

/// Generalised Hoek-Brown (Hoek, Carranza-Torres & Corkum 2002). The criterion is written for
/// compression-positive principal stresses sigma_1 >= sigma_3:
///   sigma_1 = sigma_3 + sigma_ci (m_b sigma_3 / sigma_ci + s)^a.
/// With the tension-positive s1 >= s2 >= s3 that the stepper passes, sigma_1 = -s3 and
/// sigma_3 = -s1, so (s2 plays no part):
///   tensile  when s1 >= sigma_t                          (tested first);
///   shear    when -s3 >= -s1 + sigma_ci (s - m_b s1 / sigma_ci)^a.
/// The bracket vanishes at s1 = s sigma_ci / m_b, the criterion's own tensile strength; the
/// cut-off sigma_t must not exceed it (default: equal to it).
template <std::floating_point Scalar = double>
class hoek_brown {
 public:
  using scalar_type = Scalar;            ///< required by iksph::FractureCriterion
  static constexpr bool enabled = true;  ///< required

  /// Defaults: intact rock fitted to the paper's Mohr-Coulomb rock (c = 25 MPa, phi = 45 deg,
  /// sigma_t = 25.5 MPa): sigma_ci = 2 c cos(phi) / (1 - sin(phi)) = 120.71 MPa (the same
  /// uniaxial compressive strength), m_b = sigma_ci / sigma_t = 4.734 (so that the
  /// equi-biaxial tensile strength s sigma_ci / m_b is the paper's 25.5 MPa; in uniaxial
  /// tension it fails in shear first, at 24.45 MPa), s = 1, a = 0.5. A default is needed:
  /// stepper<Config>::policies default-constructs the fracture slot.
  hoek_brown() : hoek_brown(Scalar(120.71067811865476e6), Scalar(120.71067811865476 / 25.5)) {}

  /// `sigma_ci` uniaxial compressive strength of the intact rock (Pa, finite, > 0), `m_b`
  /// (finite, > 0), `s` (in [0, 1]), `a` (in [0.5, 1)), `tensile_strength` sigma_t (Pa, in
  /// [0, s sigma_ci / m_b]; negative: use s sigma_ci / m_b). Throws std::invalid_argument
  /// naming the field and its range.
  hoek_brown(Scalar sigma_ci, Scalar m_b, Scalar s = 1, Scalar a = Scalar(0.5),
             Scalar tensile_strength = -1)
      : ci_(sigma_ci), mb_(m_b), s_(s), a_(a) {
    if (!(sigma_ci > 0) || !std::isfinite(sigma_ci))
      throw std::invalid_argument("hoek_brown: 'sigma_ci' must be finite and > 0 Pa");
    if (!(m_b > 0) || !std::isfinite(m_b))
      throw std::invalid_argument("hoek_brown: 'm_b' must be finite and > 0");
    if (!(s >= 0 && s <= 1)) throw std::invalid_argument("hoek_brown: 's' must lie in [0, 1]");
    if (!(a >= Scalar(0.5) && a < 1))
      throw std::invalid_argument("hoek_brown: 'a' must lie in [0.5, 1)");
    const Scalar own = s * sigma_ci / m_b;
    st_ = tensile_strength < 0 ? own : tensile_strength;
    if (!(st_ <= own) || !std::isfinite(tensile_strength))
      throw std::invalid_argument(
          "hoek_brown: 'tensile_strength' must lie in [0, s sigma_ci / m_b] Pa (or be negative "
          "for s sigma_ci / m_b)");
  }

  /// Required by iksph::FractureCriterion: the branch that fires, or none.
  [[nodiscard]] iksph::failure_mode evaluate(Scalar s1, Scalar /*s2*/, Scalar s3) const noexcept {
    if (s1 >= st_) return iksph::failure_mode::tensile;
    const Scalar bracket = s_ - mb_ * s1 / ci_;  // > 0 here, since s1 < sigma_t <= s ci / m_b
    if (s1 - s3 >= ci_ * std::pow(bracket, a_)) return iksph::failure_mode::shear;
    return iksph::failure_mode::none;
  }

  [[nodiscard]] Scalar sigma_ci() const noexcept { return ci_; }          ///< Pa
  [[nodiscard]] Scalar m_b() const noexcept { return mb_; }               ///< -
  [[nodiscard]] Scalar s() const noexcept { return s_; }                  ///< -
  [[nodiscard]] Scalar a() const noexcept { return a_; }                  ///< -
  [[nodiscard]] Scalar tensile_strength() const noexcept { return st_; }  ///< Pa

 private:
  Scalar ci_, mb_, s_, a_, st_ = 0;
};

static_assert(iksph::FractureCriterion<hoek_brown<double>>,
              "hoek_brown must model iksph::FractureCriterion");

}  // namespace rocklab
