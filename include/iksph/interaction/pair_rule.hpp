// The pair-rule slot: how the fracture marks gate a pair's kernel gradient (paper Eq. 12).
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

namespace iksph {

/// A pair rule says how a pair i-j interacts once particles have failed.
/// In every rule a failed base particle i (xi_i = 0) has no kernel gradient
/// (paper Eq. 12), and a failed neighbour j enters the momentum sum of an
/// intact i as a stress ghost: zero stress if damaged (dry crack face), the
/// fluid-loading stress -p_l n n^T if water (paper Eq. 6-9).
///
/// Required, for `const P r` and scalar `h` (m):
/// - `P::failed_in_velocity_gradient` (constexpr bool): whether failed
///   neighbours (which do not move) enter the velocity gradient of intact i.
/// - `P::shields` (constexpr bool): whether intact pairs are cut when a
///   failed particle lies between them (per-pair weights kept by the stepper).
/// - `r.shield_radius(h)` -> S: a failed particle k cuts the pair i-j when its
///   distance to the segment x_i x_j is below this radius and it projects
///   strictly inside the segment, m.
template <class P>
concept PairRule = requires(const P r, typename P::scalar_type h) {
  typename P::scalar_type;
  { P::failed_in_velocity_gradient } -> std::convertible_to<bool>;
  { P::shields } -> std::convertible_to<bool>;
  { r.shield_radius(h) } -> std::same_as<typename P::scalar_type>;
};

/// The paper's rule, dD_ij = xi_i dW_ij: only the base particle's mark gates
/// the pair. Two intact particles on either side of a one-particle-wide
/// damaged band remain neighbours (support 2h = 2.6 dx), so tension is still
/// transmitted across such a band (../shared/NUMERICS.md item 1).
template <std::floating_point Scalar = double>
struct paper_pair_rule {
  using scalar_type = Scalar;
  static constexpr bool failed_in_velocity_gradient = true;
  static constexpr bool shields = false;
  [[nodiscard]] constexpr Scalar shield_radius(Scalar) const noexcept { return 0; }
};

/// An opening rule: three-point shielding (after Spheral's
/// ThreePointDamagedNodeCoupling). An intact pair i-j is cut when a failed
/// particle lies within `radius_over_h * h` of the segment between them, so
/// a one-particle-wide crack separates its faces; failed neighbours are left
/// out of the velocity gradient (they do not move), so crack faces behave as
/// free (or pressurised) surfaces. Default radius 0.45 h (about 0.6 dx).
template <std::floating_point Scalar = double>
struct shielded_pair_rule {
  using scalar_type = Scalar;
  static constexpr bool failed_in_velocity_gradient = false;
  static constexpr bool shields = true;

  explicit shielded_pair_rule(Scalar radius_over_h = Scalar(0.45)) : k_(radius_over_h) {
    if (!(radius_over_h > 0 && radius_over_h < 2))
      throw std::invalid_argument("shielded_pair_rule: 'radius_over_h' must lie in (0, 2)");
  }
  [[nodiscard]] Scalar shield_radius(Scalar h) const noexcept { return k_ * h; }

 private:
  Scalar k_;
};

/// The paper's rule with moving ghosts: failed neighbours enter the velocity gradient of an intact
/// particle i with the velocity extrapolated from i, v_j = v_i + L_i (x_j - x_i), instead of
/// their own (zero: failed particles are frozen). Solving L_i = sum_intact + L_i Mg^T for L_i
/// gives L_i = a_int C_i^T with C_i = (I - Mg_i)^-1 (Mg_i the kernel moment of the failed
/// neighbours; with gradient correction it is the correction over the intact neighbours alone);
/// sigma_i C_i replaces sigma_i in the momentum sum, so that both passes stay consistent. A crack
/// face then deforms like a free (or pressurised) surface instead of being anchored to the frozen
/// particles in front of it, and a water-filled hole carries its wall pressure
/// (docs/validation.md). With `Shield = true` intact pairs across a failed particle are also cut
/// (three-point shielding, as `shielded_pair_rule`), which opens a one-particle-wide band.
template <std::floating_point Scalar = double, bool Shield = false>
struct extrapolated_pair_rule {
  using scalar_type = Scalar;
  static constexpr bool failed_in_velocity_gradient = true;
  static constexpr bool extrapolate_failed = true;
  static constexpr bool shields = Shield;

  explicit extrapolated_pair_rule(Scalar radius_over_h = Scalar(0.45)) : k_(radius_over_h) {
    if (!(radius_over_h > 0 && radius_over_h < 2))
      throw std::invalid_argument("extrapolated_pair_rule: 'radius_over_h' must lie in (0, 2)");
  }
  [[nodiscard]] Scalar shield_radius(Scalar h) const noexcept { return Shield ? k_ * h : 0; }

 private:
  Scalar k_;
};

/// Whether pair rule P extrapolates the velocity of failed neighbours (optional member
/// `P::extrapolate_failed`, false when absent).
template <class P>
inline constexpr bool extrapolates_failed = [] {
  if constexpr (requires { P::extrapolate_failed; })
    return static_cast<bool>(P::extrapolate_failed);
  else
    return false;
}();

static_assert(PairRule<paper_pair_rule<double>>);
static_assert(PairRule<extrapolated_pair_rule<double>>);
static_assert(PairRule<extrapolated_pair_rule<double, true>>);
static_assert(PairRule<shielded_pair_rule<double>>);

}  // namespace iksph
