// Isotropic linear-elastic constants from Young's modulus and Poisson's ratio.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>
#include <string>

namespace iksph {

/// Elastic constants of an isotropic solid, SI units (Pa, kg/m^3, m/s).
template <std::floating_point Scalar = double>
struct elastic_material {
  Scalar young;    ///< E, Pa
  Scalar poisson;  ///< nu, -
  Scalar density;  ///< rho0, kg/m^3

  /// Checks E > 0, -1 < nu < 0.5, rho0 > 0; throws std::invalid_argument naming the field.
  static elastic_material from_young(Scalar E, Scalar nu, Scalar rho0) {
    if (!(E > 0) || !std::isfinite(E))
      throw std::invalid_argument(
          "elastic_material: 'E' (Young's modulus) must be finite and > 0 Pa, got " +
          std::to_string(E));
    if (!(nu > -1 && nu < Scalar(0.5)))
      throw std::invalid_argument(
          "elastic_material: 'nu' (Poisson's ratio) must lie in (-1, 0.5), got " +
          std::to_string(nu));
    if (!(rho0 > 0) || !std::isfinite(rho0))
      throw std::invalid_argument(
          "elastic_material: 'rho0' (density) must be finite and > 0 kg/m^3, got " +
          std::to_string(rho0));
    return {E, nu, rho0};
  }

  /// Bulk modulus K = E / (3 (1 - 2 nu)), Pa.
  [[nodiscard]] Scalar bulk_modulus() const { return young / (3 * (1 - 2 * poisson)); }
  /// Shear modulus G = E / (2 (1 + nu)), Pa.
  [[nodiscard]] Scalar shear_modulus() const { return young / (2 * (1 + poisson)); }
  /// Plane-strain modulus E' = E / (1 - nu^2), Pa.
  [[nodiscard]] Scalar plane_strain_modulus() const { return young / (1 - poisson * poisson); }
  /// P-wave speed c_p = sqrt((K + 4G/3) / rho0), m/s (plane strain and 3D alike).
  [[nodiscard]] Scalar p_wave_speed() const {
    return std::sqrt((bulk_modulus() + Scalar(4) / 3 * shear_modulus()) / density);
  }
  /// Shear-wave speed c_s = sqrt(G / rho0), m/s.
  [[nodiscard]] Scalar s_wave_speed() const { return std::sqrt(shear_modulus() / density); }
  /// Bulk sound speed c0 = sqrt(K / rho0), m/s.
  [[nodiscard]] Scalar bulk_sound_speed() const { return std::sqrt(bulk_modulus() / density); }
};

}  // namespace iksph
