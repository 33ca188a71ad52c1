// The paper's verification case (Sect. 6.1): a central crack of water particles at p = 1 MPa,
// 1 MPa confining along x, against Westergaard (stress) and Sneddon (opening), two pair rules.
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/analytic/crack.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/contact/coulomb.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/crack_case.hpp"
#include "support/throws.hpp"

namespace {
struct water_loaded : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
  using fluid_loading = iksph::two_phase_loading<>;
};
struct paper_rule : water_loaded {
  using pair_rule = iksph::paper_pair_rule<>;
};
struct shielded_rule : water_loaded {
  using pair_rule = iksph::shielded_pair_rule<>;
};
struct moving_rule : water_loaded {  // moving ghosts with shielding: the opening rule
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;
};
/// The moving rule's water force set to `water_force::balanced` (interaction/pair_rule.hpp).
void balanced(iksph::stepper<moving_rule>::policies& pol) {
  pol.pair_rule = iksph::extrapolated_pair_rule<double, true>(0.45, iksph::water_force::balanced);
}
struct contact_rule : moving_rule {  // open cracks: the opening rule's ghosts
  using contact = iksph::coulomb_contact<2>;
};

template <class Config, class Configure = void (*)(typename iksph::stepper<Config>::policies&)>
iksph::cases::crack_result run(
    const char* name, int cells, std::size_t max_steps = 20000, double cfl = 0.3,
    Configure configure = [](typename iksph::stepper<Config>::policies&) {}) {
  iksph::cases::crack_parameters prm;
  prm.cells_per_half_length = cells;
  prm.max_steps = max_steps;
  prm.cfl = cfl;
  const auto r = iksph::cases::run_crack<Config>(prm, configure);
  std::printf(
      "crack, %-8s rule, a/dx = %2d: %5zu particles, %5zu steps (%s), %5.1f s: s1 rel. L2 %.4f "
      "(fixed region %.4f), opening vs Sneddon %.4f (vs exact jump at +-dx %.4f), "
      "jump/Sneddon at the centre %.3f\n",
      name, cells, r.particles, r.steps, r.settled ? "settled" : "NOT settled", r.seconds,
      r.error_s1, r.error_s1_fixed, r.error_opening, r.error_opening_rows, r.opening_ratio_centre);
  return r;
}
}  // namespace

TEST_CASE("Crack case: the displacement closed form matches Sneddon on the faces",
          "[validation][crack]") {
  // u_y(x, 0+) - u_y(x, 0-) of the Westergaard field is Sneddon's w(x); far away u_y -> 0.
  const double E = 17e9, nu = 0.14, dp = 1e6, a = 0.05;
  for (const double x : {-0.04, -0.01, 0.0, 0.02, 0.045}) {
    const double jump = iksph::cases::detail::westergaard_uy(E, nu, dp, a, x, 1e-12) -
                        iksph::cases::detail::westergaard_uy(E, nu, dp, a, x, -1e-12);
    CHECK(jump == Approx(iksph::analytic::sneddon_opening(E, nu, dp, a, x)).epsilon(1e-9));
  }
  const double w0 = iksph::analytic::sneddon_opening(E, nu, dp, a, 0.0);
  CHECK(std::abs(iksph::cases::detail::westergaard_uy(E, nu, dp, a, 0.0, 200 * a)) < 1e-2 * w0);
  CHECK(iksph::cases::detail::westergaard_uy(E, nu, dp, a, 0.3, 0.0) == Approx(0).margin(1e-18));
}

TEST_CASE("Crack case: bad parameters are rejected naming the field", "[validation][crack]") {
  using iksph::testing::require_throws_naming;
  iksph::cases::crack_parameters prm;
  prm.cells_per_half_length = 1;
  require_throws_naming([&] { prm.validate(); }, "cells_per_half_length");
  prm = {};
  prm.half_width = 0.1234;
  require_throws_naming([&] { prm.validate(); }, "half_width");
  prm = {};
  prm.sy = 2e6;  // net pressure p - sy < 0
  require_throws_naming([&] { prm.validate(); }, "pressure");
  prm = {};
  prm.poisson = 0.5;
  require_throws_naming([&] { prm.validate(); }, "poisson");
}

