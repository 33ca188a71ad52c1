// Fracture: the Mohr-Coulomb and Rankine criteria on their envelopes, principal stresses, the
// paper's loading schedule, and, through the stepper, water particle discrimination (Sect. 4.2),
// the pair rules across a damaged band, and failure events under a uniform initial stress.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/base/principal.hpp"
#include "iksph/base/state.hpp"
#include "iksph/boundary/concept.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/eos/linear.hpp"
#include "iksph/eos/mie_grueneisen.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/block.hpp"

#include "support/throws.hpp"

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180;

using vec2 = iksph::vector_t<double, 2>;
using tens2 = iksph::tensor_t<double, 2>;
using tens3 = iksph::tensor_t<double, 3>;
using iksph::failure_mode;

using iksph::testing::require_throws_naming;

// The paper's rock (Sect. 6.2; density from METHOD.md).
constexpr double rock_E = 17e9, rock_nu = 0.14, rock_rho = 2600;
constexpr double paper_c = 25e6, paper_phi = 45 * deg, paper_st = 25.5e6;

/// s1 on the shear envelope for a given s3: (s1 - s3)/2 = c cos(phi) - (s1 + s3)/2 sin(phi).
double shear_envelope_s1(double c, double phi, double s3) {
  return (2 * c * std::cos(phi) + s3 * (1 - std::sin(phi))) / (1 + std::sin(phi));
}

/// Smallest s > lo at which `fires(s)` holds, by bisection on [lo, hi] (fires(lo) false,
/// fires(hi) true) down to adjacent doubles.
template <class F>
double bisect_threshold(F&& fires, double lo, double hi) {
  REQUIRE(!fires(lo));
  REQUIRE(fires(hi));
  for (int it = 0; it < 200 && std::nextafter(lo, hi) < hi; ++it) {
    const double mid = lo + (hi - lo) / 2;
    (fires(mid) ? hi : lo) = mid;
  }
  return hi;
}

// ---- stepper helpers ------------------------------------------------------------------------

/// The 2P-IKSPH preset with free surfaces (no confining layer): small blocks for unit tests.
struct free_two_phase : iksph::presets::two_phase_iksph<2> {
  using boundary = iksph::no_boundary;
};

template <class Config>
struct shielded : Config {
  using pair_rule = iksph::shielded_pair_rule<double>;
};

/// The elastic solid with a fracture criterion (and, by default, the paper's pair rule).
template <class Criterion>
struct fracturing_solid : iksph::presets::elastic_solid<2> {
  using fracture = Criterion;
};

/// Policies of the paper's rock for a Config with a linear or Mie-Grueneisen EOS, h = 1.3 dx.
template <class Config>
typename iksph::stepper<Config>::policies rock_policies(double dx) {
  using st = iksph::stepper<Config>;
  using eos_t = typename Config::eos;
  const auto mat = iksph::elastic_material<>::from_young(rock_E, rock_nu, rock_rho);
  auto make_eos = [&] {
    if constexpr (std::is_same_v<eos_t, iksph::mie_grueneisen<double>>)
      return eos_t({mat.density, mat.bulk_modulus()});
    else
      return eos_t(mat.bulk_modulus(), mat.density);
  };
  return typename st::policies{typename Config::kernel(1.3 * dx), make_eos(),
                               typename Config::stress_model(mat.shear_modulus()),
                               typename Config::integrator()};
}

using block2 = iksph::scene::lattice_block<2, double>;

block2 rock_block(int nx, int ny, double dx) {
  return iksph::scene::make_block<2>({vec2::Zero(), vec2(nx * dx, ny * dx)}, dx, rock_rho);
}

std::size_t site(const block2& b, std::int64_t i, std::int64_t j) {
  return static_cast<std::size_t>(b.site[static_cast<std::size_t>(b.site_index({i, j}))]);
}

constexpr auto st_intact = static_cast<std::uint8_t>(iksph::particle_state::intact);
constexpr auto st_damaged = static_cast<std::uint8_t>(iksph::particle_state::damaged);
constexpr auto st_water = static_cast<std::uint8_t>(iksph::particle_state::water);

}  // namespace

// ---- Mohr-Coulomb --------------------------------------------------------------------------
// Tolerances: states are put 1e-9 (relative to the stress scale of the state) inside or outside
// an envelope. Evaluating either side of the criterion costs a few roundings, a few 1e-16
// relative, so a 1e-9 offset is decided correctly with a margin of about 1e6.

TEST_CASE("mohr_coulomb: tension cut-off fires exactly at s1 = sigma_t", "[fracture]") {
  // A cut-off below the apex c cot(phi) = 25 MPa, so that it bounds the envelope (with the
  // paper's sigma_t = 25.5 MPa it does not: see the next case).
  const double st = 5e6;
  const iksph::mohr_coulomb<> mc(paper_c, paper_phi, st);
  for (const double s3 : {st, 0.0, -5e6}) {
    const double in = st * (1 - 1e-9), out = st * (1 + 1e-9);
    const double mid = (in + s3) / 2;
    INFO("s3 = " << s3);
    CHECK(mc.evaluate(in, mid, std::min(s3, in)) == failure_mode::none);
    CHECK(mc.evaluate(st, mid, s3) == failure_mode::tensile);  // s1 >= sigma_t: on it fires
    CHECK(mc.evaluate(out, mid, s3) == failure_mode::tensile);
  }
  // Beyond both branches the tensile cut-off is reported (it is tested first).
  CHECK(mc.evaluate(30e6, 0, -100e6) == failure_mode::tensile);
}

