// Monaghan artificial viscosity (the paper's T_ij).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <stdexcept>

#include "iksph/viscosity/concept.hpp"

namespace iksph {

/// Monaghan (1992, Annu. Rev. Astron. Astrophys. 30) artificial viscosity:
///   mu_ij = h vr / (r^2 + eta^2 h^2),  vr = v_ij . x_ij < 0,
///   Pi_ij = (-alpha c mu_ij + beta mu_ij^2) / rho_bar,  else 0.
/// Defaults alpha = 1, beta = 1, eta^2 = 0.01 (Monaghan's usual values; the
/// paper gives none). Dissipates only approaching pairs.
template <std::floating_point Scalar = double>
struct monaghan_viscosity {
  using scalar_type = Scalar;
  static constexpr bool enabled = true;

  Scalar alpha = 1;    ///< linear (bulk) coefficient, - (>= 0)
  Scalar beta = 1;     ///< quadratic (von Neumann-Richtmyer) coefficient, - (>= 0)
  Scalar eta2 = 0.01;  ///< singularity guard eta^2, - (> 0)

  /// Throws std::invalid_argument naming the offending field.
  void validate() const {
    if (!(alpha >= 0) || !std::isfinite(alpha))
      throw std::invalid_argument("monaghan_viscosity: 'alpha' must be finite and >= 0");
    if (!(beta >= 0) || !std::isfinite(beta))
      throw std::invalid_argument("monaghan_viscosity: 'beta' must be finite and >= 0");
    if (!(eta2 > 0) || !std::isfinite(eta2))
      throw std::invalid_argument("monaghan_viscosity: 'eta2' must be finite and > 0");
  }

  /// Pi_ij in (m/s)^2 / (kg/m^3); 0 for receding pairs (vr >= 0). One division and no branch
  /// (the momentum pass's hot loop): with s = h min(vr, 0) / ((r^2 + eta^2 h^2) rho_bar),
  /// mu = s rho_bar and Pi = -alpha c s + beta s^2 rho_bar.
  [[nodiscard]] Scalar pi(Scalar vr, Scalar r2, Scalar h, Scalar c, Scalar rho_bar) const noexcept {
    const Scalar s = h * std::min(vr, Scalar(0)) / ((r2 + eta2 * h * h) * rho_bar);
    return s * (beta * s * rho_bar - alpha * c);
  }
};

static_assert(ArtificialViscosity<monaghan_viscosity<double>>);

}  // namespace iksph
