// The hourglass-control slot: a pair force against zero-energy (zig-zag) modes.
#pragma once

#include <concepts>

namespace iksph {

/// Hourglass control after Ganzenmueller, CMAME 286 (2015) 87: every pair
/// i-j of real particles is pulled towards the separation predicted by the
/// mean deformation gradient, x_ij -> F_bar X_ij (X the reference
/// separation, F integrated per particle by dF/dt = L F). The force on i is
///   a_i += -k sum_j V_j W(r_ij) / (rho_i r_ij^2) (F_bar X_ij - x_ij),
/// antisymmetric in i-j (momentum exact) and zero for any homogeneous
/// deformation (so it does not stiffen smooth fields beyond O(dx^2)).
///
/// Required, for `const H hg` and Young's modulus `E` (Pa, from the EOS's K
/// and the stress model's G): `H::enabled` (constexpr bool; false compiles
/// the term and the per-particle F out) and `hg.stiffness(E)` -> S, k in Pa.
template <class H>
concept HourglassControl = requires(const H hg, typename H::scalar_type e) {
  typename H::scalar_type;
  { H::enabled } -> std::convertible_to<bool>;
  { hg.stiffness(e) } -> std::same_as<typename H::scalar_type>;
};

/// No hourglass control (empty; compiled out).
template <std::floating_point Scalar = double>
struct no_hourglass_control {
  using scalar_type = Scalar;
  static constexpr bool enabled = false;
  [[nodiscard]] constexpr Scalar stiffness(Scalar) const noexcept { return 0; }
};

static_assert(HourglassControl<no_hourglass_control<double>>);

}  // namespace iksph
