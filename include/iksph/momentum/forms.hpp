// The form of the momentum equation's stress sum: the optional `momentum` slot of a Config.
#pragma once

#include <concepts>

#include "iksph/base/types.hpp"

namespace iksph {

/// A momentum form owns the stress part of the momentum sum of a row (core/stepper.hpp). For
/// `M m`, a tensor `sigma` (Pa), density `rho`, `const T* b` (B_i, or null), a row sum `M::row<V>`
/// `sum` and a pair `p` (base/pair_term.hpp):
/// - `M::difference` (bool): true for a form that is not antisymmetric (no free surface: the
///   stepper refuses a particle set whose Shepard sum is below 0.8 somewhere, and particle
///   states);
/// - `M::clean_sweep` (bool): the stepper's clean-row sweep implements the form (only the
///   symmetric one); else every row takes the general loop;
/// - `M::particle_stress(sigma, rho, b)` -> T: what the stepper stores per particle as s_i;
/// - `M::pair_stress(sum, p)` -> T: the pair stress that multiplies grad W (the pair terms add
///   theirs); a form may instead accumulate into `sum`;
/// - `M::finish(sum, rho_i, acc)`: adds what `sum` holds to the acceleration of the row.
template <class M>
concept MomentumForm = requires {
  { M::difference } -> std::convertible_to<bool>;
  { M::clean_sweep } -> std::convertible_to<bool>;
};

/// dv_i/dt = sum_j m_j (sigma_i B_i / rho_i^2 + sigma_j B_j / rho_j^2) grad_i W_ij (the default,
/// the paper's Eq. 1). Antisymmetric in i and j, so linear momentum is conserved to round-off,
/// and to first order in strain it is the gradient of the discrete elastic energy. A uniform
/// stress is an equilibrium only where sum_j V_j grad_i W_ij = 0: on a regular lattice away
/// from its edges, not on an irregular particle set (docs/stability.md, perturbed patch test).
struct symmetric_momentum {
  static constexpr bool difference = false;
  static constexpr bool clean_sweep = true;
  template <class Vector>
  struct row {};

  template <class Tensor, class Scalar>
  [[nodiscard]] static Tensor particle_stress(const Tensor& sigma, Scalar rho, const Tensor* b) {
    Tensor s = sigma / (rho * rho);
    if (b != nullptr) s = s * *b;
    return s;
  }
  template <class Vector, class Pair>
  [[nodiscard]] static auto pair_stress(row<Vector>&, const Pair& p) {
    return typename Pair::tensor_type(p.si + p.sj);
  }
  template <class Vector, class Scalar>
  static void finish(const row<Vector>&, Scalar, Vector&) {}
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
  static constexpr bool clean_sweep = false;
  template <class Vector>
  struct row {
    Vector sum = Vector::Zero();
  };

  template <class Tensor, class Scalar>
  [[nodiscard]] static Tensor particle_stress(const Tensor& sigma, Scalar, const Tensor*) {
    return sigma;  // B_i multiplies the kernel gradient in the pair sum
  }
  template <class Vector, class Pair>
  [[nodiscard]] static auto pair_stress(row<Vector>& sum, const Pair& p) {
    sum.sum.noalias() += p.vol_j * ((p.sj - p.si) * (p.bi * p.gw));
    return Pair::tensor_type::Zero().eval();
  }
  template <class Vector, class Scalar>
  static void finish(const row<Vector>& sum, Scalar rho_i, Vector& acc) {
    acc += sum.sum / rho_i;
  }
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
