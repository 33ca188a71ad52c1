// Closed-form stresses around a circular hole: Kirsch (infinite plate) and Lame (finite disc).
#pragma once

#include <cmath>

namespace iksph::analytic {

/// Polar stress components, Pa.
template <class Scalar = double>
struct polar_stress {
  Scalar rr, tt, rt;
};

/// Kirsch solution (Poulos & Davis; ../shared/VALIDATION.md Sect. 1), plane
/// strain, COMPRESSION POSITIVE as in the geomechanics literature: hole of
/// radius a, wall pressure pw, far field sxx along x and syy along y, at
/// radius r >= a and angle theta from the x axis. s = (a/r)^2.
template <class Scalar>
polar_stress<Scalar> kirsch(Scalar a, Scalar pw, Scalar sxx, Scalar syy, Scalar r, Scalar theta) {
  const Scalar s = (a / r) * (a / r);
  const Scalar mean = (sxx + syy) / 2, dev = (sxx - syy) / 2;
  const Scalar c2 = std::cos(2 * theta), s2 = std::sin(2 * theta);
  return {mean * (1 - s) + dev * (1 - 4 * s + 3 * s * s) * c2 + pw * s,
          mean * (1 + s) - dev * (1 + 3 * s * s) * c2 - pw * s,
          -dev * (1 + 2 * s - 3 * s * s) * s2};
}

/// Lame solution for a disc of outer radius b with a hole of radius a,
/// internal pressure p and traction-free rim, TENSION POSITIVE (exact):
/// s_rr = p a^2/(b^2-a^2) (1 - b^2/r^2), s_tt = p a^2/(b^2-a^2) (1 + b^2/r^2).
template <class Scalar>
polar_stress<Scalar> lame_disc(Scalar a, Scalar b, Scalar p, Scalar r) {
  const Scalar k = p * a * a / (b * b - a * a), q = b * b / (r * r);
  return {k * (1 - q), k * (1 + q), Scalar(0)};
}

}  // namespace iksph::analytic