TEST_CASE("mohr_coulomb: shear envelope (s1 - s3)/2 = c cos(phi) - (s1 + s3)/2 sin(phi)",
          "[fracture]") {
  struct prm {
    double c, phi, st;
  };
  // The paper's rock, a lower-friction rock and the Tresca limit (phi = 0). sigma_t is high
  // enough in the last two that only the shear branch is met.
  for (const prm p :
       {prm{paper_c, paper_phi, paper_st}, prm{10e6, 30 * deg, 1e9}, prm{10e6, 0.0, 1e9}}) {
    const iksph::mohr_coulomb<> mc(p.c, p.phi, p.st);
    for (const double s3 : {-150e6, -100e6, -50e6, -20e6, 0.0, 10e6}) {
      const double s1 = shear_envelope_s1(p.c, p.phi, s3);
      if (s1 < s3 || s1 >= p.st) continue;  // not a sorted state on the shear branch
      const double d = 1e-9 * std::max({std::abs(s1), std::abs(s3), p.c});
      INFO("c = " << p.c << " phi = " << p.phi << " s3 = " << s3 << " s1* = " << s1);
      // s2 does not enter Mohr-Coulomb: any value between s3 and s1 gives the same answer.
      for (const double w : {0.0, 0.5, 1.0}) {
        const double s2 = s3 + w * (s1 - d - s3);
        CHECK(mc.evaluate(s1 - d, s2, s3) == failure_mode::none);
        CHECK(mc.evaluate(s1 + d, s2, s3) == failure_mode::shear);
      }
    }
  }
}

TEST_CASE("mohr_coulomb: the paper's rock fails in shear at 20.71 MPa in uniaxial tension",
          "[fracture]") {
  const iksph::mohr_coulomb<> mc;  // defaults: the paper's c, phi, sigma_t
  CHECK(mc.cohesion() == paper_c);
  CHECK(mc.friction_angle() == Approx(paper_phi).epsilon(1e-15));
  CHECK(mc.tensile_strength() == paper_st);
  const double c = paper_c, phi = paper_phi;

  // Uniaxial tension s1 = s, s2 = s3 = 0.
  const double t_closed = 2 * c * std::cos(phi) / (1 + std::sin(phi));
  const double t = bisect_threshold(
      [&](double s) { return mc.evaluate(s, 0, 0) != failure_mode::none; }, 0, 30e6);
  std::printf("mohr_coulomb uniaxial tension: bisection %.9g Pa, closed form %.9g Pa, rel %.2e\n",
              t, t_closed, std::abs(t - t_closed) / t_closed);
  CHECK(std::abs(t - t_closed) <= 1e-6 * t_closed);
  CHECK(t == Approx(20.71e6).epsilon(5e-4));  // the value quoted by METHOD.md (4 digits)
  CHECK(mc.evaluate(t, 0, 0) == failure_mode::shear);
  CHECK(t < paper_st);  // shear comes first, not the cut-off

  // Uniaxial compression s3 = -s: the unconfined compressive strength 2 c cos(phi)/(1 - sin phi).
  const double ucs_closed = 2 * c * std::cos(phi) / (1 - std::sin(phi));
  const double ucs = bisect_threshold(
      [&](double s) { return mc.evaluate(0, 0, -s) != failure_mode::none; }, 0, 500e6);
  std::printf("mohr_coulomb uniaxial compression: bisection %.9g Pa, closed form %.9g Pa\n", ucs,
              ucs_closed);
  CHECK(std::abs(ucs - ucs_closed) <= 1e-6 * ucs_closed);
  CHECK(mc.evaluate(0, 0, -ucs) == failure_mode::shear);

  // Pure (hydrostatic) tension at sigma_t fires the tensile branch (tested first).
  CHECK(mc.evaluate(paper_st, paper_st, paper_st) == failure_mode::tensile);
  // The shear apex lies at c cot(phi) = 25 MPa, below sigma_t = 25.5 MPa: hydrostatic tension
  // fails in shear there, and on the whole line s1 = sigma_t (1 - 1e-9) every sorted state is
  // already outside the shear envelope, so the cut-off is never the first branch met on a
  // continuous path with the paper's parameters.
  const double apex = c / std::tan(phi);
  CHECK(mc.evaluate(apex * (1 - 1e-9), apex * (1 - 1e-9), apex * (1 - 1e-9)) == failure_mode::none);
  CHECK(mc.evaluate(apex * (1 + 1e-9), apex * (1 + 1e-9), apex * (1 + 1e-9)) ==
        failure_mode::shear);
  const double s1 = paper_st * (1 - 1e-9);
  std::size_t not_shear = 0;
  for (double s3 = -200e6; s3 <= s1; s3 += 0.5e6)
    not_shear += mc.evaluate(s1, s3, s3) != failure_mode::shear;
  CHECK(not_shear == 0);
}

TEST_CASE("mohr_coulomb: compression-only states inside the envelope stay intact", "[fracture]") {
  const iksph::mohr_coulomb<> mc;
  struct state {
    double s1, s2, s3;
    failure_mode expected;
  };
  // The paper's confinements (compression positive 5-20 MPa) and deeper ones; hydrostatic
  // compression never fails; a large deviator does (on the compressive side of the envelope).
  for (const state s :
       {state{-5e6, -10e6, -10e6, failure_mode::none},
        state{-10e6, -15e6, -20e6, failure_mode::none},
        state{-1e6, -1e6, -100e6, failure_mode::none}, state{-1e9, -1e9, -1e9, failure_mode::none},
        state{-1e6, -5e6, -150e6, failure_mode::shear}, state{0, 0, -200e6, failure_mode::shear}}) {
    INFO(s.s1 << " " << s.s2 << " " << s.s3);
    CHECK(mc.evaluate(s.s1, s.s2, s.s3) == s.expected);
  }
}

