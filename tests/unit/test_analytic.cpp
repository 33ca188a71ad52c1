// Self-checks of the closed forms in iksph/analytic: Kirsch, Lame, Westergaard, Sneddon, and the
// oscillating plate (boundary values, limits, equilibrium by finite differences, known numbers).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <catch2/catch.hpp>

#include "iksph/analytic/beam.hpp"
#include "iksph/analytic/crack.hpp"
#include "iksph/analytic/kirsch.hpp"

namespace {

constexpr double pi = std::numbers::pi;

struct far_field {
  double sxx, syy;  // compression positive, Pa
};

/// Far-field sets (Pa, compression positive): the paper's A1 (10, 20 MPa), isotropic, one
/// tensile component.
constexpr far_field fields[] = {{10e6, 20e6}, {15e6, 15e6}, {20e6, 5e6}, {-2e6, 8e6}};

}  // namespace

TEST_CASE("kirsch: wall values", "[analytic]") {
  const double a = 0.02;
  for (const auto f : fields) {
    const double scale = std::abs(f.sxx) + std::abs(f.syy);
    // At r = a, s = 1 exactly: s_rr = pw, s_rt = 0 (traction-free or pressurised wall).
    for (const double pw : {0.0, 7e6}) {
      for (const double th : {0.0, 0.4, pi / 4, 1.3, pi / 2, 2.5}) {
        const auto s = iksph::analytic::kirsch(a, pw, f.sxx, f.syy, a, th);
        // 1 - 4s + 3s^2 and 1 + 2s - 3s^2 vanish exactly at s = 1; only sin/cos rounding is left.
        CHECK(std::abs(s.rr - pw) <= 1e-15 * scale + 1e-15 * pw);
        CHECK(std::abs(s.rt) <= 1e-15 * scale);
      }
    }
    // Hoop stress at the wall (pw = 0): 3 Syy - Sxx on the Sxx axis (theta = 0) and
    // 3 Sxx - Syy on the Syy axis (theta = 90 deg; cos(2 theta) = cos(pi) rounds to -1).
    // The closed form sums mean (1 + s) and dev (1 + 3 s^2) in another order than 3 S - S:
    // a few ulp of |S|, so 1e-14 of |Sxx| + |Syy|.
    const auto at0 = iksph::analytic::kirsch(a, 0.0, f.sxx, f.syy, a, 0.0);
    const auto at90 = iksph::analytic::kirsch(a, 0.0, f.sxx, f.syy, a, pi / 2);
    CHECK(at0.tt == Approx(3 * f.syy - f.sxx).margin(1e-14 * scale));
    CHECK(at90.tt == Approx(3 * f.sxx - f.syy).margin(1e-14 * scale));
    // With wall pressure the hoop stress falls by pw (Hubbert-Willis: P_b = 3 Smin - Smax + T).
    const auto pw0 = iksph::analytic::kirsch(a, 5e6, f.sxx, f.syy, a, 0.0);
    CHECK(pw0.tt == Approx(3 * f.syy - f.sxx - 5e6).margin(1e-14 * scale));
    // The hoop stress is least compressive on the larger far-field stress's axis.
    if (f.sxx > f.syy) CHECK(at0.tt < at90.tt);
    if (f.sxx < f.syy) CHECK(at90.tt < at0.tt);
  }
  std::printf("kirsch wall (Sxx, Syy) = (10, 20) MPa: s_tt(0) = %.3f MPa, s_tt(90) = %.3f MPa\n",
              iksph::analytic::kirsch(1.0, 0.0, 10e6, 20e6, 1.0, 0.0).tt / 1e6,
              iksph::analytic::kirsch(1.0, 0.0, 10e6, 20e6, 1.0, pi / 2).tt / 1e6);
}

