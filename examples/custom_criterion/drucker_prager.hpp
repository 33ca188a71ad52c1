// A user fracture criterion written outside the library: Drucker-Prager with a tension cut-off,
// matched to Mohr-Coulomb. It meets iksph::FractureCriterion (iksph/fracture/concept.hpp).
#pragma once

#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <iksph/base/state.hpp>
#include <iksph/fracture/concept.hpp>

namespace rocklab {

/// Which Drucker-Prager cone is fitted to the Mohr-Coulomb parameters (c, phi).
/// Tension positive, principal stresses s1 >= s2 >= s3.
enum class dp_match {
  /// Plane strain (Drucker & Prager 1952): alpha = tan(phi) / sqrt(9 + 12 tan^2 phi),
  /// k = 3 c / sqrt(9 + 12 tan^2 phi). Identical to Mohr-Coulomb for plane-strain states
  /// whose out-of-plane stress is the one of associated plastic flow,
  /// s2 = (s1 + s3)/2 - sin(phi) (s1 - s3)/2; elsewhere inside it: this cone is inscribed in
  /// the Mohr-Coulomb pyramid (tangent to its faces), so it fails every state Mohr-Coulomb
  /// fails, and some more.
  plane_strain,
  /// Outer cone, through the compression corners of the Mohr-Coulomb hexagon (s1 = s2 > s3,
  /// triaxial compression); it circumscribes the pyramid, so it fails no state that
  /// Mohr-Coulomb keeps: alpha = 2 sin(phi) / (sqrt(3) (3 - sin(phi))),
  /// k = 6 c cos(phi) / (sqrt(3) (3 - sin(phi))).
  outer_cone,
  /// Inner cone, through the extension corners (s1 > s2 = s3, e.g. uniaxial tension):
  /// alpha = 2 sin(phi) / (sqrt(3) (3 + sin(phi))), k = 6 c cos(phi) / (sqrt(3) (3 + sin(phi))).
  inner_cone,
};

/// Drucker-Prager with a tension cut-off, in principal stresses (Pa, tension positive,
/// s1 >= s2 >= s3; in 2D plane strain the stepper passes the two in-plane values and sigma_zz,
/// sorted):
///   tensile  when s1 >= sigma_t                        (tested first, as iksph::mohr_coulomb);
///   shear    when sqrt(J2) + alpha I1 >= k,
/// with I1 = s1 + s2 + s3 and J2 = ((s1 - s2)^2 + (s2 - s3)^2 + (s3 - s1)^2) / 6. Tension raises
/// I1, so it brings the state closer to the cone. Unlike Mohr-Coulomb, the intermediate
/// principal stress s2 counts. The cone (alpha, k) comes from the Mohr-Coulomb cohesion c and
/// friction angle phi through `dp_match`, or is given directly (`from_cone`).
///
/// The constructor takes the arguments of iksph::mohr_coulomb (c, phi, sigma_t), so
/// `Config::fracture(c, phi, sigma_t)`, as iksph::cases::run_hfnf builds it, works unchanged.
template <std::floating_point Scalar = double>
class drucker_prager {
 public:
  using scalar_type = Scalar;            ///< required by iksph::FractureCriterion
  static constexpr bool enabled = true;  ///< required: false would compile fracture out

  /// Defaults: the paper's rock, c = 25 MPa, phi = 45 deg, sigma_t = 25.5 MPa, plane strain.
  drucker_prager() : drucker_prager(Scalar(25e6), std::numbers::pi_v<Scalar> / 4, Scalar(25.5e6)) {}