TEST_CASE("rankine: fires at s1 = sigma_t only", "[fracture]") {
  const iksph::rankine<> rk;
  CHECK(rk.tensile_strength() == paper_st);
  const double st = paper_st;
  for (const double s3 : {-10e9, -100e6, 0.0, st * (1 - 1e-9)}) {
    INFO("s3 = " << s3);
    CHECK(rk.evaluate(st * (1 - 1e-9), s3, s3) == failure_mode::none);
    CHECK(rk.evaluate(st, s3, s3) == failure_mode::tensile);
    CHECK(rk.evaluate(st * (1 + 1e-9), s3, s3) == failure_mode::tensile);
  }
  // No shear branch: a deviator that Mohr-Coulomb calls shear is intact for Rankine.
  CHECK(rk.evaluate(0, 0, -1e9) == failure_mode::none);
  const iksph::rankine<> zero(0);
  CHECK(zero.evaluate(0, 0, 0) == failure_mode::tensile);
  CHECK(zero.evaluate(-1e-300, -1, -1) == failure_mode::none);
}

TEST_CASE("fracture criteria and pair rules reject bad parameters, naming them", "[fracture]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {-1.0, nan, inf}) {
    require_throws_naming([&] { iksph::mohr_coulomb<>(bad, 0.5, 1e6); }, "cohesion");
    require_throws_naming([&] { iksph::mohr_coulomb<>(1e6, 0.5, bad); }, "tensile_strength");
    require_throws_naming([&] { static_cast<void>(iksph::rankine<>(bad)); }, "tensile_strength");
  }
  for (const double bad : {-0.1, pi / 2, 2.0, nan})
    require_throws_naming([&] { iksph::mohr_coulomb<>(1e6, bad, 1e6); }, "friction_angle");
  CHECK_NOTHROW(iksph::mohr_coulomb<>(0, 0, 0));  // the closed ends of the ranges are valid
  CHECK_NOTHROW(iksph::rankine<>(0));
  for (const double bad : {0.0, -0.5, 2.0, nan})
    require_throws_naming([&] { static_cast<void>(iksph::shielded_pair_rule<>(bad)); },
                          "radius_over_h");
  CHECK(iksph::shielded_pair_rule<>().shield_radius(2.0) == Approx(0.9).epsilon(4 * eps));
}

// ---- principal stresses --------------------------------------------------------------------

TEST_CASE("principal_stresses: 2D plane strain sorts the in-plane pair with sigma_zz",
          "[fracture]") {
  auto diag = [](double a, double b) {
    tens2 t = tens2::Zero();
    t(0, 0) = a;
    t(1, 1) = b;
    return t;
  };
  using arr = std::array<double, 3>;
  CHECK(iksph::principal_stresses<double, 2>(diag(3, 1), 2) == arr{3, 2, 1});
  CHECK(iksph::principal_stresses<double, 2>(diag(1, 3), 5) == arr{5, 3, 1});
  CHECK(iksph::principal_stresses<double, 2>(diag(1, 3), -4) == arr{3, 1, -4});
  CHECK(iksph::principal_stresses<double, 2>(diag(-2, -2), -2) == arr{-2, -2, -2});

  // A rotated diagonal tensor R D R^T gives D back. Forming R D R^T and the closed form (mean,
  // radius) cost a few roundings of the largest |s| each: 1e-12 relative is a wide bound.
  const double a = -10e6, b = 30e6, zz = 5e6, scale = 30e6;
  double worst = 0;
  for (int k = 0; k < 24; ++k) {
    const double th = k * 7.5 * deg + 0.123;
    const Eigen::Rotation2D<double> r(th);
    const tens2 s = r.toRotationMatrix() * diag(a, b) * r.toRotationMatrix().transpose();
    const auto p = iksph::principal_stresses<double, 2>(s, zz);
    const arr want{b, zz, a};
    for (int q = 0; q < 3; ++q) worst = std::max(worst, std::abs(p[q] - want[q]) / scale);
  }
  std::printf("principal_stresses 2D rotated: max relative error %.2e\n", worst);
  CHECK(worst <= 1e-12);
  // Pure shear tau: +-tau.
  tens2 shear;
  shear << 0, 7e6, 7e6, 0;
  const auto p = iksph::principal_stresses<double, 2>(shear, 0);
  CHECK(p == arr{7e6, 0, -7e6});
}