TEST_CASE("kirsch: far field recovers the remote stress, and the field is in equilibrium",
          "[analytic]") {
  const double a = 0.05;
  for (const auto f : fields) {
    const double scale = std::abs(f.sxx) + std::abs(f.syy);
    for (const double th : {0.0, 0.3, 1.0, 2.2, 4.0}) {
      // At r = 1e4 a the hole terms are O(s) = 1e-8 with coefficients <= 4 + 3 + pw terms:
      // |error| <= 10 s |S|.
      const double r = 1e4 * a, s = (a / r) * (a / r);
      const auto p = iksph::analytic::kirsch(a, 3e6, f.sxx, f.syy, r, th);
      const double c = std::cos(th), sn = std::sin(th);
      CHECK(std::abs(p.rr - (f.sxx * c * c + f.syy * sn * sn)) <= 10 * s * (scale + 3e6));
      CHECK(std::abs(p.tt - (f.sxx * sn * sn + f.syy * c * c)) <= 10 * s * (scale + 3e6));
      CHECK(std::abs(p.rt - (f.syy - f.sxx) * sn * c) <= 10 * s * scale);
    }
    // Polar equilibrium, central differences with step d = 1e-4 a (truncation O(d^2) ~ 1e-8 |S|/a,
    // rounding ~ eps |S| / d ~ 1e-12 |S| / a): residual below 1e-6 |S| / a.
    double worst = 0;
    const double d = 1e-4 * a;
    for (const double r : {1.01 * a, 1.5 * a, 3 * a}) {
      for (const double th : {0.2, 0.9, 2.0}) {
        auto k = [&](double rr, double tt) {
          return iksph::analytic::kirsch(a, 4e6, f.sxx, f.syy, rr, tt);
        };
        const auto c0 = k(r, th);
        const double drr = (k(r + d, th).rr - k(r - d, th).rr) / (2 * d);
        const double drt = (k(r + d, th).rt - k(r - d, th).rt) / (2 * d);
        const double dtrt = (k(r, th + d / r).rt - k(r, th - d / r).rt) / (2 * d / r);
        const double dttt = (k(r, th + d / r).tt - k(r, th - d / r).tt) / (2 * d / r);
        const double e1 = drr + dtrt / r + (c0.rr - c0.tt) / r;
        const double e2 = drt + dttt / r + 2 * c0.rt / r;
        worst = std::max({worst, std::abs(e1) * a / scale, std::abs(e2) * a / scale});
      }
    }
    CHECK(worst <= 1e-6);
  }
}

TEST_CASE("lame: traction-free rim, wall s_rr = -p, and the finite-disc correction to Kirsch",
          "[analytic]") {
  const double p = 10e6;
  for (const double ratio : {0.1, 0.25, 0.5}) {
    const double a = 0.02, b = a / ratio;
    const auto rim = iksph::analytic::lame_disc(a, b, p, b);
    const auto wall = iksph::analytic::lame_disc(a, b, p, a);
    // q = b^2 / r^2 rounds to 1 at r = b, so 1 - q is 0 to an ulp: 1e-15 p.
    CHECK(std::abs(rim.rr) <= 1e-15 * p);
    CHECK(wall.rr == Approx(-p).epsilon(1e-14));  // tension positive: wall compressed by p
    CHECK(wall.rt == 0.0);
    // s_rr + s_tt is uniform (2 p a^2 / (b^2 - a^2)).
    CHECK(wall.rr + wall.tt == Approx(rim.rr + rim.tt).epsilon(1e-13));
    // Radial equilibrium d s_rr / dr + (s_rr - s_tt) / r = 0, central differences.
    const double r = 0.5 * (a + b), d = 1e-5 * a;
    const auto c = iksph::analytic::lame_disc(a, b, p, r);
    const double drr = (iksph::analytic::lame_disc(a, b, p, r + d).rr -
                        iksph::analytic::lame_disc(a, b, p, r - d).rr) /
                       (2 * d);
    CHECK(std::abs(drr + (c.rr - c.tt) / r) <= 1e-6 * p / a);
    // Kirsch (compression positive) with only pw = p: hoop tension p at the wall. The disc's
    // is (a^2 + b^2) / (b^2 - a^2) times that: 2.02 % more at a/b = 0.1.
    const double kirsch_tt = -iksph::analytic::kirsch(a, p, 0.0, 0.0, a, 0.0).tt;
    const double excess = wall.tt / kirsch_tt - 1;
    std::printf("lame a/b = %.2f: wall hoop %.4f MPa vs Kirsch %.4f MPa (+%.3f %%)\n", ratio,
                wall.tt / 1e6, kirsch_tt / 1e6, 100 * excess);
    CHECK(excess == Approx(2 * a * a / (b * b - a * a)).epsilon(1e-12));
    if (ratio == 0.1) CHECK(std::abs(100 * excess - 2.02) < 0.01);
  }
}

