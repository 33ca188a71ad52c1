// Closed forms of a pressurised straight crack: Sneddon's opening and the Westergaard field.
#pragma once

#include <cmath>
#include <complex>

namespace iksph::analytic {

/// Opening (both faces) of a crack |x| < a under net pressure dp (Pa) in
/// plane strain: w(x) = 4 (1 - nu^2) dp / E sqrt(a^2 - x^2), m.
template <class Scalar>
Scalar sneddon_opening(Scalar E, Scalar nu, Scalar dp, Scalar a, Scalar x) {
  const Scalar q = a * a - x * x;
  return q > 0 ? 4 * (1 - nu * nu) * dp / E * std::sqrt(q) : Scalar(0);
}

/// In-plane stress of a crack |x| < a, y = 0 loaded by face pressure dp only,
/// tension positive (Westergaard; ../shared/VALIDATION.md Sect. 3). Add the
/// remote field afterwards.
template <class Scalar>
struct crack_stress {
  Scalar xx, yy, xy, zz;
};

template <class Scalar>
crack_stress<Scalar> westergaard(Scalar dp, Scalar a, Scalar nu, Scalar x, Scalar y) {
  using C = std::complex<Scalar>;
  const C z(x, y);
  const C s = std::sqrt(z - a) * std::sqrt(z + a);
  const C zz = dp * z / s;
  const C dz = -dp * a * a / (s * s * s);
  crack_stress<Scalar> r;
  r.xx = zz.real() - y * dz.imag() - dp;
  r.yy = zz.real() + y * dz.imag() - dp;
  r.xy = -y * dz.real();
  r.zz = nu * (r.xx + r.yy);
  return r;
}

}  // namespace iksph::analytic