TEST_CASE("principal_stresses: 3D eigenvalues, sorted, sigma_zz ignored", "[fracture]") {
  // Eigen's computeDirect solves the characteristic cubic in closed form: for well-separated
  // eigenvalues its error is a small multiple of eps |s|max (measured below). A double root of
  // a cubic is ill-conditioned: rounding of order eps in the coefficients moves it by order
  // sqrt(eps) = 1.5e-8. Bounds: 1e-12 (distinct) and 10 sqrt(eps) = 1.5e-7 (double) relative;
  // either is far below anything a strength criterion resolves.
  const std::array<std::array<double, 3>, 3> cases{
      {{40e6, -5e6, -20e6}, {1e6, 2e6, 3e6}, {-10e6, -10e6, -30e6}}};
  double worst_distinct = 0, worst_double = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto d = cases[c];
    const double scale = std::max({std::abs(d[0]), std::abs(d[1]), std::abs(d[2])});
    std::array<double, 3> want = d;
    std::sort(want.begin(), want.end(), [](double x, double y) { return x > y; });
    for (int k = 0; k < 16; ++k) {
      const Eigen::AngleAxisd r(0.3 + 0.41 * k,
                                iksph::vector_t<double, 3>(1, 0.5 * k - 3, 2).normalized());
      const tens3 dm = iksph::vector_t<double, 3>(d[0], d[1], d[2]).asDiagonal();
      const tens3 s = r.toRotationMatrix() * dm * r.toRotationMatrix().transpose();
      const auto p = iksph::principal_stresses<double, 3>(s, 1e12);
      CHECK(p[0] >= p[1]);
      CHECK(p[1] >= p[2]);
      double e = 0;
      for (int q = 0; q < 3; ++q) e = std::max(e, std::abs(p[q] - want[q]) / scale);
      (c == 2 ? worst_double : worst_distinct) =
          std::max(c == 2 ? worst_double : worst_distinct, e);
    }
  }
  std::printf("principal_stresses 3D: max rel error %.2e (distinct), %.2e (double eigenvalue)\n",
              worst_distinct, worst_double);
  CHECK(worst_distinct <= 1e-12);
  CHECK(worst_double <= 10 * std::sqrt(eps));
}

// ---- loading schedule -----------------------------------------------------------------------

TEST_CASE("loading_schedule: balance at zero, ramp in Pa/step, hold at max_pressure",
          "[fracture]") {
  iksph::loading_schedule<> s;
  CHECK(s.balance_steps == 3000);  // the paper's in-situ balance
  s.rate = 200;                    // Pa/step (series A, B of the working table)
  s.initial_pressure = 1e6;
  s.max_pressure = 1e6 + 200 * 500;
  s.validate();
  // Integers below 2^53 throughout: every value is exact.
  for (const std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(2999)})
    CHECK(s.pressure(n, 1e3, 0.5) == 0);
  CHECK(s.pressure(3000, 0, 0) == 1e6);
  CHECK(s.pressure(3001, 0, 0) == 1e6 + 200);
  CHECK(s.pressure(3250, 0, 0) == 1e6 + 200 * 250);
  CHECK(s.pressure(3500, 0, 0) == s.max_pressure);
  CHECK(s.pressure(3501, 0, 0) == s.max_pressure);
  CHECK(s.pressure(1000000, 0, 0) == s.max_pressure);
  // Pa/step ignores the time.
  CHECK(s.pressure(3100, 123.0, 0.5) == 1e6 + 200 * 100);
}

TEST_CASE("loading_schedule: Pa/s ramps from the balance end time", "[fracture]") {
  iksph::loading_schedule<> s;
  s.balance_steps = 10;
  s.rate = 2e9;  // Pa/s
  s.rate_unit = iksph::loading_schedule<>::unit::pascal_per_second;
  s.initial_pressure = 0.5e6;
  s.max_pressure = 5e6;
  s.validate();
  const double tb = 3e-3;
  CHECK(s.pressure(9, 1.0, tb) == 0);            // balance: 0 whatever the time
  CHECK(s.pressure(10, tb, tb) == 0.5e6);        // start of the ramp
  CHECK(s.pressure(10, tb * 0.5, tb) == 0.5e6);  // before the balance end time: no ramp
  for (const double dt : {1e-7, 1e-5, 1e-3}) {
    // rate (t - tb) + p0: two roundings of terms of at most 5 MPa, and tb + dt itself.
    const double want = 0.5e6 + 2e9 * dt;
    const double got = s.pressure(11, tb + dt, tb);
    CHECK(std::abs(got - want) <= 4 * eps * (want + 2e9 * tb));
  }
  CHECK(s.pressure(20, tb + 1.0, tb) == 5e6);  // held

  // two_phase_loading records the time of the balance end once, and uses it.
  iksph::two_phase_loading<> l;
  l.schedule = s;
  CHECK(l.pressure(12, 7.0) == 0.5e6);  // balance time unknown: taken as now, no ramp yet
  l.update(9, 1e-3);
  CHECK(l.balance_time < 0);
  CHECK(l.pressure() == 0);  // in the balance
  l.update(10, tb);
  CHECK(l.balance_time == tb);
  CHECK(l.pressure() == 0.5e6);
  l.update(11, 1.0);
  CHECK(l.balance_time == tb);
  CHECK(l.pressure() == l.pressure(11, 1.0));
  CHECK(std::abs(l.pressure(11, tb + 1e-3) - (0.5e6 + 2e6)) <= 4 * eps * 3e6);
}

TEST_CASE("loading_schedule::validate rejects bad fields, naming them", "[fracture]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {-1.0, nan, inf}) {
    iksph::loading_schedule<> s;
    s.rate = bad;
    require_throws_naming([&] { s.validate(); }, "rate");
    s = {};
    s.initial_pressure = bad;
    require_throws_naming([&] { s.validate(); }, "initial_pressure");
  }
  iksph::loading_schedule<> s;
  s.initial_pressure = 2e6;
  s.max_pressure = 1e6;
  require_throws_naming([&] { s.validate(); }, "max_pressure");
  s.max_pressure = nan;
  require_throws_naming([&] { s.validate(); }, "max_pressure");
  s.max_pressure = 2e6;
  CHECK_NOTHROW(s.validate());

  // The stepper validates the schedule of its fluid loading.
  auto b = rock_block(4, 4, 0.01);
  auto pol = rock_policies<free_two_phase>(0.01);
  pol.fluid_loading.schedule.rate = -5;
  require_throws_naming(
      [&] {
        static_cast<void>(iksph::stepper<free_two_phase>(std::move(b.particles), std::move(pol)));
      },
      "rate");
}

