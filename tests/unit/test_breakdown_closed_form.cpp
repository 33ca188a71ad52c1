// Closed forms of the breakdown case (examples/cases/breakdown_case.hpp): Hubbert-Willis, the
// Mohr-Coulomb breakdown solved on the Kirsch field, and its first-row (r > a) variant.
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "iksph/fracture/mohr_coulomb.hpp"

#include "cases/breakdown_case.hpp"
#include "support/throws.hpp"

namespace {

using iksph::cases::borehole_stress;
using iksph::cases::breakdown_pressure;
constexpr double pi = std::numbers::pi;
constexpr double a = 0.05;
constexpr double nu = 0.14;
constexpr double st = 25.5e6;  // the paper's tensile strength

/// Far fields (S_max along x, S_min along y), compression positive, Pa.
constexpr std::array<std::array<double, 2>, 4> fields{
    {{0, 0}, {10e6, 5e6}, {15e6, 5e6}, {20e6, 12e6}}};

}  // namespace

TEST_CASE("breakdown: Hubbert-Willis values", "[breakdown]") {
  CHECK(iksph::cases::hubbert_willis(0, 0, st) == st);
  CHECK(iksph::cases::hubbert_willis(10e6, 5e6, st) == Approx(30.5e6).epsilon(1e-15));
  CHECK(iksph::cases::hubbert_willis(15e6, 5e6, st) == Approx(25.5e6).epsilon(1e-15));
}

TEST_CASE("breakdown: Kirsch principal stresses and plane-strain sigma_zz", "[breakdown]") {
  for (const auto& f : fields) {
    const borehole_stress b{f[0], f[1], nu};
    for (const double pw : {0.0, 12e6, 40e6}) {
      // Wall, S_max axis: radial -pw, hoop pw - (3 S_min - S_max), sigma_zz = -nu (3 S_min - S_max)
      // (tension positive), the last independent of pw.
      const double hoop = pw - (3 * f[1] - f[0]), zz = -nu * (3 * f[1] - f[0]);
      std::array<double, 3> want{-pw, hoop, zz};
      std::sort(want.begin(), want.end(), [](double x, double y) { return x > y; });
      const auto got = iksph::cases::kirsch_principal(a, pw, b, a, 0.0);
      for (int k = 0; k < 3; ++k) CHECK(got[k] == Approx(want[k]).margin(1e-7 * (f[0] + pw + st)));
      // sigma_zz = nu (s_rr + s_tt) at any point: the trace of the three principal stresses is
      // (1 + nu) times the in-plane trace, and the in-plane trace does not depend on pw.
      for (const double r : {a, 1.3 * a, 3 * a})
        for (const double th : {0.0, 0.7, pi / 2}) {
          const auto p = iksph::cases::kirsch_principal(a, pw, b, r, th);
          const auto q = iksph::cases::kirsch_principal(a, 0.0, b, r, th);
          const auto k = iksph::analytic::kirsch(a, pw, f[0], f[1], r, th);
          CHECK(p[0] + p[1] + p[2] ==
                Approx(-(1 + nu) * (k.rr + k.tt)).margin(1e-6 * (f[0] + pw + 1)));
          CHECK(p[0] + p[1] + p[2] == Approx(q[0] + q[1] + q[2]).margin(1e-6 * (f[0] + pw + 1)));
        }
    }
  }
}

TEST_CASE("breakdown: failure margins agree with the criteria", "[breakdown]") {
  const iksph::mohr_coulomb<> mc;  // paper: c 25 MPa, phi 45 deg, sigma_t 25.5 MPa
  const iksph::rankine<> rk;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-80e6, 40e6);
  int checked = 0;
  for (int n = 0; n < 20000; ++n) {
    std::array<double, 3> s{u(gen), u(gen), u(gen)};
    std::sort(s.begin(), s.end(), [](double x, double y) { return x > y; });
    const double gm = iksph::cases::failure_margin(mc, s), gr = iksph::cases::failure_margin(rk, s);
    if (std::abs(gm) > 1 && std::abs(gr) > 1) {
      CHECK((gm >= 0) == (mc.evaluate(s[0], s[1], s[2]) != iksph::failure_mode::none));
      CHECK((gr >= 0) == (rk.evaluate(s[0], s[1], s[2]) != iksph::failure_mode::none));
      ++checked;
    }
  }
  CHECK(checked > 19000);
}

