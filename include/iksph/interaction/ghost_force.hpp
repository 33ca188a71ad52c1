// The pair force of a failed neighbour (a stress ghost) on an intact particle (paper Eq. 6-9, 13).
#pragma once

#include "iksph/base/types.hpp"

namespace iksph::detail {

/// Acceleration per unit neighbour mass that a failed particle j exerts on an intact particle i
/// (f = m_j * ghost_force(...)). `gw` is the kernel gradient grad_i W_ij, `dx` = x_i - x_j,
/// `r2` = |dx|^2, `p_l` the water pressure of j (0 for a dry damaged particle), `rho_j` its
/// density.
/// - Frozen ghosts (the paper's rule, `Extrapolated = false`): j carries the stress
///   -p_l n n^T (n = dx / |dx|) in the usual pair sum (sigma_i/rho_i^2 + sigma_j/rho_j^2) grad W;
///   `si_or_ci` is sigma_i B_i / rho_i^2 (B = I without correction). A dry ghost carries zero
///   stress.
/// - Moving ghosts (`extrapolated_pair_rule`): i's own stress does no work on j (j's velocity is
///   extrapolated from i), and the water pressure acts on i through the same corrected gradient
///   C_i grad W as i's stress does on its intact neighbours: f = -p_l / rho_j^2 C_i grad W, with
///   `si_or_ci` = C_i = (I - Mg_i)^-1. At a flat face C_i = 2 I (the kernel sum is 1/2 there);
///   on a curved face C_i corrects the kernel's reach around the curve (without it the load on a
///   water-filled hole is 6-8% too strong, docs/validation.md). A dry ghost is a free surface.
template <bool Extrapolated, class Tensor, class Vector, class Scalar>
[[nodiscard]] Vector ghost_force(const Tensor& si_or_ci, const Vector& gw, const Vector& dx,
                                 Scalar r2, Scalar p_l, Scalar rho_j) {
  const Scalar q = p_l / (rho_j * rho_j);
  if constexpr (Extrapolated) {
    return Vector(-q * (si_or_ci * gw));
  } else {
    return Vector(si_or_ci * gw - (q / r2) * dx.dot(gw) * dx);
  }
}

}  // namespace iksph::detail