TEST_CASE("stepper: the water pressure before the first step follows the schedule", "[fracture]") {
  // With no balance phase the schedule gives p_l = initial_pressure at step 0; the initial force
  // pass (and the first half kick) should use it.
  auto b = rock_block(6, 6, 0.01);
  b.particles.state[site(b, 0, 3)] = st_water;
  auto pol = rock_policies<free_two_phase>(0.01);
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.initial_pressure = 1e6;
  pol.fluid_loading.schedule.rate = 100;
  const iksph::stepper<free_two_phase> s(std::move(b.particles), pol);
  std::printf("stepper at step 0: water_pressure %.6g Pa, schedule %.6g Pa\n", s.water_pressure(),
              pol.fluid_loading.pressure(0, 0.0));
  CHECK(s.water_pressure() == pol.fluid_loading.pressure(0, 0.0));
}

// ---- water particle discrimination (Sect. 4.2) ----------------------------------------------

TEST_CASE("stepper: water floods a connected damaged path and stops at a gap over 2 dx",
          "[fracture]") {
  const double dx = 0.01;
  auto b = rock_block(40, 10, dx);
  auto& ps = b.particles;
  const std::int64_t row = 5;
  for (std::int64_t j = 0; j < 10; ++j) ps.state[site(b, 0, j)] = st_water;  // the water end
  std::vector<std::size_t> path, beyond;
  for (std::int64_t i = 1; i <= 15; ++i) path.push_back(site(b, i, row));  // touches the water
  // Two intact particles: the next damaged one lies 3 dx from the path's end (> 2 dx).
  for (std::int64_t i = 18; i <= 25; ++i) beyond.push_back(site(b, i, row));
  for (const auto i : path) ps.state[i] = st_damaged;
  for (const auto i : beyond) ps.state[i] = st_damaged;

  iksph::stepper<free_two_phase> s(std::move(b.particles), rock_policies<free_two_phase>(dx));
  CHECK(s.spacing() == Approx(dx).epsilon(4 * eps));
  CHECK(s.options().discrimination_factor == 2);
  const auto& q = s.particles();
  for (const auto i : path) CHECK(q.state[i] == st_water);
  for (const auto i : beyond) CHECK(q.state[i] == st_damaged);
  std::size_t water = 0, damaged = 0;
  for (std::size_t i = 0; i < q.n_real; ++i) {
    water += q.state[i] == st_water;
    damaged += q.state[i] == st_damaged;
  }
  CHECK(water == 10 + path.size());
  CHECK(damaged == beyond.size());

  // One `wetted` event per converted particle, at step 0, where the particle is.
  const auto& ev = s.events();
  std::printf(
      "discrimination: %zu of %zu path particles wetted, %zu events, %zu beyond the gap "
      "still damaged\n",
      path.size(), path.size(), ev.size(), beyond.size());
  REQUIRE(ev.size() == path.size());
  std::set<std::size_t> wetted;
  for (const auto& e : ev) {
    CHECK(e.kind == iksph::event_kind::wetted);
    CHECK(e.step == 0);
    CHECK(e.time == 0);
    CHECK(e.position == q.x[e.particle]);
    wetted.insert(e.particle);
  }
  CHECK(wetted == std::set<std::size_t>(path.begin(), path.end()));

  // Water and damaged particles are frozen and stress free; the isolated damaged segment stays
  // dry through a few steps (nothing new fails: the block is stress free and at rest).
  s.run(3);
  for (const auto i : beyond) CHECK(s.particles().state[i] == st_damaged);
  CHECK(s.events().size() == path.size());
}

TEST_CASE("stepper: a gap of 1.5 dx in a damaged path is bridged by the water", "[fracture]") {
  const double dx = 0.01;
  auto b = rock_block(40, 10, dx);
  auto& ps = b.particles;
  const std::int64_t row = 5;
  for (std::int64_t j = 0; j < 10; ++j) ps.state[site(b, 0, j)] = st_water;
  std::vector<std::size_t> path, beyond;
  for (std::int64_t i = 1; i <= 10; ++i) path.push_back(site(b, i, row));
  // Shift the rest of the row by dx/2 along x: particle 11 then sits 1.5 dx from particle 10
  // (and 1.12 dx from its neighbours in rows 4 and 6: no particle overlaps).
  for (std::int64_t i = 11; i < 40; ++i) {
    ps.x[site(b, i, row)][0] += dx / 2;
    ps.x0[site(b, i, row)] = ps.x[site(b, i, row)];
  }
  for (std::int64_t i = 11; i <= 20; ++i) beyond.push_back(site(b, i, row));
  for (const auto i : path) ps.state[i] = st_damaged;
  for (const auto i : beyond) ps.state[i] = st_damaged;
  const double gap = (ps.x[beyond.front()] - ps.x[path.back()]).norm();
  CHECK(gap == Approx(1.5 * dx).epsilon(1e-12));

  const iksph::stepper<free_two_phase> s(std::move(b.particles), rock_policies<free_two_phase>(dx));
  std::size_t bridged = 0;
  for (const auto i : path) CHECK(s.particles().state[i] == st_water);
  for (const auto i : beyond) bridged += s.particles().state[i] == st_water;
  std::printf("discrimination: gap %.3g dx bridged, %zu of %zu particles beyond it wetted\n",
              gap / dx, bridged, beyond.size());
  CHECK(bridged == beyond.size());
  CHECK(s.events().size() == path.size() + beyond.size());
}

