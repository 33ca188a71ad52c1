// Closed forms of a pressurised straight crack: Sneddon's opening and the Westergaard field.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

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

/// The largest principal stress of a plane-strain crack_stress, max(in-plane major, sigma_zz):
/// what Rankine judges.
template <class Scalar>
Scalar major_principal(const crack_stress<Scalar>& s) {
  const Scalar c = (s.xx + s.yy) / 2, d = std::hypot((s.xx - s.yy) / 2, s.xy);
  return std::max(c + d, s.zz);
}

/// The Westergaard field (per unit face pressure, dp = 1) averaged around (x0, y0) with the
/// bell weight of fracture/regularised.hpp, w(r) = (1 - r^2 / lc^2)^2 for r < lc: the continuum
/// limit of `regularised<>` at a pressurised crack |x| < a in an infinite plate (the crack line
/// has no area, so nothing is left out). Midpoint rule in polar coordinates about (x0, y0), `nr`
/// radii by `nt` angles (the r^-1/2 tip singularity is integrable; 80 x 160 is converged to
/// about 1e-4, tests/unit/test_analytic.cpp).
template <class Scalar>
crack_stress<Scalar> averaged_westergaard(Scalar a, Scalar nu, Scalar lc, Scalar x0, Scalar y0,
                                          int nr = 80, int nt = 160) {
  crack_stress<Scalar> sum{0, 0, 0, 0};
  Scalar wsum = 0;
  const Scalar two_pi = Scalar(6.283185307179586476925286766559);
  for (int i = 0; i < nr; ++i) {
    const Scalar r = (Scalar(i) + Scalar(0.5)) / Scalar(nr) * lc;
    const Scalar q = 1 - (r / lc) * (r / lc);
    const Scalar w = q * q * r;  // r: the polar area element
    for (int k = 0; k < nt; ++k) {
      const Scalar t = (Scalar(k) + Scalar(0.5)) / Scalar(nt) * two_pi;
      Scalar y = y0 + r * std::sin(t);
      if (y == 0) y = std::numeric_limits<Scalar>::min();  // off the crack line
      const auto s = westergaard(Scalar(1), a, nu, x0 + r * std::cos(t), y);
      sum.xx += w * s.xx;
      sum.yy += w * s.yy;
      sum.xy += w * s.xy;
      sum.zz += w * s.zz;
      wsum += w;
    }
  }
  return {sum.xx / wsum, sum.yy / wsum, sum.xy / wsum, sum.zz / wsum};
}

/// The continuum initiation of a regularised Rankine criterion (strength sigma_t, material
/// length lc) at a pressurised Griffith crack |x| < a of an infinite plate in plane strain.
template <class Scalar>
struct nonlocal_initiation {
  Scalar pressure;  ///< face pressure at which the averaged s1 first reaches sigma_t, Pa
  Scalar x;         ///< where, on the crack's line ahead of the tip (x > 0 side), m
  Scalar s1;        ///< the averaged s1 per unit pressure there
};

/// The face pressure at which max over points x0 on the crack's line of s1(averaged Westergaard
/// field at x0) reaches sigma_t; s1 = max(in-plane major principal stress, sigma_zz), as Rankine
/// judges plane strain. The field is linear in the pressure, so p = sigma_t / max s1(per Pa).
/// The maximum lies ahead of the tip (x0 in (a - lc, a + 2 lc) is scanned in steps of lc/20,
/// then refined by golden section) and on the line by symmetry (mode I). What regularised<>
/// converges to as dx -> 0 when the crack faces carry the pressure and the boundary is far.
/// Throws std::invalid_argument for non-positive a, lc or sigma_t.
template <class Scalar>
nonlocal_initiation<Scalar> nonlocal_rankine_initiation(Scalar sigma_t, Scalar a, Scalar nu,
                                                        Scalar lc, int nr = 80, int nt = 160) {
  if (!(a > 0) || !(lc > 0) || !(sigma_t > 0))
    throw std::invalid_argument("nonlocal_rankine_initiation: 'a', 'lc' and 'sigma_t' must be > 0");
  const auto s1_at = [&](Scalar x0) {
    return major_principal(averaged_westergaard(a, nu, lc, x0, Scalar(0), nr, nt));
  };
  Scalar best_x = a, best = s1_at(a);
  const Scalar step = lc / 20;
  for (int k = -20; k <= 40; ++k) {
    const Scalar x0 = a + Scalar(k) * step;
    const Scalar v = s1_at(x0);
    if (v > best) best = v, best_x = x0;
  }
  Scalar lo = best_x - step, hi = best_x + step;  // golden section on the bracket
  const Scalar g = Scalar(0.6180339887498948482);
  Scalar x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = s1_at(x1), f2 = s1_at(x2);
  for (int it = 0; it < 30; ++it) {
    if (f1 > f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = s1_at(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = s1_at(x2);
    }
  }
  const Scalar xm = f1 > f2 ? x1 : x2, fm = std::max(f1, f2);
  if (fm > best) best = fm, best_x = xm;
  return {sigma_t / best, best_x, best};
}

}  // namespace iksph::analytic
