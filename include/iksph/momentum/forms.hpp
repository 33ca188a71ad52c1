// The form of the momentum equation's stress sum: the optional `momentum` slot of a Config.
#pragma once

#include <concepts>

namespace iksph {

/// What a momentum form provides: `difference`, true for the difference (consistent) sum.
template <class M>
concept MomentumForm = requires {
  { M::difference } -> std::convertible_to<bool>;
};

/// dv_i/dt = sum_j m_j (sigma_i B_i / rho_i^2 + sigma_j B_j / rho_j^2) grad_i W_ij (the default,
/// the paper's Eq. 1). Antisymmetric in i and j, so linear momentum is conserved to round-off,
/// and to first order in strain it is the gradient of the discrete elastic energy. A uniform
/// stress is an equilibrium only where sum_j V_j grad_i W_ij = 0: on a regular lattice away
/// from its edges, not on an irregular particle set (docs/stability.md, perturbed patch test).
struct symmetric_momentum {
  static constexpr bool difference = false;
};

/// dv_i/dt = (1/rho_i) sum_j V_j (sigma_j - sigma_i) B_i grad_i W_ij. Zero for a uniform stress
/// on any particle arrangement; with a gradient correction (B_i = M_i^-1, `randles_libersky`)
/// exact for a linear stress field, so that a uniform strain is an exact discrete equilibrium
/// of an irregular particle set. Not antisymmetric: linear momentum is conserved only to the
/// order of the discretisation error. It has no traction-free surface: the stepper refuses a
/// particle set where a real particle lacks a full kernel support (boundary particles are
/// needed on every side). Use it with `randles_libersky` and `ganzenmueller_hourglass`: without
/// either, the perturbed patch test grows until the guard stops it (tests/stability,
/// test_perturbed_patch.cpp); with both it holds a uniform stress to 5e-6. Viscosity,
/// artificial stress and hourglass control keep their pair forms. Only for configurations
/// without particle states (no fracture, no fluid loading): the ghost-force rules of the
/// fracture slot are written for the symmetric sum.
struct difference_momentum {
  static constexpr bool difference = true;
};

static_assert(MomentumForm<symmetric_momentum> && MomentumForm<difference_momentum>);

/// Config::momentum when the Config names one, else symmetric_momentum.
template <class C>
struct momentum_form_of {
  using type = symmetric_momentum;
};
template <class C>
  requires requires { typename C::momentum; }
struct momentum_form_of<C> {
  using type = typename C::momentum;
};
template <class C>
using momentum_form_t = typename momentum_form_of<C>::type;

}  // namespace iksph