  /// Cone matched to Mohr-Coulomb: `cohesion` c (Pa, finite, >= 0), `friction_angle` phi
  /// (rad, in [0, pi/2)), `tensile_strength` sigma_t (Pa, finite, >= 0), `match` (see dp_match).
  /// Throws std::invalid_argument naming the field and its allowed range.
  drucker_prager(Scalar cohesion, Scalar friction_angle, Scalar tensile_strength,
                 dp_match match = dp_match::plane_strain)
      : st_(tensile_strength) {
    if (!(cohesion >= 0) || !std::isfinite(cohesion))
      throw std::invalid_argument("drucker_prager: 'cohesion' must be finite and >= 0 Pa");
    if (!(friction_angle >= 0 && friction_angle < std::numbers::pi_v<Scalar> / 2))
      throw std::invalid_argument("drucker_prager: 'friction_angle' must lie in [0, pi/2) rad");
    check_tensile(tensile_strength);
    const Scalar s = std::sin(friction_angle), c = std::cos(friction_angle);
    const Scalar sqrt3 = std::numbers::sqrt3_v<Scalar>;
    switch (match) {
      case dp_match::plane_strain: {
        const Scalar t = std::tan(friction_angle), root = std::sqrt(9 + 12 * t * t);
        alpha_ = t / root;
        k_ = 3 * cohesion / root;
        break;
      }
      case dp_match::outer_cone:
        alpha_ = 2 * s / (sqrt3 * (3 - s));
        k_ = 6 * cohesion * c / (sqrt3 * (3 - s));
        break;
      case dp_match::inner_cone:
        alpha_ = 2 * s / (sqrt3 * (3 + s));
        k_ = 6 * cohesion * c / (sqrt3 * (3 + s));
        break;
      default:
        throw std::invalid_argument(
            "drucker_prager: 'match' must be plane_strain, outer_cone or inner_cone");
    }
  }

  /// A cone given directly: `alpha` (finite, in [0, 1/sqrt(3)): the cone must open towards
  /// compression), `k` (Pa, finite, >= 0), `tensile_strength` sigma_t (Pa, finite, >= 0).
  [[nodiscard]] static drucker_prager from_cone(Scalar alpha, Scalar k, Scalar tensile_strength) {
    if (!(alpha >= 0 && alpha < 1 / std::numbers::sqrt3_v<Scalar>))
      throw std::invalid_argument("drucker_prager: 'alpha' must lie in [0, 1/sqrt(3))");
    if (!(k >= 0) || !std::isfinite(k))
      throw std::invalid_argument("drucker_prager: 'k' must be finite and >= 0 Pa");
    check_tensile(tensile_strength);
    drucker_prager d;
    d.alpha_ = alpha;
    d.k_ = k;
    d.st_ = tensile_strength;
    return d;
  }

  /// Required by iksph::FractureCriterion: the branch that fires, or none.
  [[nodiscard]] iksph::failure_mode evaluate(Scalar s1, Scalar s2, Scalar s3) const noexcept {
    if (s1 >= st_) return iksph::failure_mode::tensile;
    if (std::sqrt(j2(s1, s2, s3)) + alpha_ * (s1 + s2 + s3) >= k_)
      return iksph::failure_mode::shear;
    return iksph::failure_mode::none;
  }

  /// Second invariant of the deviatoric stress, Pa^2.
  [[nodiscard]] static Scalar j2(Scalar s1, Scalar s2, Scalar s3) noexcept {
    return ((s1 - s2) * (s1 - s2) + (s2 - s3) * (s2 - s3) + (s3 - s1) * (s3 - s1)) / 6;
  }
  [[nodiscard]] Scalar alpha() const noexcept { return alpha_; }          ///< -
  [[nodiscard]] Scalar k() const noexcept { return k_; }                  ///< Pa
  [[nodiscard]] Scalar tensile_strength() const noexcept { return st_; }  ///< Pa
  /// Mean stress I1/3 at the tip of the cone (hydrostatic tension at which the shear branch
  /// fires), Pa; +infinity without friction (alpha = 0).
  [[nodiscard]] Scalar apex() const noexcept {
    return alpha_ > 0 ? k_ / (3 * alpha_) : std::numeric_limits<Scalar>::infinity();
  }

 private:
  static void check_tensile(Scalar tensile_strength) {
    if (!(tensile_strength >= 0) || !std::isfinite(tensile_strength))
      throw std::invalid_argument("drucker_prager: 'tensile_strength' must be finite and >= 0 Pa");
  }

  Scalar alpha_ = 0, k_ = 0, st_ = 0;
};

static_assert(iksph::FractureCriterion<drucker_prager<double>>,
              "drucker_prager must model iksph::FractureCriterion");
static_assert(iksph::FractureCriterion<drucker_prager<float>>);

}  // namespace rocklab