TEST_CASE("breakdown: Rankine at the wall is Hubbert-Willis; bisection residual tiny",
          "[breakdown]") {
  const iksph::rankine<> rk(st);
  for (const auto& f : fields) {
    const borehole_stress b{f[0], f[1], nu};
    const auto s = breakdown_pressure(rk, a, b, a, 0.0);
    INFO("S_max " << f[0] << " S_min " << f[1]);
    CHECK(!s.fails_unpressurised);
    CHECK(s.mode == iksph::failure_mode::tensile);
    CHECK(s.pressure == Approx(iksph::cases::hubbert_willis(f[0], f[1], st)).epsilon(1e-12));
    // The margin is linear in pw with slope 1 here: the bracket 1e-13 P_b bounds the residual.
    CHECK(s.residual >= 0);
    CHECK(s.residual < 1e-12 * s.pressure);
    CHECK(s.iterations > 30);
    // The wall's critical angle is the S_max axis (theta = 0 mod pi), with the same value.
    const auto ring = iksph::cases::ring_breakdown_pressure(rk, a, b, a);
    CHECK(ring.solution.pressure == Approx(s.pressure).epsilon(1e-10));
    if (f[0] > f[1]) CHECK(std::min(ring.theta, pi - ring.theta) < 1e-6);
  }
}

TEST_CASE("breakdown: Rankine at the first row r1 = a + dx/2 (closed form on the axis)",
          "[breakdown]") {
  const iksph::rankine<> rk(st);
  for (const auto& f : fields) {
    const borehole_stress b{f[0], f[1], nu};
    for (const double r1 : {a * (1 + 0.5 / 8), a * (1 + 0.5 / 4), 1.5 * a}) {
      // Hoop tension on the axis, tension positive: pw s - mean (1 + s) + dev (1 + 3 s^2).
      const double s = (a / r1) * (a / r1), mean = (f[0] + f[1]) / 2, dev = (f[0] - f[1]) / 2;
      const double want = (st + mean * (1 + s) - dev * (1 + 3 * s * s)) / s;
      const auto got = breakdown_pressure(rk, a, b, r1, 0.0);
      CHECK(got.pressure == Approx(want).epsilon(1e-12));
      const auto ring = iksph::cases::ring_breakdown_pressure(rk, a, b, r1);
      CHECK(ring.solution.pressure <= got.pressure * (1 + 1e-12));
      CHECK(ring.solution.pressure == Approx(want).epsilon(1e-9));
      CHECK(ring.r == r1);
    }
    // The first-row value tends to the wall value as r1 -> a.
    const double hw = iksph::cases::hubbert_willis(f[0], f[1], st);
    CHECK(breakdown_pressure(rk, a, b, a * (1 + 1e-9), 0.0).pressure == Approx(hw).epsilon(1e-8));
    // And is higher than it away from the wall (the hoop stress decays with r).
    CHECK(breakdown_pressure(rk, a, b, a * 1.0625, 0.0).pressure > hw);
  }
}

