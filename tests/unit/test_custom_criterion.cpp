// The user criteria of examples/custom_criterion (Drucker-Prager, Hoek-Brown, written outside the
// library): the concept accepts them, each cone on its envelope, the tension cut-off, bad
// parameters, and the override of the fracture slot of the 2P-IKSPH preset through the stepper.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <utility>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/block.hpp"

#include "custom_criterion/drucker_prager.hpp"
#include "custom_criterion/hoek_brown.hpp"
#include "support/throws.hpp"

namespace {

constexpr double pi = std::numbers::pi;
constexpr double paper_c = 25e6, paper_phi = pi / 4, paper_st = 25.5e6;
constexpr double no_cutoff = 1e12;  // a tension cut-off far beyond every state tested
using iksph::failure_mode;
using rocklab::dp_match;
using dp = rocklab::drucker_prager<>;

// The concept accepts the user types, and still rejects a type that lacks a requirement.
static_assert(iksph::FractureCriterion<dp>);
static_assert(iksph::FractureCriterion<rocklab::drucker_prager<float>>);
static_assert(iksph::FractureCriterion<rocklab::hoek_brown<>>);
struct no_enabled_flag {
  using scalar_type = double;
  [[nodiscard]] failure_mode evaluate(double, double, double) const { return failure_mode::none; }
};
struct wrong_result {
  using scalar_type = double;
  static constexpr bool enabled = true;
  [[nodiscard]] bool evaluate(double, double, double) const { return false; }
};
static_assert(!iksph::FractureCriterion<no_enabled_flag>);
static_assert(!iksph::FractureCriterion<wrong_result>);

struct state {
  double s1, s2, s3;
};

/// The state with the same mean stress and its deviator scaled by `f`: sqrt(J2) scales by f,
/// I1 and the order s1 >= s2 >= s3 are kept. f = 1 +- 1e-9 steps just outside/inside a cone.
state scale_deviator(const state& s, double f) {
  const double m = (s.s1 + s.s2 + s.s3) / 3;
  return {m + f * (s.s1 - m), m + f * (s.s2 - m), m + f * (s.s3 - m)};
}

/// The state on Mohr-Coulomb's envelope with in-plane mean p = (s1 + s3)/2, where the cone of
/// `match` touches it: q = (s1 - s3)/2 = c cos(phi) - p sin(phi), and
/// - plane_strain: s2 = p - q sin(phi) (the out-of-plane stress of associated plastic flow);
/// - outer_cone: s2 = s1 (compression meridian); inner_cone: s2 = s3 (extension meridian).
state on_mohr_coulomb(double c, double phi, double p, dp_match match) {
  const double q = c * std::cos(phi) - p * std::sin(phi);
  REQUIRE(q > 0);
  const double s1 = p + q, s3 = p - q;
  switch (match) {
    case dp_match::plane_strain:
      return {s1, p - q * std::sin(phi), s3};
    case dp_match::outer_cone:
      return {s1, s1, s3};
    case dp_match::inner_cone:
      return {s1, s3, s3};
  }
  return {};
}

// Tolerances: states 1e-9 (relative) inside or outside an envelope. Both sides of a criterion
// are evaluated with a few roundings (a few 1e-16 relative), so a 1e-9 step is decided with a
// margin of about 1e6; the envelope states themselves are built with the same few roundings.
constexpr double step_in = 1 - 1e-9, step_out = 1 + 1e-9;

}  // namespace

TEST_CASE("drucker_prager: each matched cone coincides with Mohr-Coulomb where it should",
          "[fracture][custom]") {
  const iksph::mohr_coulomb<> mc(paper_c, paper_phi, no_cutoff);
  for (const dp_match match :
       {dp_match::plane_strain, dp_match::outer_cone, dp_match::inner_cone}) {
    const dp d(paper_c, paper_phi, no_cutoff, match);
    // In-plane mean stress from 10 MPa tension to 100 MPa compression (all below the apex).
    for (const double p : {10e6, 0.0, -20e6, -60e6, -100e6}) {
      const state on = on_mohr_coulomb(paper_c, paper_phi, p, match);
      const state in = scale_deviator(on, step_in), out = scale_deviator(on, step_out);
      INFO("match " << static_cast<int>(match) << ", p = " << p);
      CHECK(d.evaluate(in.s1, in.s2, in.s3) == failure_mode::none);
      CHECK(d.evaluate(out.s1, out.s2, out.s3) == failure_mode::shear);
      // Mohr-Coulomb itself decides the same two states alike: the touch is exact.
      CHECK(mc.evaluate(in.s1, in.s2, in.s3) == failure_mode::none);
      CHECK(mc.evaluate(out.s1, out.s2, out.s3) == failure_mode::shear);
    }
  }
}