TEST_CASE(
    "stepper: a particle failing next to water turns water in the same step, and the "
    "water floods on along damage",
    "[fracture]") {
  // One water particle W at (0, 5); the intact particle F at (1, 5) is put at 40 MPa isotropic
  // tension (above sigma_t = 25.5 MPa); a damaged chain (2, 6), (3, 7) leads away from F
  // (sqrt 2 dx apart; (2, 6) is sqrt 5 dx > 2 dx from W, so it stays dry at set-up); (6, 5) is
  // an isolated damaged particle. The rest of the block is stress free.
  const double dx = 0.01;
  auto b = rock_block(20, 10, dx);
  auto& ps = b.particles;
  const std::size_t w = site(b, 0, 5), f = site(b, 1, 5), c1 = site(b, 2, 6), c2 = site(b, 3, 7),
                    lone = site(b, 6, 5);
  ps.state[w] = st_water;
  ps.state[c1] = ps.state[c2] = ps.state[lone] = st_damaged;
  auto pol = rock_policies<free_two_phase>(dx);
  const double p = -40e6;  // Pa, compression positive: 40 MPa tension
  ps.p[f] = p;
  ps.rho[f] = rock_rho * (1 + p / pol.eos.bulk_modulus());  // Mie-Grueneisen, Gamma = 0: p = K eta
  iksph::stepper<free_two_phase> s(std::move(b.particles), pol);
  CHECK(s.events().empty());
  CHECK(s.particles().state[c1] == st_damaged);
  s.step();
  const auto& ev = s.events();
  for (const auto& e : ev)
    std::printf("failure next to water: event step %zu particle %u kind %d\n", e.step,
                static_cast<unsigned>(e.particle), static_cast<int>(e.kind));
  // F pulls its neighbours in during the step, which lowers its tension; 40 MPa leaves room
  // (the event kind shows s1 >= sigma_t when it was checked). No neighbour of F fails.
  REQUIRE(ev.size() == 4);
  CHECK(ev[0].particle == f);
  CHECK(ev[0].kind == iksph::event_kind::tensile_failure);
  CHECK(ev[1].particle == f);
  CHECK(ev[1].kind == iksph::event_kind::wetted);
  CHECK(ev[2].particle == c1);
  CHECK(ev[2].kind == iksph::event_kind::wetted);
  CHECK(ev[3].particle == c2);
  CHECK(ev[3].kind == iksph::event_kind::wetted);
  for (const auto& e : ev) CHECK(e.step == 1);
  CHECK(s.particles().state[f] == st_water);
  CHECK(s.particles().state[c2] == st_water);
  CHECK(s.particles().state[lone] == st_damaged);
}

TEST_CASE("stepper: a discrimination radius beyond the neighbour lists is honoured or refused",
          "[fracture]") {
  // discrimination_factor = 3.5 asks that damage 3 dx from water be wetted. The flood reads
  // the neighbour lists, whose radius is 2h + skin = (2 + 0.3) 1.3 dx = 2.99 dx: unless the
  // stepper widens its search for the flood or rejects the factor, the gap stays dry.
  const double dx = 0.01;
  auto b = rock_block(40, 10, dx);
  for (std::int64_t j = 0; j < 10; ++j) b.particles.state[site(b, 0, j)] = st_water;
  for (std::int64_t i = 1; i <= 10; ++i) b.particles.state[site(b, i, 5)] = st_damaged;
  for (std::int64_t i = 13; i <= 20; ++i) b.particles.state[site(b, i, 5)] = st_damaged;
  const std::size_t first_beyond = site(b, 13, 5);
  iksph::stepper_options<double, 2> opt;
  opt.discrimination_factor = 3.5;
  try {
    const iksph::stepper<free_two_phase> s(b.particles, rock_policies<free_two_phase>(dx), opt);
    std::printf("discrimination factor 3.5, gap 3 dx: state beyond the gap %d (2 = bridged)\n",
                static_cast<int>(s.particles().state[first_beyond]));
    CHECK(s.particles().state[first_beyond] == st_water);
  } catch (const std::invalid_argument& e) {
    INFO("message: " << e.what());
    CHECK(std::string(e.what()).find("discrimination_factor") != std::string::npos);
  }
}

// ---- pair rules across a one-particle-wide damaged band ---------------------------------------