TEST_CASE("westergaard: crack faces, the crack line ahead of the tip, K_I, equilibrium",
          "[analytic]") {
  for (const double nu : {0.14, 0.3}) {
    const double dp = 1e6, a = 0.05;
    // Faces (|x| < a, y = +-0): sigma_yy = -dp, sigma_xy = 0 (loaded by the pressure only).
    for (const double x : {-0.049, -0.03, 0.0, 0.01, 0.045}) {
      for (const double y : {0.0, -0.0}) {
        const auto s = iksph::analytic::westergaard(dp, a, nu, x, y);
        // Re Z vanishes on the cut up to the rounding of complex sqrt/division: 1e-12 dp.
        CHECK(s.yy == Approx(-dp).margin(1e-12 * dp));
        CHECK(std::abs(s.xy) <= 1e-12 * dp);
        CHECK(s.zz == Approx(nu * (s.xx + s.yy)).margin(1e-12 * dp));
      }
    }
    // Ahead of the tips (|x| > a, y = 0): sigma_xx = sigma_yy = dp (|x| / sqrt(x^2 - a^2) - 1).
    for (const double x : {0.0501, 0.06, 0.1, 0.5, -0.06, -0.2}) {
      const auto s = iksph::analytic::westergaard(dp, a, nu, x, 0.0);
      const double expected = dp * (std::abs(x) / std::sqrt(x * x - a * a) - 1);
      // Complex sqrt and division vs the real formula: a few ulp of Z ~ dp |x| / sqrt(x^2-a^2)
      // (at most 23 dp at x = 1.002 a): 1e-12 relative to |Z|.
      const double zabs = dp * std::abs(x) / std::sqrt(x * x - a * a);
      CHECK(std::abs(s.xx - expected) <= 1e-12 * zabs);
      CHECK(std::abs(s.yy - expected) <= 1e-12 * zabs);
      CHECK(std::abs(s.xy) <= 1e-12 * zabs);
    }
    // Near the tip the singular part sigma_yy + dp = Re Z behaves as K_I / sqrt(2 pi r) with
    // K_I = dp sqrt(pi a): Re Z sqrt(2 pi r) / K_I = (1 + r/a) / sqrt(1 + r / 2a) = 1 + 3r/(4a),
    // 7.5e-7 at r = 1e-6 a; rounding of (a + r) - a adds eps a / r = 2e-10. Tolerance 1e-5.
    // (sigma_yy itself carries the uniform -dp, a relative -sqrt(2 r / a) = -1.4e-3 here.)
    const double r = 1e-6 * a;
    const double k_meas =
        (iksph::analytic::westergaard(dp, a, nu, a + r, 0.0).yy + dp) * std::sqrt(2 * pi * r);
    const double k_exact = dp * std::sqrt(pi * a);
    std::printf(
        "westergaard nu = %.2f: K_I from the tip field %.6e Pa m^0.5, dp sqrt(pi a) = "
        "%.6e (rel %.1e)\n",
        nu, k_meas, k_exact, std::abs(k_meas / k_exact - 1));
    CHECK(std::abs(k_meas / k_exact - 1) <= 1e-5);
    // Far away the face-pressure field decays like (a / |z|)^2: at |z| = 1000 a, below 1e-5 dp.
    const auto far = iksph::analytic::westergaard(dp, a, nu, 30.0, 40.0);
    CHECK(std::abs(far.xx) + std::abs(far.yy) + std::abs(far.xy) <= 1e-5 * dp);
    // Cartesian equilibrium off the crack line, central differences (step d = 1e-5 a:
    // truncation ~ (d / dist)^2 ~ 1e-8 dp / a, rounding ~ eps dp / d ~ 1e-11 dp / a).
    double worst = 0;
    const double d = 1e-5 * a;
    for (const auto& [x, y] : {std::pair{0.02, 0.01}, std::pair{0.06, -0.004},
                               std::pair{-0.07, 0.03}, std::pair{0.0, 0.05}}) {
      auto w = [&](double xx, double yy) {
        return iksph::analytic::westergaard(dp, a, nu, xx, yy);
      };
      const double fx =
          (w(x + d, y).xx - w(x - d, y).xx) / (2 * d) + (w(x, y + d).xy - w(x, y - d).xy) / (2 * d);
      const double fy =
          (w(x + d, y).xy - w(x - d, y).xy) / (2 * d) + (w(x, y + d).yy - w(x, y - d).yy) / (2 * d);
      worst = std::max({worst, std::abs(fx) * a / dp, std::abs(fy) * a / dp});
    }
    CHECK(worst <= 1e-6);
  }
}