TEST_CASE("drucker_prager: the cone constants of the paper's c = 25 MPa, phi = 45 deg",
          "[fracture][custom]") {
  // Closed forms (dp_match): tan 45 = 1, sin 45 = cos 45 = 1/sqrt(2).
  const double s = std::sqrt(0.5), r3 = std::sqrt(3.0);
  const dp ps(paper_c, paper_phi, paper_st, dp_match::plane_strain);
  const dp outer(paper_c, paper_phi, paper_st, dp_match::outer_cone);
  const dp inner(paper_c, paper_phi, paper_st, dp_match::inner_cone);
  CHECK(ps.alpha() == Approx(1 / std::sqrt(21.0)).epsilon(1e-14));
  CHECK(ps.k() == Approx(3 * paper_c / std::sqrt(21.0)).epsilon(1e-14));
  CHECK(outer.alpha() == Approx(2 * s / (r3 * (3 - s))).epsilon(1e-14));
  CHECK(outer.k() == Approx(6 * paper_c * s / (r3 * (3 - s))).epsilon(1e-14));
  CHECK(inner.alpha() == Approx(2 * s / (r3 * (3 + s))).epsilon(1e-14));
  CHECK(inner.k() == Approx(6 * paper_c * s / (r3 * (3 + s))).epsilon(1e-14));
  std::printf(
      "drucker_prager (c 25 MPa, phi 45 deg): plane strain alpha %.4f k %.3f MPa; outer "
      "%.4f %.3f MPa; inner %.4f %.3f MPa\n",
      ps.alpha(), ps.k() / 1e6, outer.alpha(), outer.k() / 1e6, inner.alpha(), inner.k() / 1e6);
  // Uniaxial tension (s1 = T, s2 = s3 = 0) lies on the extension meridian: the inner cone
  // fails in shear exactly where Mohr-Coulomb does, T = 2 c cos(phi) / (1 + sin(phi)).
  const double t_mc = 2 * paper_c * s / (1 + s);  // 20.71 MPa
  CHECK(inner.evaluate(t_mc * step_in, 0, 0) == failure_mode::none);
  CHECK(inner.evaluate(t_mc * step_out, 0, 0) == failure_mode::shear);
  // The outer cone reaches T = k / (1/sqrt(3) + alpha) = 28.6 MPa only, so the tension
  // cut-off (25.5 MPa) fires first, and names its branch.
  CHECK(outer.k() / (1 / r3 + outer.alpha()) > paper_st);
  CHECK(outer.evaluate(paper_st * step_in, 0, 0) == failure_mode::none);
  CHECK(outer.evaluate(paper_st, 0, 0) == failure_mode::tensile);
}

TEST_CASE("drucker_prager: the tension cut-off fires at s1 = sigma_t, before the cone",
          "[fracture][custom]") {
  // Hydrostatic tension at 5 MPa is far inside every cone (apex k / (3 alpha) = 25 MPa for the
  // plane-strain match), so only the cut-off can fire.
  const double st = 5e6;
  for (const dp_match match :
       {dp_match::plane_strain, dp_match::outer_cone, dp_match::inner_cone}) {
    const dp d(paper_c, paper_phi, st, match);
    INFO("match " << static_cast<int>(match));
    CHECK(d.apex() > 4 * st);
    CHECK(d.evaluate(st * step_in, st * step_in, st * step_in) == failure_mode::none);
    CHECK(d.evaluate(st, st * step_in, st * step_in) == failure_mode::tensile);
    CHECK(d.evaluate(st, -50e6, -100e6) == failure_mode::tensile);  // tested before the cone
    CHECK(d.evaluate(st * step_in, -10e6, -20e6) == failure_mode::none);
  }
  // Without a cut-off below the apex, hydrostatic tension fails on the cone (in shear).
  const dp d(paper_c, paper_phi, no_cutoff);
  const double apex = d.apex();
  CHECK(apex == Approx(paper_c).epsilon(1e-14));  // k / (3 alpha) = c cot(phi) for this match
  CHECK(d.evaluate(apex * step_in, apex * step_in, apex * step_in) == failure_mode::none);
  CHECK(d.evaluate(apex * step_out, apex * step_out, apex * step_out) == failure_mode::shear);
}