// What the measurements justify (figures in docs/validation.md, pressurised crack):
// - shielded rule: the band's faces separate (no pair crosses the band) and the run settles.
//   The opening comes out about 0.8 of Sneddon's at every resolution and the stress error stays
//   near 18-20%: the water ghosts fill only part of the kernel support that the cut pairs leave
//   empty, so the face carries about Sw / (Sw + 2 S1) = 0.78 of p (cubic spline, h = 1.3 dx,
//   one-particle band; Sw, S1 the y-sums of grad W over the water row and the row beyond it).
//   That error does not fall with dx, so the bounds below are regression bounds with margin over
//   the measured figures (opening 0.15-0.19, s1 0.18-0.20), not a convergence tolerance.
// - paper rule: tension across the band and the frozen water particles in the velocity gradient
//   of the face rows; the opening zig-zags column to column (hourglass) and is 60% off. Reported
//   only, and checked to be finite and worse than the shielded rule's.
TEST_CASE("Pressurised crack: shielded vs paper pair rule against Westergaard and Sneddon",
          "[validation][crack]") {
  const auto sh5 = run<shielded_rule>("shielded", 5);
  const auto sh10 = run<shielded_rule>("shielded", 10);
  const auto pa5 = run<paper_rule>("paper", 5);
  for (const auto* r : {&sh5, &sh10}) {
    CHECK(r->settled);
    CHECK(r->failures == 0);
    CHECK(r->error_opening < 0.25);
    CHECK(r->error_s1 < 0.25);
    // The faces separate: the opening is positive and of Sneddon's size at the centre.
    CHECK(r->opening_ratio_centre > 0.6);
    CHECK(r->opening_ratio_centre < 1.0);
  }
  // The stress error decreases (slowly) with resolution on the fixed region.
  CHECK(sh10.error_s1_fixed < sh5.error_s1_fixed);
  WARN("shielded rule: opening error vs Sneddon " << sh5.error_opening << " (a/dx 5) -> "
                                                  << sh10.error_opening
                                                  << " (a/dx 10): not converging");
  WARN("paper rule at a/dx = 5: s1 error " << pa5.error_s1 << ", opening error "
                                           << pa5.error_opening << ", jump/Sneddon at centre "
                                           << pa5.opening_ratio_centre);
  CHECK(std::isfinite(pa5.error_s1));
  CHECK(std::isfinite(pa5.error_opening));
  CHECK(pa5.error_opening > sh5.error_opening);
  CHECK(pa5.error_s1 > sh5.error_s1);
}

// At a/dx = 20 the shielded rule is unstable (measured: after 4000 steps the stresses still
// change by 5e8 Pa per 100 steps and the errors are 30-60 times the load; neighbour lists are
// rebuilt every step), like the shielded water-filled Kirsch hole at a/dx = 8 (docs/status.md).
// The checks below state what a working rule must do; [!mayfail] reports them without failing
// the run until the pair rule is fixed.
TEST_CASE("Pressurised crack at a/dx = 20, both rules", "[validation][crack][slow][!mayfail]") {
  const auto sh20 = run<shielded_rule>("shielded", 20, 8000);
  const auto pa20 = run<paper_rule>("paper", 20);
  CHECK(sh20.settled);
  CHECK(sh20.error_opening < 0.25);
  CHECK(sh20.error_s1 < 0.25);
  CHECK(std::isfinite(pa20.error_s1));
  CHECK(std::isfinite(pa20.error_opening));
  CHECK(pa20.error_opening > sh20.error_opening);
}

// The opening rule: moving ghosts with shielding (extrapolated_pair_rule<double, true>, CFL 0.2 as
// for every moving-ghost run). Pairs cut by the water-filled band are moving ghosts in the
// velocity gradient and carry the water pressure in the momentum sum, so the face sees the whole
// complement of its kernel as water. Measured: a/dx = 5: opening 3.8% against Sneddon,
// jump/Sneddon at the centre 1.01, s1 26.3%; a/dx = 10: opening 2.2%, centre 0.97, s1 13.4%.
// Tolerance 5% on the opening (the issue asks for the error, a few percent is what a working
// opening rule should give); the s1 error, dominated by the rows next to the tips (a singular
// field sampled at dx), must fall with resolution.
TEST_CASE("Pressurised crack: the opening rule (moving ghosts + shielding) against Sneddon",
          "[validation][crack]") {
  const auto m5 = run<moving_rule>("moving", 5, 20000, 0.2);
  const auto m10 = run<moving_rule>("moving", 10, 20000, 0.2);
  for (const auto* r : {&m5, &m10}) {
    CHECK(r->settled);
    CHECK(r->failures == 0);
    CHECK(r->error_opening < 0.05);
    CHECK(r->opening_ratio_centre > 0.9);
    CHECK(r->opening_ratio_centre < 1.1);
  }
  CHECK(m10.error_s1 < m5.error_s1);
  CHECK(m10.error_opening < m5.error_opening);
}