TEST_CASE("averaged westergaard and the continuum non-local initiation of a Griffith crack",
          "[analytic]") {
  using iksph::analytic::averaged_westergaard;
  using iksph::analytic::nonlocal_rankine_initiation;
  using iksph::analytic::westergaard;
  const double a = 0.02, nu = 0.14, st = 25.5e6;
  // Mean-value property: off the crack, sigma_xx + sigma_yy = 2 Re Z - 2 dp is harmonic, so its
  // average over any disc clear of the crack with a radial weight is its centre value; only the
  // quadrature error is left (smooth integrand: ~1e-10 here). The deviatoric part is not
  // harmonic: its average differs (the check that the average is not the point value).
  for (const auto& [x0, y0, lc] :
       {std::tuple{3 * a, 2 * a, 0.1 * a}, std::tuple{a, 0.8 * a, 0.5 * a},
        std::tuple{-1.5 * a, 0.0, 0.4 * a}}) {
    const auto avg = averaged_westergaard(a, nu, lc, x0, y0);
    const auto pt = westergaard(1.0, a, nu, x0, y0);
    CHECK(std::abs((avg.xx + avg.yy) - (pt.xx + pt.yy)) <= 1e-8);
    CHECK(std::abs(avg.zz - pt.zz) <= 1e-8);
  }
  // At the tip: l_c = a/2 (the slit of docs/validation.md, "Regularised initiation"). The
  // midpoint rule converges: 80 x 160 against 160 x 320 within 1e-3 (measured 2.4e-4; the
  // r^-1/2 singularity inside the disc limits the order).
  const auto coarse = nonlocal_rankine_initiation(st, a, nu, 0.01);
  const auto fine = nonlocal_rankine_initiation(st, a, nu, 0.01, 160, 320);
  std::printf(
      "non-local Rankine at a Griffith crack, a = 2 cm, l_c = 1 cm: %.4f MPa (%.4f MPa "
      "at 2 x the points), the average peaks %.3f l_c ahead of the tip\n",
      coarse.pressure / 1e6, fine.pressure / 1e6, (coarse.x - a) / 0.01);
  CHECK(std::abs(coarse.pressure / fine.pressure - 1) <= 1e-3);
  CHECK(coarse.x > a);  // ahead of the tip, inside the averaging radius
  CHECK(coarse.x < a + 0.01);
  // Small l_c: the K field dominates, p = sigma_t sqrt(l_c) / (C K per Pa) (1 + O(sqrt(l_c/a))):
  // p / sqrt(l_c) at l_c / a = 1/100, 1/400, 1/1600 approaches a limit with differences that
  // halve for each quartering of l_c (the O(sqrt(l_c / a)) correction): ratio 2 +- 10%.
  double q[3];
  const double f[3] = {0.01, 0.0025, 0.000625};
  for (int k = 0; k < 3; ++k)
    q[k] = nonlocal_rankine_initiation(st, a, nu, f[k] * a).pressure / std::sqrt(f[k] * a);
  const double ratio = (q[0] - q[1]) / (q[1] - q[2]);
  std::printf("non-local Rankine, small l_c: p / sqrt(l_c) %.5g %.5g %.5g, difference ratio %.3f\n",
              q[0], q[1], q[2], ratio);
  CHECK(ratio == Approx(2.0).epsilon(0.1));
  CHECK_THROWS_AS(nonlocal_rankine_initiation(st, a, nu, 0.0), std::invalid_argument);
}

