// The failed-neighbour slot (Config::pair_rule): how failed neighbours and cut pairs enter both
// pair passes (paper Eq. 6-9, 12, 13), and its three models.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include "iksph/base/bounded_inverse.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// The ghost of a failed neighbour j (or, across a water-filled crack, of the cut pair i-j) in
/// the momentum sum of an intact particle i: what a failed-neighbour rule's `ghost_force` reads.
template <class Vector, class Tensor, class Scalar>
struct ghost_pair {
  const Tensor& si;  ///< sigma_i B_i / rho_i^2 (B = I without correction), as stored
  const Tensor& bi;  ///< B_i: the correction, or C_i = (I - Mg_i)^-1 with moving ghosts, else I
  const Vector& gw;  ///< grad_i W_ij
  const Vector& dx;  ///< x_i - x_j, m
  Scalar r2;         ///< |dx|^2, m^2
  Scalar pressure;   ///< water pressure acting from j (0 for a dry damaged particle), Pa
  Scalar rho_j;      ///< density of j, kg/m^3
};

/// The failed-neighbour slot (`Config::pair_rule`): how a failed (damaged or water) neighbour, or
/// a pair cut by a crack, enters the velocity gradient and the momentum sum of an intact
/// particle. In every rule a failed base particle i (xi_i = 0) has no kernel gradient (paper
/// Eq. 12), and a failed neighbour j enters the momentum sum of an intact i as a stress ghost:
/// zero stress if damaged (dry crack face), the water pressure if water (paper Eq. 6-9).
///
/// Required, for `const P r`, scalar `h` (m), tensor `mg` and a `ghost_pair g`:
/// - `P::failed_in_velocity_gradient` (bool): failed neighbours enter the velocity gradient of
///   intact i (with their own velocity, zero: frozen ghosts; or, with `extrapolates`, moving);
/// - `P::extrapolates` (bool): moving ghosts: failed neighbours (and cut pairs) enter with the
///   velocity v_i + L_i (x_j - x_i); then `r.ghost_correction(mg)` -> tensor gives
///   C_i from Mg_i = -sum_ghosts V_j g_ij dx dx^T, and C_i replaces B_i;
/// - `P::shields` (bool): intact pairs are cut when a failed particle lies between them (per-
///   pair weights kept by the engine, core/tracker.hpp); `r.shield_radius(h)` -> S: a failed
///   particle k cuts the pair i-j when its distance to the segment x_i x_j is below this radius
///   and it projects strictly inside the segment, m;
/// - `P::loads_across_cut_pairs` (bool): a pair cut by a water particle still carries the water
///   pressure as a ghost (moving ghosts: the crack's far face is not a neighbour any more);
/// - `r.ghost_force(g)` -> vector: the acceleration per unit neighbour mass (f = m_j * it).
/// Optional: `r.balances_pressure()` -> bool (with `extrapolates`): when true the engine adds
/// Q_i = Mgp_i C_i to the stored stress of i (`balanced_ghost_force` says why).
/// A new rule is one header with these members: docs/writing-a-policy.md.
template <class P>
concept FailedNeighbourRule =
    requires(const P r, typename P::scalar_type h,
             const ghost_pair<vector_t<typename P::scalar_type, 2>,
                              tensor_t<typename P::scalar_type, 2>, typename P::scalar_type>& g) {
  typename P::scalar_type;
  { P::failed_in_velocity_gradient } -> std::convertible_to<bool>;
  { P::extrapolates } -> std::convertible_to<bool>;
  { P::shields } -> std::convertible_to<bool>;
  { P::loads_across_cut_pairs } -> std::convertible_to<bool>;
  { r.shield_radius(h) } -> std::same_as<typename P::scalar_type>;
  { r.ghost_force(g) } -> std::convertible_to<vector_t<typename P::scalar_type, 2>>;
};

/// The name of the slot's concept before it owned the ghost forces (iksph 0.1).
template <class P>
concept PairRule = FailedNeighbourRule<P>;

/// The frozen ghost of the paper (Eq. 6-9): j carries the stress -p n n^T (n = dx / |dx|) in
/// the usual pair sum (sigma_i/rho_i^2 + sigma_j/rho_j^2) grad W; a dry ghost carries zero.
template <class Vector, class Tensor, class Scalar>
[[nodiscard]] Vector frozen_ghost_force(const ghost_pair<Vector, Tensor, Scalar>& g) {
  const Scalar q = g.pressure / (g.rho_j * g.rho_j);
  return Vector(g.si * g.gw - (q / g.r2) * g.dx.dot(g.gw) * g.dx);
}

/// The moving ghost: i's own stress does no work on j (j's velocity is extrapolated from i), and
/// the water pressure acts on i through the same corrected gradient C_i grad W as i's stress does
/// on its intact neighbours: f = -p / rho_j^2 C_i grad W. At a flat face C_i = 2 I (the kernel
/// sum is 1/2 there); on a curved face C_i corrects the kernel's reach around the curve (without
/// it the load on a water-filled hole is 6-8% too strong, docs/validation.md). A dry ghost is a
/// free surface.
template <class Vector, class Tensor, class Scalar>
[[nodiscard]] Vector moving_ghost_force(const ghost_pair<Vector, Tensor, Scalar>& g) {
  const Scalar q = g.pressure / (g.rho_j * g.rho_j);
  return Vector(-q * (g.bi * g.gw));
}