// The balanced water force (water_force::balanced) on the same crack. It leaves -p I in
// equilibrium, so the crack opens as the same band, dry, under a remote tension of the net
// pressure: the free face's discretisation is what is measured. The band is a slot dx thick,
// which opens more than Sneddon's crack by O(dx / a) (an elliptic slot of half-thickness dx / 2
// by 1 + dx / (4 a) at its centre: 1.05, 1.025 at a/dx 5, 10). Measured (docs/validation.md,
// "Slit opening under confinement"): opening 13.8% (a/dx 5), 6.5% (10), 2.4% (20, not a test),
// centre 1.111, 1.047, 1.014. Asserted: the error falls at order 0.8 or more (measured 1.08),
// under 8% at a/dx 10, the centre between 1 and 1.15.
TEST_CASE("Pressurised crack, balanced water force: the opening converges to Sneddon",
          "[validation][crack]") {
  const auto b5 = run<moving_rule>("balanced", 5, 20000, 0.2, balanced);
  const auto b10 = run<moving_rule>("balanced", 10, 20000, 0.2, balanced);
  for (const auto* r : {&b5, &b10}) {
    CHECK(r->settled);
    CHECK(r->failures == 0);
    CHECK(r->opening_ratio_centre > 1.0);
    CHECK(r->opening_ratio_centre < 1.15);
  }
  CHECK(b10.error_opening < 0.08);
  CHECK(std::log2(b5.error_opening / b10.error_opening) > 0.8);
}

// The opening depends on the net pressure p - sigma_y alone: the crack at a net 4 MPa, with no
// remote stress and with 10 MPa on both sides (p = 14 MPa), must open as wide (a/dx 10, CFL 0.2).
// Measured (docs/validation.md, "Slit opening under confinement"): with the balanced force the
// centre opening is 1.0173 / 0.9977 of Sneddon, ratio 0.981 (what the settling leaves of two
// runs); bound 3%. The legacy force leaves the face rows a closing load of about 8% of the
// in-situ stress: 0.944 / 0.747, ratio 0.79. Asserted as a fact of that force (bound 0.9), so
// that a change to it shows.
TEST_CASE("Pressurised crack under confinement: the balanced force opens it by the net pressure",
          "[validation][crack]") {
  auto held = [](double confining) {
    iksph::cases::crack_parameters prm;
    prm.cells_per_half_length = 10;
    prm.cfl = 0.2;
    prm.sx = prm.sy = confining;
    prm.pressure = confining + 4e6;
    return prm;
  };
  const auto unconfined = iksph::cases::run_crack<moving_rule>(held(0), balanced);
  const auto confined = iksph::cases::run_crack<moving_rule>(held(10e6), balanced);
  const auto legacy_free = iksph::cases::run_crack<moving_rule>(held(0));
  const auto legacy = iksph::cases::run_crack<moving_rule>(held(10e6));
  const double ratio = confined.opening_ratio_centre / unconfined.opening_ratio_centre;
  const double legacy_ratio = legacy.opening_ratio_centre / legacy_free.opening_ratio_centre;
  std::printf(
      "crack at net 4 MPa, a/dx 10, centre opening / Sneddon without / with 10 MPa remote: "
      "balanced %.4f / %.4f (ratio %.4f, %zu / %zu steps), legacy %.4f / %.4f (ratio %.4f)\n",
      unconfined.opening_ratio_centre, confined.opening_ratio_centre, ratio, unconfined.steps,
      confined.steps, legacy_free.opening_ratio_centre, legacy.opening_ratio_centre, legacy_ratio);
  for (const auto* r : {&unconfined, &confined}) {
    CHECK(r->settled);
    CHECK(r->failures == 0);
  }
  CHECK(std::abs(ratio - 1) < 0.03);
  CHECK(legacy_ratio < 0.9);
}

// With Coulomb contact (contact/coulomb.hpp, as presets::hydrofrac): the one-particle water band
// starts open (its effective normal stress p - sigma_y = 1 MPa is tensile) and is then the
// opening rule's ghost. Without that switch, a contact band carried in the continuum (-p I on an
// ordinary particle, paper pair rule) opened 1.6 times too wide (measured at a/dx 5: opening
// error 65%, centre ratio 1.64), the reason open cracks are ghosts.
TEST_CASE("Pressurised crack with contact: an open crack is the opening rule's",
          "[validation][crack][contact]") {
  const auto c5 = run<contact_rule>("contact", 5, 20000, 0.2);
  CHECK(c5.settled);
  CHECK(c5.failures == 0);
  CHECK(c5.error_opening < 0.05);
  CHECK(c5.opening_ratio_centre > 0.9);
  CHECK(c5.opening_ratio_centre < 1.1);
}
