// Mie-Grueneisen equation of state (paper Eq. 3) with a cubic Hugoniot.
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include "iksph/eos/concept.hpp"

namespace iksph {

/// Mie-Grueneisen EOS, paper Eq. 3 as ../shared/METHOD.md reads it:
///   p = (1 - Gamma eta / 2) p_H + Gamma rho e,  eta = rho/rho0 - 1,
///   p_H = a0 eta + b0 eta^2 + c0 eta^3 (eta > 0),  p_H = a0 eta (eta <= 0),
/// a0 = rho0 C0^2 = K. Units: Pa, kg/m^3, J/kg; p compression positive.
/// References: Libersky et al., J. Comput. Phys. 109 (1993); Gray, Monaghan &
/// Swift, CMAME 190 (2001).
template <std::floating_point Scalar = double>
struct mie_grueneisen {
  using scalar_type = Scalar;
  static constexpr bool uses_energy = true;

  struct parameters {
    Scalar rho0;       ///< reference density, kg/m^3 (> 0)
    Scalar a0;         ///< = K, bulk modulus, Pa (> 0)
    Scalar b0 = 0;     ///< quadratic Hugoniot coefficient, Pa
    Scalar c0 = 0;     ///< cubic Hugoniot coefficient, Pa
    Scalar gamma = 0;  ///< Grueneisen parameter Gamma, - (>= 0)
  };

  explicit mie_grueneisen(const parameters& prm) : p_(prm) {
    if (!(prm.rho0 > 0) || !std::isfinite(prm.rho0))
      throw std::invalid_argument("mie_grueneisen: 'rho0' must be finite and > 0 kg/m^3");
    if (!(prm.a0 > 0) || !std::isfinite(prm.a0))
      throw std::invalid_argument("mie_grueneisen: 'a0' (= K) must be finite and > 0 Pa");
    if (!(prm.gamma >= 0) || !std::isfinite(prm.gamma))
      throw std::invalid_argument("mie_grueneisen: 'gamma' must be finite and >= 0");
    if (!std::isfinite(prm.b0) || !std::isfinite(prm.c0))
      throw std::invalid_argument("mie_grueneisen: 'b0' and 'c0' must be finite");
    inv_rho0_ = 1 / prm.rho0;
  }

  [[nodiscard]] Scalar pressure(Scalar rho, Scalar e) const noexcept {
    const Scalar eta = rho * inv_rho0_ - 1;
    const Scalar ph = eta > 0 ? eta * (p_.a0 + eta * (p_.b0 + eta * p_.c0)) : p_.a0 * eta;
    return (1 - Scalar(0.5) * p_.gamma * eta) * ph + p_.gamma * rho * e;
  }
  [[nodiscard]] Scalar reference_density() const noexcept { return p_.rho0; }
  [[nodiscard]] Scalar bulk_modulus() const noexcept { return p_.a0; }
  [[nodiscard]] const parameters& params() const noexcept { return p_; }

 private:
  parameters p_;
  Scalar inv_rho0_ = 1;
};

static_assert(EquationOfState<mie_grueneisen<double>>);

}  // namespace iksph
