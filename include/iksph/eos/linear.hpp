// Linear equation of state p = K (rho/rho0 - 1): small-strain solids without energy.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>
#include <string>

#include "iksph/eos/concept.hpp"

namespace iksph {

/// p = K eta, eta = rho/rho0 - 1 (Pa, compression positive). The first term
/// of the Mie-Grueneisen Hugoniot; reads no energy, so the energy equation is
/// compiled out.
template <std::floating_point Scalar = double>
struct linear_eos {
  using scalar_type = Scalar;
  static constexpr bool uses_energy = false;

  /// K: bulk modulus, Pa (> 0). rho0: reference density, kg/m^3 (> 0).
  linear_eos(Scalar K, Scalar rho0) : k_(K), rho0_(rho0), k_over_rho0_(K / rho0) {
    if (!(K > 0) || !std::isfinite(K))
      throw std::invalid_argument("linear_eos: 'K' (bulk modulus) must be finite and > 0 Pa");
    if (!(rho0 > 0) || !std::isfinite(rho0))
      throw std::invalid_argument("linear_eos: 'rho0' must be finite and > 0 kg/m^3");
  }

  [[nodiscard]] Scalar pressure(Scalar rho, Scalar /*e*/) const noexcept {
    return k_over_rho0_ * rho - k_;
  }
  [[nodiscard]] Scalar reference_density() const noexcept { return rho0_; }
  [[nodiscard]] Scalar bulk_modulus() const noexcept { return k_; }
  /// Density at which the pressure equals p (inverse of `pressure`).
  [[nodiscard]] Scalar density_at(Scalar p) const noexcept { return rho0_ * (1 + p / k_); }

 private:
  Scalar k_, rho0_, k_over_rho0_;
};

static_assert(EquationOfState<linear_eos<double>>);
static_assert(EquationOfState<linear_eos<float>>);

}  // namespace iksph