TEST_CASE(
    "drucker_prager: the outer cone circumscribes Mohr-Coulomb, the plane-strain one is "
    "inscribed",
    "[fracture][custom]") {
  // The outer cone passes through the outer corners of the Mohr-Coulomb pyramid, so its shear
  // branch implies Mohr-Coulomb's. The plane-strain cone is tangent to the pyramid's faces (it
  // touches them where s2 is the associated-flow value), so Mohr-Coulomb's shear branch
  // implies its. 20000 random sorted states, 100 MPa in scale.
  const dp outer(paper_c, paper_phi, no_cutoff, dp_match::outer_cone);
  const dp ps(paper_c, paper_phi, no_cutoff, dp_match::plane_strain);
  const iksph::mohr_coulomb<> mc(paper_c, paper_phi, no_cutoff);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-100e6, 20e6);
  std::size_t outer_not_mc = 0, mc_not_ps = 0, outer_fail = 0, mc_fail = 0, ps_fail = 0;
  for (int k = 0; k < 20000; ++k) {
    double s[3] = {u(rng), u(rng), u(rng)};
    std::sort(s, s + 3, [](double a, double b) { return a > b; });
    const bool o = outer.evaluate(s[0], s[1], s[2]) != failure_mode::none;
    const bool m = mc.evaluate(s[0], s[1], s[2]) != failure_mode::none;
    const bool p = ps.evaluate(s[0], s[1], s[2]) != failure_mode::none;
    outer_not_mc += o && !m;
    mc_not_ps += m && !p;
    outer_fail += o;
    mc_fail += m;
    ps_fail += p;
  }
  std::printf(
      "random states: failed by the outer cone %zu, Mohr-Coulomb %zu, the plane-strain "
      "cone %zu; outer but not MC %zu, MC but not plane strain %zu\n",
      outer_fail, mc_fail, ps_fail, outer_not_mc, mc_not_ps);
  CHECK(outer_not_mc == 0);
  CHECK(mc_not_ps == 0);
  CHECK(outer_fail < mc_fail);  // strictly nested: the sets differ
  CHECK(mc_fail < ps_fail);
}

TEST_CASE("hoek_brown: on its envelope, at its tensile strength, and its defaults",
          "[fracture][custom]") {
  const rocklab::hoek_brown<> hb;  // fitted to the paper's rock
  // The defaults give Mohr-Coulomb's uniaxial compressive strength and the paper's tensile
  // strength.
  const double ucs = 2 * paper_c * std::cos(paper_phi) / (1 - std::sin(paper_phi));
  CHECK(hb.sigma_ci() == Approx(ucs).epsilon(1e-14));
  CHECK(hb.tensile_strength() == Approx(paper_st).epsilon(1e-14));
  CHECK(hb.evaluate(0, 0, -ucs * step_in) == failure_mode::none);
  CHECK(hb.evaluate(0, 0, -ucs * step_out) == failure_mode::shear);
  // Equi-biaxial tension reaches the cut-off s sigma_ci / m_b; uniaxial tension fails first,
  // in shear, at T = sigma_ci (sqrt(m_b^2 + 4) - m_b) / 2 (sigma_1 = 0, sigma_3 = -T).
  CHECK(hb.evaluate(paper_st * step_in, paper_st * step_in, paper_st * step_in) ==
        failure_mode::none);
  CHECK(hb.evaluate(paper_st, paper_st, paper_st) == failure_mode::tensile);
  const double t = hb.sigma_ci() * (std::sqrt(hb.m_b() * hb.m_b() + 4) - hb.m_b()) / 2;
  std::printf("hoek_brown (defaults): uniaxial tensile strength %.3f MPa\n", t / 1e6);
  CHECK(hb.evaluate(t * step_in, 0, 0) == failure_mode::none);
  CHECK(hb.evaluate(t * step_out, 0, 0) == failure_mode::shear);
  // sigma_1 = sigma_3 + sigma_ci sqrt(m_b sigma_3 / sigma_ci + 1) at several confinements.
  for (const double conf : {-10e6, 0.0, 10e6, 50e6}) {  // sigma_3, compression positive
    const double major = conf + hb.sigma_ci() * std::sqrt(hb.m_b() * conf / hb.sigma_ci() + 1);
    INFO("sigma_3 = " << conf << ", sigma_1 = " << major);
    REQUIRE(major > 0);  // so scaling it by 1 -+ 1e-9 steps inside / outside
    CHECK(hb.evaluate(-conf, -conf, -major * step_in) == failure_mode::none);
    CHECK(hb.evaluate(-conf, -conf, -major * step_out) == failure_mode::shear);
  }
}

