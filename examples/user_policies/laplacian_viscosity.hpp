// A user-written pair term (iksph/base/pair_term.hpp): a physical (Laplacian) viscosity between
// neighbours, after Morris, Fox & Zhu (1997), added to the momentum sum through Config::pair_terms.
// Nothing in the library knows this type.
#pragma once

#include <stdexcept>

#include "iksph/base/pair_term.hpp"

namespace user {

/// dv_i/dt += sum_j m_j (2 mu / (rho_i rho_j)) (x_ij . grad_i W_ij) /
/// (r^2 + eta^2 h^2) v_ij: a shear viscosity mu (Pa s) that acts on the relative velocity of
/// neighbours. Antisymmetric in i and j (linear momentum is conserved), zero for a rigid
/// translation, and it dissipates: x_ij . grad W <= 0 for a kernel that falls with r.
template <class Scalar = double>
struct laplacian_viscosity {
  static constexpr bool enabled = true;

  Scalar mu = 1e3;     ///< dynamic viscosity, Pa s (>= 0)
  Scalar eta2 = 0.01;  ///< singularity guard eta^2 (> 0)

  void validate() const {
    if (!(mu >= 0)) throw std::invalid_argument("laplacian_viscosity: 'mu' must be >= 0 Pa s");
    if (!(eta2 > 0)) throw std::invalid_argument("laplacian_viscosity: 'eta2' must be > 0");
  }
  /// Once, when the stepper is built: keep h.
  template <class Kernel>
  void setup(const iksph::term_setup<Kernel, Scalar>& s) {
    h2_ = s.h * s.h;
  }
  /// The pair's force per unit m_j, added to f; its heating (power per unit mass, times 2) to
  /// `heat`: m_j times the force per unit m_j dotted with v_ij.
  template <class Pair, class Vector>
  void force(const Pair& p, Vector& f, Scalar& heat) const {
    const auto& ps = p.ps;
    const Scalar rho_i = ps.rho[p.i], rho_j = ps.rho[p.j];
    const Scalar k = 2 * mu / (rho_i * rho_j) * p.dx.dot(p.gw) / (p.r2 + eta2 * h2_);
    const Vector vij = ps.v[p.i] - ps.v[p.j];
    f += k * vij;
    heat -= ps.mass[p.j] * k * vij.squaredNorm();
  }

 private:
  Scalar h2_ = 0;
};

static_assert(iksph::PairTerm<laplacian_viscosity<>>);

}  // namespace user