/// The water force of moving ghosts (`extrapolated_pair_rule`).
enum class water_force : unsigned char {
  legacy,   ///< -p C_i grad W (`moving_ghost_force`): iksph's to session 20, the default
  balanced  ///< -2 p grad W with the pressure moment Q_i (`balanced_ghost_force`)
};

/// The pressure-balanced moving ghost: the water pushes with f = -2 p / rho_j^2 grad W, and the
/// engine adds Q_i = Mgp_i C_i to the stored stress of every particle with water ghosts
/// (Mgp_i = -sum_ghosts V_j p_j g_ij dx dx^T, the ghosts' moment weighted by their pressure;
/// core/passes.hpp). At a uniform state sigma = -p I in the solid with p in the water, the forces
/// then cancel to the lattice's own zeroth-order error, -2 p sum_all V_j grad W (the interior's):
/// Q = p (C - I), so the intact pairs carry (sigma_i C_i + Q_i) + (sigma_j C_j + Q_j) =
/// -2 p I, and the ghosts the other -2 p. With `moving_ghost_force` they do not cancel: the face
/// rows are left with -p sum_intact V_j C_j grad W, a closing load proportional to the in-situ
/// stress (a one-row slit under 10 MPa of confinement opened 0.78 of its unconfined
/// opening at the same net pressure; docs/validation.md, "Slit opening under confinement").
template <class Vector, class Tensor, class Scalar>
[[nodiscard]] Vector balanced_ghost_force(const ghost_pair<Vector, Tensor, Scalar>& g) {
  const Scalar q = g.pressure / (g.rho_j * g.rho_j);
  return Vector((-2 * q) * g.gw);
}

/// The paper's rule, dD_ij = xi_i dW_ij: only the base particle's mark gates
/// the pair. Two intact particles on either side of a one-particle-wide
/// damaged band remain neighbours (support 2h = 2.6 dx), so tension is still
/// transmitted across such a band (../shared/NUMERICS.md item 1).
template <std::floating_point Scalar = double>
struct paper_pair_rule {
  using scalar_type = Scalar;
  static constexpr bool failed_in_velocity_gradient = true;
  static constexpr bool extrapolates = false;
  static constexpr bool shields = false;
  static constexpr bool loads_across_cut_pairs = false;
  [[nodiscard]] constexpr Scalar shield_radius(Scalar) const noexcept { return 0; }
  template <class G>
  [[nodiscard]] auto ghost_force(const G& g) const {
    return frozen_ghost_force(g);
  }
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
  static constexpr bool extrapolates = false;
  static constexpr bool shields = true;
  static constexpr bool loads_across_cut_pairs = false;

  explicit shielded_pair_rule(Scalar radius_over_h = Scalar(0.45)) : k_(radius_over_h) {
    if (!(radius_over_h > 0 && radius_over_h < 2))
      throw std::invalid_argument("shielded_pair_rule: 'radius_over_h' must lie in (0, 2)");
  }
  [[nodiscard]] Scalar shield_radius(Scalar h) const noexcept { return k_ * h; }
  template <class G>
  [[nodiscard]] auto ghost_force(const G& g) const {
    return frozen_ghost_force(g);
  }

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
/// `force` picks the water force: `water_force::legacy` (the default, `moving_ghost_force`) or
/// `water_force::balanced` (`balanced_ghost_force`, with the engine's pressure moment), which
/// balances a uniform in-situ stress.
template <std::floating_point Scalar = double, bool Shield = false>
struct extrapolated_pair_rule {
  using scalar_type = Scalar;
  static constexpr bool failed_in_velocity_gradient = true;
  static constexpr bool extrapolates = true;
  static constexpr bool shields = Shield;
  static constexpr bool loads_across_cut_pairs = true;

  explicit extrapolated_pair_rule(Scalar radius_over_h = Scalar(0.45),
                                  water_force force = water_force::legacy)
      : k_(radius_over_h), force_(force) {
    if (!(radius_over_h > 0 && radius_over_h < 2))
      throw std::invalid_argument("extrapolated_pair_rule: 'radius_over_h' must lie in (0, 2)");
  }
  [[nodiscard]] Scalar shield_radius(Scalar h) const noexcept { return Shield ? k_ * h : 0; }
  /// Whether the engine adds the water ghosts' pressure moment Q_i to the stored stress (an
  /// optional member of the slot: a rule without it is taken as false).
  [[nodiscard]] bool balances_pressure() const noexcept { return force_ == water_force::balanced; }
  /// C_i = (I - Mg_i)^-1 with its eigenvalues clamped at 0.5 (base/bounded_inverse.hpp).
  template <class Tensor>
  [[nodiscard]] Tensor ghost_correction(const Tensor& mg) const {
    return detail::bounded_inverse<Scalar, Tensor::RowsAtCompileTime>(Tensor::Identity() - mg,
                                                                      Scalar(0.5));
  }
  template <class G>
  [[nodiscard]] auto ghost_force(const G& g) const {
    return force_ == water_force::balanced ? balanced_ghost_force(g) : moving_ghost_force(g);
  }

 private:
  Scalar k_;
  water_force force_;
};

static_assert(PairRule<paper_pair_rule<double>>);
static_assert(PairRule<extrapolated_pair_rule<double>>);
static_assert(PairRule<extrapolated_pair_rule<double, true>>);
static_assert(PairRule<shielded_pair_rule<double>>);

/// Whether a failed-neighbour rule can ask for the pressure moment Q_i in the stored stress
/// (it has `r.balances_pressure()`).
template <class P>
concept BalancesPressure = requires(const P r) {
  { r.balances_pressure() } -> std::convertible_to<bool>;
};

}  // namespace iksph