TEST_CASE("sneddon: opening profile, maximum and volume", "[analytic]") {
  // The paper's rock and the verification crack (half-length 0.05 m, net pressure 1 MPa).
  const double e = 17e9, nu = 0.14, dp = 1e6, a = 0.05;
  const double w0 = iksph::analytic::sneddon_opening(e, nu, dp, a, 0.0);
  const double w0_exact = 4 * (1 - nu * nu) * dp * a / e;
  std::printf("sneddon: max opening %.6e m (4 (1 - nu^2) dp a / E = %.6e m)\n", w0, w0_exact);
  CHECK(w0 == Approx(w0_exact).epsilon(1e-15));
  CHECK(iksph::analytic::sneddon_opening(e, nu, dp, a, a) == 0.0);
  CHECK(iksph::analytic::sneddon_opening(e, nu, dp, a, 1.5 * a) == 0.0);
  CHECK(iksph::analytic::sneddon_opening(e, nu, dp, a, -1.5 * a) == 0.0);
  CHECK(iksph::analytic::sneddon_opening(e, nu, dp, a, 0.3 * a) ==
        iksph::analytic::sneddon_opening(e, nu, dp, a, -0.3 * a));
  // Elliptical: (w / w0)^2 + (x / a)^2 = 1.
  for (const double x : {0.01, 0.03, 0.049}) {
    const double w = iksph::analytic::sneddon_opening(e, nu, dp, a, x);
    CHECK((w / w0) * (w / w0) + (x / a) * (x / a) == Approx(1.0).epsilon(1e-14));
  }
  // Volume per thickness 2 pi (1 - nu^2) dp a^2 / E: Simpson on x = a sin t (smooth integrand
  // a cos t w(a sin t), 2000 intervals: error ~ h^4, far below 1e-10).
  const int n = 2000;
  const double h = pi / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = -pi / 2 + k * h;
    const double f =
        a * std::cos(t) * iksph::analytic::sneddon_opening(e, nu, dp, a, a * std::sin(t));
    sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * f;
  }
  const double volume = sum * h / 3;
  const double v_exact = 2 * pi * (1 - nu * nu) * dp * a * a / e;
  CHECK(volume == Approx(v_exact).epsilon(1e-10));
}

TEST_CASE("plate: Gray's oscillating plate period and mode shape", "[analytic]") {
  const double e = 2e6, nu = 0.3975, rho = 1000, l = 0.2, h = 0.02;
  const double omega = iksph::analytic::plate_omega(e, nu, rho, l, h);
  const double period = 2 * pi / omega;
  std::printf(
      "plate_omega (E = 2 MPa, nu = 0.3975, rho = 1000, L = 0.2, H = 0.02): omega = %.6f "
      "rad/s, period = %.6f s (quoted 0.254 s, %+.3f %%)\n",
      omega, period, 100 * (period / 0.254 - 1));
  CHECK(std::abs(period / 0.254 - 1) <= 0.005);
  // Scaling omega ~ H / L^2.
  CHECK(iksph::analytic::plate_omega(e, nu, rho, 2 * l, h) == Approx(omega / 4).epsilon(1e-14));
  CHECK(iksph::analytic::plate_omega(e, nu, rho, l, 2 * h) == Approx(2 * omega).epsilon(1e-14));

  // Mode shape: kL = 1.875104 is the first root of 1 + cos(kL) cosh(kL) = 0 (cantilever).
  const double kl = 1.875104068711961, k = kl / l;
  CHECK(std::abs(1 + std::cos(kl) * std::cosh(kl)) <= 1e-14);
  const double vf = 0.01, c0 = std::sqrt(e / (3 * (1 - 2 * nu)) / rho);
  auto v = [&](double x) { return iksph::analytic::plate_mode_velocity(x, l, vf, c0); };
  // Clamped end: v = 0 (exactly: cos 0 - cosh 0 = 0, sin 0 - sinh 0 = 0); free end: v = vf c0.
  CHECK(v(0.0) == 0.0);
  CHECK(v(l) == Approx(vf * c0).epsilon(1e-13));
  // Slope zero at the clamp; bending moment (v'') and shear (v''') zero at the free end.
  // Central differences with d = 1e-3 L: truncation ~ (k d)^2 ~ 4e-6 relative, rounding of the
  // third difference ~ eps vf c0 / d^3 ~ 1e-7 of (k^3 vf c0): tolerance 1e-4 of each scale.
  const double d = 1e-3 * l, amp = vf * c0;
  const double slope0 = (v(d) - v(-d)) / (2 * d);
  const double curv_l = (v(l + d) - 2 * v(l) + v(l - d)) / (d * d);
  const double shear_l =
      (v(l + 2 * d) - 2 * v(l + d) + 2 * v(l - d) - v(l - 2 * d)) / (2 * d * d * d);
  std::printf("plate mode: v'(0) = %.2e, v''(L) = %.2e, v'''(L) = %.2e (scales %.2e, %.2e, %.2e)\n",
              slope0, curv_l, shear_l, k * amp, k * k * amp, k * k * k * amp);
  CHECK(std::abs(slope0) <= 1e-4 * k * amp);
  CHECK(std::abs(curv_l) <= 1e-4 * k * k * amp);
  CHECK(std::abs(shear_l) <= 1e-4 * k * k * k * amp);
}