TEST_CASE("custom criteria reject bad parameters, naming them", "[fracture][custom]") {
  using iksph::testing::require_throws_naming;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  require_throws_naming([] { (void)dp(-1, paper_phi, paper_st); }, "cohesion");
  require_throws_naming([&] { (void)dp(nan, paper_phi, paper_st); }, "cohesion");
  require_throws_naming([] { (void)dp(paper_c, pi / 2, paper_st); }, "friction_angle");
  require_throws_naming([] { (void)dp(paper_c, -0.1, paper_st); }, "friction_angle");
  require_throws_naming([] { (void)dp(paper_c, paper_phi, -1); }, "tensile_strength");
  require_throws_naming([] { (void)dp(paper_c, paper_phi, paper_st, static_cast<dp_match>(7)); },
                        "match");
  require_throws_naming([] { (void)dp::from_cone(0.6, 1e6, 1e6); }, "alpha");
  require_throws_naming([] { (void)dp::from_cone(0.2, -1, 1e6); }, "k");
  require_throws_naming([] { (void)rocklab::hoek_brown<>(0, 5); }, "sigma_ci");
  require_throws_naming([] { (void)rocklab::hoek_brown<>(100e6, 0); }, "m_b");
  require_throws_naming([] { (void)rocklab::hoek_brown<>(100e6, 5, 1.5); }, "'s'");
  require_throws_naming([] { (void)rocklab::hoek_brown<>(100e6, 5, 1, 1.0); }, "'a'");
  require_throws_naming([] { (void)rocklab::hoek_brown<>(100e6, 5, 1, 0.5, 21e6); },
                        "tensile_strength");
  // From a cone: the constants are taken as given.
  const dp d = dp::from_cone(0.25, 10e6, 3e6);
  CHECK(d.alpha() == 0.25);
  CHECK(d.k() == 10e6);
  CHECK(d.tensile_strength() == 3e6);
}

namespace {

/// The 2P-IKSPH preset with the fracture slot overridden by a user criterion, on a free block
/// (no confining layer): the same override examples/custom_criterion makes.
template <class Criterion>
struct user_criterion : iksph::presets::two_phase_iksph<2> {
  using fracture = Criterion;
  using boundary = iksph::no_boundary;
};

/// Events of the first step of an 8 x 8 free block of the paper's rock, uniformly stressed to
/// sigma_xx = s (plane strain: sigma_zz = nu s), with criterion `f`.
template <class Config>
std::size_t first_step_shear_events(const typename Config::fracture& f, double s,
                                    std::size_t* events, std::size_t* particles) {
  using st = iksph::stepper<Config>;
  const auto mat = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
  const double dx = 0.01;
  auto b = iksph::scene::make_block<2>({{0.0, 0.0}, {8 * dx, 8 * dx}}, dx, mat.density);
  typename st::policies pol{
      typename Config::kernel(1.3 * dx), typename Config::eos({mat.density, mat.bulk_modulus()}),
      typename Config::stress_model(mat.shear_modulus()), typename Config::integrator()};
  pol.fracture = f;
  iksph::tensor_t<double, 2> sigma = iksph::tensor_t<double, 2>::Zero();
  sigma(0, 0) = s;
  iksph::scene::set_uniform_stress(b.particles, pol.eos, sigma, 0.14 * s);
  st run(std::move(b.particles), pol);
  run.step();
  std::size_t shear = 0;
  for (const auto& e : run.events()) shear += e.kind == iksph::event_kind::shear_failure;
  *events = run.events().size();
  *particles = run.particles().n_real;
  return shear;
}

}  // namespace

TEST_CASE("stepper: a user criterion in the fracture slot decides the failures",
          "[fracture][custom]") {
  // The state (23, 3.22, 0) MPa (sigma_zz = nu sigma_xx) exceeds the plane-strain cone
  // (threshold 20.71 MPa for this stress path) and Mohr-Coulomb's 20.71 MPa by 11%, more than
  // the few % that the free edges release within one CFL step, and is 18% inside the outer cone
  // (28.2 MPa) and below the cut-off (25.5 MPa). So every particle fails in shear with the
  // first, none with the second.
  const double s = 23e6;
  std::size_t events = 0, particles = 0;
  const std::size_t shear_ps = first_step_shear_events<user_criterion<dp>>(
      dp(paper_c, paper_phi, paper_st, dp_match::plane_strain), s, &events, &particles);
  std::printf(
      "uniaxial 23 MPa, drucker_prager plane strain: %zu shear of %zu events, %zu "
      "particles\n",
      shear_ps, events, particles);
  CHECK(shear_ps == particles);
  CHECK(events == particles);
  const std::size_t shear_outer = first_step_shear_events<user_criterion<dp>>(
      dp(paper_c, paper_phi, paper_st, dp_match::outer_cone), s, &events, &particles);
  std::printf("uniaxial 23 MPa, drucker_prager outer cone: %zu events\n", events);
  CHECK(shear_outer == 0);
  CHECK(events == 0);
}