namespace {

/// Largest |L| (max norm) of the intact particles left of the band within 2h of it, after one
/// step from a velocity field that is 0 left of the band and +1 m/s in x right of it.
template <class Config>
double max_gradient_left_of_band() {
  const double dx = 0.01, h = 1.3 * dx;
  const std::int64_t nx = 30, ny = 10, band = 15;
  auto b = rock_block(nx, ny, dx);
  for (std::int64_t j = 0; j < ny; ++j) b.particles.state[site(b, band, j)] = st_damaged;
  const double xb = b.particles.x[site(b, band, 0)][0];
  iksph::stepper<Config> s(b.particles, rock_policies<Config>(dx));
  for (std::size_t i = 0; i < s.particles().n_real; ++i)
    if (s.particles().x[i][0] > xb && s.particles().state[i] == st_intact)
      s.set_velocity(i, vec2(1, 0));
  s.step();  // the velocity gradient of the step, at the drifted positions
  double worst = 0, beyond_support = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.particles().n_real; ++i) {
    const double d = xb - s.particles().x0[i][0];
    if (d <= 0 || s.particles().state[i] != st_intact) continue;
    const double l = s.velocity_gradients()[i].cwiseAbs().maxCoeff();
    if (d <= 2 * h) {
      worst = std::max(worst, l);
      ++count;
    } else {
      beyond_support = std::max(beyond_support, l);
    }
  }
  CHECK(count == 2 * ny);  // columns 13 and 14 (1 dx and 2 dx from the band; 2h = 2.6 dx)
  // Particles farther than 2h from the band see no moving neighbour (the nearest moving one is
  // more than 3 dx away): their L is exactly 0 with either rule.
  CHECK(beyond_support == 0);
  return worst;
}

}  // namespace

TEST_CASE("pair rules: a damaged band separates its faces only with shielding", "[fracture]") {
  using paper = fracturing_solid<iksph::mohr_coulomb<>>;
  using opening = shielded<paper>;
  const double l_shielded = max_gradient_left_of_band<opening>();
  const double l_paper = max_gradient_left_of_band<paper>();
  std::printf("pair rules: max |L| left of a damaged band: shielded %.3g 1/s, paper %.3g 1/s\n",
              l_shielded, l_paper);
  // Shielding cuts every pair across the band (the band particle lies on, or 0.45 dx from, the
  // segment of each such pair, below the 0.45 h = 0.585 dx radius), and the damaged band is
  // left out of L: every term of L is (0 - 0) for those particles, exactly 0.
  CHECK(l_shielded == 0);
  // The paper's rule keeps pairs 2 dx apart across the band: the velocity jump of 1 m/s over a
  // few dx gives |L| of order (1 m/s)/dx times the kernel weight of those pairs; more than 1%
  // of v/dx = 100 1/s is a clear, non-rounding signal.
  CHECK(l_paper > 1.0);
}

// ---- failure through the stepper ------------------------------------------------------------

namespace {

/// The elastic solid with the Rankine criterion and a stress layer holding the sides.
struct rankine_held : iksph::presets::elastic_solid<2> {
  using fracture = iksph::rankine<double>;
  using boundary = iksph::stress_layer<2, double>;
};

/// A 12 x 12 block of the paper's rock at the uniform stress sigma_xx = sigma_yy = s
/// (sigma_zz = 2 nu s, plane strain), its sides held at the same stress by a boundary layer
/// three particles thick (>= the support 2h = 2.6 dx), under the Rankine criterion.
iksph::stepper<rankine_held> held_uniform_tension(double s) {
  const double dx = 0.01;
  auto b = rock_block(12, 12, dx);
  auto pol = rock_policies<rankine_held>(dx);
  const tens2 sigma = tens2::Identity() * s;
  iksph::scene::set_uniform_stress(b.particles, pol.eos, sigma, 2 * rock_nu * s);
  pol.boundary = iksph::scene::add_stress_layer(b, iksph::scene::all_sides, 3, sigma, 0);
  return iksph::stepper<rankine_held>(std::move(b.particles), pol);
}

/// Largest |s1 / s - 1| over the intact real particles.
double s1_deviation(const iksph::stepper<rankine_held>& st, double s) {
  double e = 0;
  const auto& ps = st.particles();
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (ps.state[i] != st_intact) continue;
    const auto p = iksph::principal_stresses<double, 2>(ps.stress(i), ps.stress_zz(i));
    e = std::max(e, std::abs(p[0] / s - 1));
  }
  return e;
}

}  // namespace

TEST_CASE("stepper: rankine fails every particle on step 1 just above sigma_t, none below",
          "[fracture]") {
  // With the sides held at the same stress the uniform state is an equilibrium: on the lattice
  // the gradient sums of the full neighbourhoods cancel, so the stress stays uniform up to
  // rounding (measured below). States 1e-6 relative above and below sigma_t are then decided
  // with a margin of many orders of magnitude.
  // (A free block is no such test: its release waves focus in the middle and raise s1 to about
  // twice the initial stress within 100 steps, so 0.9 sigma_t already fails there.)
  const double up = paper_st * (1 + 1e-6), down = paper_st * (1 - 1e-6);
  {
    auto st = held_uniform_tension(up);
    st.step();
    const auto& ev = st.events();
    std::printf(
        "held uniform tension sigma_t (1 + 1e-6), rankine: %zu of %zu particles failed "
        "on step 1\n",
        ev.size(), st.particles().n_real);
    REQUIRE(ev.size() == st.particles().n_real);
    std::size_t wrong = 0;  // events or particles that differ from the expectation, counted
    for (std::size_t k = 0; k < ev.size(); ++k) {
      wrong += ev[k].particle != k;  // logged in index order
      wrong += ev[k].step != 1;
      wrong += ev[k].kind != iksph::event_kind::tensile_failure;
      wrong += ev[k].time != st.time();
      wrong += ev[k].pressure != 0;
      wrong += ev[k].position != st.particles().x[k];  // frozen since it failed
      wrong += st.particles().state[k] != st_damaged;
      wrong += st.particles().stress(k).norm() != 0;  // a dry damaged particle carries no stress
    }
    CHECK(wrong == 0);
  }
  {
    auto st = held_uniform_tension(down);
    double drift = 0;
    for (int k = 0; k < 100; ++k) {
      st.step();
      drift = std::max(drift, s1_deviation(st, down));
    }
    std::printf(
        "held uniform tension sigma_t (1 - 1e-6), rankine: %zu events in 100 steps, "
        "max |s1/s - 1| %.2e\n",
        st.events().size(), drift);
    CHECK(drift < 1e-8);  // rounding only: 100x below the 1e-6 margin
    CHECK(st.events().empty());
    CHECK(std::count(st.particles().state.begin(), st.particles().state.end(), st_intact) ==
          static_cast<std::ptrdiff_t>(st.particles().size()));
  }
}