TEST_CASE("breakdown: Mohr-Coulomb closed form and its limits", "[breakdown]") {
  const double c = 25e6, phi = pi / 4;
  const iksph::mohr_coulomb<> mc(c, phi, st);
  // No far field: radial -P, hoop +P, sigma_zz 0: shear (P - (-P))/2 = c cos(phi), P = 17.68 MPa,
  // below sigma_t, so the shear branch breaks the wall first.
  {
    const auto s = breakdown_pressure(mc, a, borehole_stress{0, 0, nu}, a, 0.3);
    CHECK(s.pressure == Approx(c * std::cos(phi)).epsilon(1e-12));
    CHECK(s.mode == iksph::failure_mode::shear);
    CHECK(s.residual >= 0);
    CHECK(s.residual < 1e-6);
  }
  for (const auto& f : fields) {
    INFO("S_max " << f[0] << " S_min " << f[1]);
    const borehole_stress b{f[0], f[1], nu};
    const auto s = breakdown_pressure(mc, a, b, a, 0.0);
    const double want = iksph::cases::mohr_coulomb_wall_breakdown(f[0], f[1], c, phi, st);
    CHECK(s.pressure == Approx(want).epsilon(1e-12));
    CHECK(s.residual >= 0);
    CHECK(s.residual < 1e-12 * s.pressure);
    // Limits: huge cohesion leaves the tension cut-off alone (Hubbert-Willis); phi = 0 with a huge
    // tensile strength is Tresca, (s1 - s3)/2 = c: P = c + (3 S_min - S_max)/2.
    const iksph::mohr_coulomb<> tension_only(1e15, phi, st);
    CHECK(breakdown_pressure(tension_only, a, b, a, 0.0).pressure ==
          Approx(iksph::cases::hubbert_willis(f[0], f[1], st)).epsilon(1e-12));
    CHECK(breakdown_pressure(tension_only, a, b, a, 0.0).mode == iksph::failure_mode::tensile);
    const iksph::mohr_coulomb<> tresca(10e6, 0, 1e15);
    CHECK(breakdown_pressure(tresca, a, b, a, 0.0).pressure ==
          Approx(10e6 + (3 * f[1] - f[0]) / 2).epsilon(1e-12));
  }
  // The paper's (10, 5) MPa: 17.68 + 2.5 (1 + 0.7071) = 21.95 MPa, shear, below Hubbert-Willis.
  const auto s = breakdown_pressure(mc, a, borehole_stress{10e6, 5e6, nu}, a, 0.0);
  CHECK(s.pressure == Approx(21.945e6).epsilon(1e-4));
  CHECK(s.mode == iksph::failure_mode::shear);
}

TEST_CASE("breakdown: a wall that fails without pressure is flagged", "[breakdown]") {
  const iksph::mohr_coulomb<> mc;
  // 60/5 MPa: the hoop stress at theta = 90 deg is 3*60 - 5 = 175 MPa compression, a shear
  // breakout at pw = 0.
  const auto s = breakdown_pressure(mc, a, borehole_stress{60e6, 5e6, nu}, a, pi / 2);
  CHECK(s.fails_unpressurised);
  CHECK(s.pressure == 0);
  CHECK(s.mode == iksph::failure_mode::shear);
  CHECK(s.residual >= 0);
}

TEST_CASE("breakdown: bad input names the field", "[breakdown]") {
  using iksph::testing::require_throws_naming;
  const iksph::rankine<> rk;
  const borehole_stress b{10e6, 5e6, nu};
  require_throws_naming([&] { (void)breakdown_pressure(rk, 0.0, b, a, 0.0); }, "'a'");
  require_throws_naming([&] { (void)breakdown_pressure(rk, a, b, 0.9 * a, 0.0); }, "'r'");
  require_throws_naming([&] { (void)breakdown_pressure(rk, a, b, a, NAN); }, "'theta'");
  require_throws_naming(
      [&] {
        (void)breakdown_pressure(rk, a, borehole_stress{10e6, 5e6, 0.5}, a, 0.0);
      },
      "poisson");
  require_throws_naming([&] { (void)iksph::cases::ring_breakdown_pressure(rk, a, b, a, 2); },
                        "samples");
  iksph::cases::breakdown_parameters prm;
  prm.rate = 0;
  require_throws_naming([&] { prm.validate(); }, "'rate'");
  prm = {};
  prm.cells_per_radius = 1;
  require_throws_naming([&] { prm.validate(); }, "'cells_per_radius'");
  prm = {};
  prm.half_width = prm.radius;
  require_throws_naming([&] { prm.validate(); }, "'half_width'");
}
