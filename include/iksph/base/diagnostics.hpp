// Global diagnostics of a particle set: kinetic and elastic energy, momentum.
#pragma once

#include <cstddef>

#include "iksph/base/particles.hpp"

namespace iksph::detail {

/// sum m |v|^2 / 2 over real particles, J (J/m in 2D).
template <int Dim, class Scalar>
[[nodiscard]] Scalar kinetic_energy(const particle_set<Dim, Scalar>& ps) {
  Scalar k = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) k += ps.mass[i] * ps.v[i].squaredNorm();
  return k / 2;
}

/// sum V_i (p^2 / (2K) + tau:tau / (4G)) over real particles (tau_zz included in 2D), J.
template <int Dim, class Scalar>
[[nodiscard]] Scalar elastic_energy(const particle_set<Dim, Scalar>& ps, Scalar k, Scalar g) {
  Scalar u = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    Scalar tt = ps.tau[i].squaredNorm();
    if constexpr (Dim == 2) tt += ps.tau_zz[i] * ps.tau_zz[i];
    u += ps.mass[i] / ps.rho[i] * (ps.p[i] * ps.p[i] / (2 * k) + tt / (4 * g));
  }
  return u;
}

/// sum m v over real particles, kg m/s.
template <int Dim, class Scalar>
[[nodiscard]] vector_t<Scalar, Dim> momentum(const particle_set<Dim, Scalar>& ps) {
  vector_t<Scalar, Dim> m = vector_t<Scalar, Dim>::Zero();
  for (std::size_t i = 0; i < ps.n_real; ++i) m += ps.mass[i] * ps.v[i];
  return m;
}

}  // namespace iksph::detail