TEST_CASE("stepper: the paper's Mohr-Coulomb fails uniaxial tension in shear", "[fracture]") {
  // Uniaxial sigma_xx = 23 MPa on a free block: above the shear threshold 20.71 MPa and below
  // sigma_t = 25.5 MPa. The free edges release at most a few % in the first step (a CFL step
  // lets a wave cross 0.25 h), so every particle is still above 20.71 MPa when checked.
  using mc = fracturing_solid<iksph::mohr_coulomb<>>;
  const double dx = 0.01, s = 23e6;
  auto b = rock_block(8, 8, dx);
  auto pol = rock_policies<mc>(dx);
  tens2 sigma = tens2::Zero();
  sigma(0, 0) = s;
  iksph::scene::set_uniform_stress(b.particles, pol.eos, sigma, rock_nu * s);
  iksph::stepper<mc> st(std::move(b.particles), pol);
  st.step();
  std::size_t shear = 0;
  for (const auto& e : st.events()) shear += e.kind == iksph::event_kind::shear_failure;
  std::printf("uniaxial tension 23 MPa, mohr_coulomb: %zu shear of %zu events, %zu particles\n",
              shear, st.events().size(), st.particles().n_real);
  CHECK(shear == st.particles().n_real);
  CHECK(st.events().size() == st.particles().n_real);
}

namespace {

template <class Config>
struct moving_ghosts : Config {
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;
};

/// Largest relative error |L - G| / |G| (max norms) over the intact particles within 2h of a
/// damaged half-space (the 8 left columns of a 24 x 16 block), for the linear velocity field
/// v = G x, where the exact gradient is G. Rows within 2h of the top and bottom are skipped
/// (free surfaces there truncate the kernel for every rule alike).
template <class Config>
double wall_gradient_error() {
  const double dx = 0.01, h = 1.3 * dx;
  const std::int64_t nx = 24, ny = 16, wall = 8;
  auto b = rock_block(nx, ny, dx);
  for (std::int64_t i = 0; i < wall; ++i)
    for (std::int64_t j = 0; j < ny; ++j) b.particles.state[site(b, i, j)] = st_damaged;
  iksph::tensor_t<double, 2> g;
  g << 1.0, 0.4, -0.3, 0.7;  // 1/s: stretch, shear and spin
  iksph::stepper<Config> s(b.particles, rock_policies<Config>(dx));
  for (std::size_t i = 0; i < s.particles().n_real; ++i)
    if (s.particles().state[i] == st_intact) s.set_velocity(i, g * s.particles().x[i]);
  s.update_material(1e-12);  // the velocity-gradient pass (and a negligible material update)
  const double xw = wall * dx, y_lo = 2 * h, y_hi = ny * dx - 2 * h;
  double worst = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.particles().n_real; ++i) {
    const auto& x = s.particles().x0[i];
    if (s.particles().state[i] != st_intact || x[0] - xw > 2 * h || x[1] < y_lo || x[1] > y_hi)
      continue;
    worst = std::max(
        worst, (s.velocity_gradients()[i] - g).cwiseAbs().maxCoeff() / g.cwiseAbs().maxCoeff());
    ++count;
  }
  CHECK(count > 0);
  return worst;
}

}  // namespace

TEST_CASE("pair rules: moving ghosts give the exact gradient of a linear field at a crack face",
          "[fracture]") {
  using paper = fracturing_solid<iksph::mohr_coulomb<>>;
  const double e_moving = wall_gradient_error<moving_ghosts<paper>>();
  const double e_paper = wall_gradient_error<paper>();
  const double e_shielded = wall_gradient_error<shielded<paper>>();
  std::printf(
      "pair rules: max relative error of L at a damaged face, v = G x: moving ghosts %.3g, "
      "paper (frozen ghosts) %.3g, shielded (ghosts left out) %.3g\n",
      e_moving, e_paper, e_shielded);
  // Moving ghosts: L = a_int (I - Mg)^-T is exact when the full kernel moment is I; on the
  // h = 1.3 dx lattice |M - I| = 2.6e-2 (docs/status.md), so a few percent is the floor.
  CHECK(e_moving < 0.05);
  // Frozen ghosts anchor the face (their velocity is 0, not G x): an O(1) error; leaving them
  // out truncates the kernel: about half the gradient is missing at the first row.
  CHECK(e_paper > 0.3);
  CHECK(e_shielded > 0.3);
}

TEST_CASE("pair rules: moving ghosts with shielding separate the faces of a one-particle band",
          "[fracture]") {
  using paper = fracturing_solid<iksph::mohr_coulomb<>>;
  // As with shielded_pair_rule: every pair across the band is cut, and the band's extrapolated
  // velocity is that of the face itself, so the face left of the band sees no motion at all.
  CHECK(max_gradient_left_of_band<moving_ghosts<paper>>() == 0);
}
