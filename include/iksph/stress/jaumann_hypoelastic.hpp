// Hypoelastic deviatoric stress with the Jaumann rate (paper Eq. 4-5), plane strain or 3D.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include "iksph/base/types.hpp"
#include "iksph/stress/concept.hpp"

namespace iksph {

/// Paper Eq. 4-5 (Libersky et al. 1993):
///   tau_dot = 2 G (D - tr(D)/3 I) + Omega tau - tau Omega,
/// D = (L + L^T)/2 the strain rate, Omega = (L - L^T)/2 the spin ("torsion
/// tensor" R of the paper; tau R^T + R tau = Omega tau - tau Omega).
/// In 2D plane strain D_zz = 0 and the spin has no z part, so the
/// out-of-plane deviator evolves as tau_zz_dot = -2 G tr(D) / 3; carrying it
/// gives sigma_zz = nu (sigma_xx + sigma_yy) for linear elasticity.
/// G: shear modulus, Pa. Rates in Pa/s.
template <int Dim, std::floating_point Scalar = double>
  requires SpatialDimension<Dim>
struct jaumann_hypoelastic {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  using tensor_type = tensor_t<Scalar, Dim>;

  explicit jaumann_hypoelastic(Scalar G) : g_(G) {
    if (!(G > 0) || !std::isfinite(G))
      throw std::invalid_argument(
          "jaumann_hypoelastic: 'G' (shear modulus) must be finite and > 0 Pa");
  }

  [[nodiscard]] deviatoric_rate<Scalar, Dim> rate(const tensor_type& L, const tensor_type& tau,
                                                  Scalar /*tau_zz*/) const noexcept {
    const tensor_type d = Scalar(0.5) * (L + L.transpose());
    const tensor_type w = Scalar(0.5) * (L - L.transpose());
    const Scalar third_tr = d.trace() / 3;
    deviatoric_rate<Scalar, Dim> r;
    r.in_plane = 2 * g_ * (d - third_tr * tensor_type::Identity()) + w * tau - tau * w;
    if constexpr (Dim == 2) r.zz = -2 * g_ * third_tr;
    return r;
  }
  [[nodiscard]] Scalar shear_modulus() const noexcept { return g_; }

 private:
  Scalar g_;
};

static_assert(StressModel<jaumann_hypoelastic<2>>);
static_assert(StressModel<jaumann_hypoelastic<3>>);

}  // namespace iksph
