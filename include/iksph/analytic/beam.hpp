// Closed forms for elastic dynamics: the clamped oscillating plate (Gray, Monaghan & Swift 2001).
#pragma once

#include <cmath>

namespace iksph::analytic {

/// Cantilever plate of free length L, thickness H (plane strain), clamped at
/// x = 0, first mode k L = 1.875104 (Gray, Monaghan & Swift 2001, Sect. 6):
/// omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)). Returns omega, rad/s.
template <class Scalar>
Scalar plate_omega(Scalar E, Scalar nu, Scalar rho, Scalar L, Scalar H) {
  const Scalar k = Scalar(1.875104068711961) / L;
  return std::sqrt(E * H * H * k * k * k * k / (12 * rho * (1 - nu * nu)));
}

/// Initial transverse velocity of the first mode at distance x from the
/// clamp: v_y = vf c0 [M (cos kx - cosh kx) - N (sin kx - sinh kx)] / Q, with
/// M = sin kL + sinh kL, N = cos kL + cosh kL, Q = 2 (cos kL sinh kL - sin kL cosh kL).
template <class Scalar>
Scalar plate_mode_velocity(Scalar x, Scalar L, Scalar vf, Scalar c0) {
  const Scalar k = Scalar(1.875104068711961) / L, kl = k * L;
  const Scalar m = std::sin(kl) + std::sinh(kl), n = std::cos(kl) + std::cosh(kl);
  const Scalar q = 2 * (std::cos(kl) * std::sinh(kl) - std::sin(kl) * std::cosh(kl));
  return vf * c0 *
         (m * (std::cos(k * x) - std::cosh(k * x)) - n * (std::sin(k * x) - std::sinh(k * x))) / q;
}

}  // namespace iksph::analytic
