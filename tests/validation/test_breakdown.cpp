// Breakdown of a well without pre-made fractures (issue #3): the SPH breakdown pressure against
// Hubbert-Willis (Rankine) and the Mohr-Coulomb closed form, both evaluated at the first particle
// row, and the crack direction.
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include <catch2/catch.hpp>

#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

#include "cases/breakdown_case.hpp"

namespace {

// The 2P-IKSPH preset with moving ghosts and shielding (extrapolated_pair_rule<double, true>):
// with the paper's rule the water particles anchor the wall and it breaks 37-42% late
// (docs/validation.md). Rankine, and the preset's Mohr-Coulomb with the paper's parameters.
struct mohr_coulomb_method : iksph::presets::two_phase_iksph<2> {
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;
};
struct rankine_method : mohr_coulomb_method {
  using fracture = iksph::rankine<>;
};

iksph::cases::breakdown_parameters parameters(double smax, double smin) {
  iksph::cases::breakdown_parameters prm;  // a/dx = 8, rings, plate radius 4a, in-situ start
  prm.sxx = smax;
  prm.syy = smin;
  // p_l rises at 40 kPa/step to 70% of the first-row closed form, is held 500 steps, then ramps
  // at 4 kPa/step (1 to 4 kPa/step moved the SPH breakdown by 0.5%, docs/validation.md). CFL 0.2
  // as for every moving-ghost run (test_water_load.cpp).
  prm.approach_rate = 40000;
  prm.start_fraction = 0.7;
  prm.cfl = 0.2;
  prm.hold_steps = 500;
  prm.rate = 4000;
  return prm;
}

void report(const char* name, const iksph::cases::breakdown_parameters& prm,
            const iksph::cases::breakdown_result& r) {
  std::printf(
      "breakdown %-13s S = (%4.1f, %4.1f) MPa: P_b wall %.2f, first row %.2f MPa | SPH %.2f MPa "
      "(%+.2f%%, %s) at %.1f deg; crack axis %.1f deg, elongation %.1f, mean angle %.1f deg, "
      "%zu failed; %zu particles, %zu steps, %.1f s\n",
      name, prm.sxx / 1e6, prm.syy / 1e6, r.wall.pressure / 1e6, r.row.solution.pressure / 1e6,
      r.pressure / 1e6, 100 * r.error_row(), r.tensile ? "tensile" : "shear", r.first_angle_deg,
      r.crack_axis_deg, r.crack_elongation, r.crack_angle_deg, r.failed, r.particles, r.steps,
      r.seconds);
}

/// Assertions shared by both criteria: the wall breaks during the ramp within 10% of the
/// first-row closed form (issue #3), in the predicted mode, and, when the far field is
/// anisotropic, at the S_max axis with a crack along it. Measured with moving ghosts: Rankine
/// +1.0% (0/0), -0.5% (10/5), -2.7% (15/5); Mohr-Coulomb +5.9% (10/5).
void check(const iksph::cases::breakdown_parameters& prm, const iksph::cases::breakdown_result& r,
           iksph::failure_mode mode) {
  REQUIRE(r.broke);
  CHECK(!r.broke_in_hold);
  CHECK(std::abs(r.error_row()) < 0.10);
  CHECK(r.tensile == (mode == iksph::failure_mode::tensile));
  CHECK(r.row.solution.mode == mode);
  if (prm.sxx > prm.syy) {
    // The first ring holds a particle on the axis; the closed form is least there (theta = 0).
    CHECK(r.first_angle_deg < 1);
    // The failed particles form a crack along S_max: their principal axis within 10 deg of it,
    // at least twice as long as wide, on average within 15 deg of the axis seen from the well.
    CHECK(r.crack_axis_deg < 10);
    CHECK(r.crack_elongation > 2);
    CHECK(r.crack_angle_deg < 15);
    CHECK(r.crack_reach > 2 * r.dx);
  }
}

}  // namespace

TEST_CASE("breakdown with Rankine: Hubbert-Willis at the first row within 10%, crack along S_max",
          "[validation][breakdown]") {
  constexpr std::array<std::pair<double, double>, 3> states{{{0, 0}, {10e6, 5e6}, {15e6, 5e6}}};
  for (const auto& [smax, smin] : states) {
    const auto prm = parameters(smax, smin);
    const auto r = iksph::cases::run_breakdown<rankine_method>(prm);
    report("Rankine", prm, r);
    INFO("S_max " << smax << " S_min " << smin);
    // At the wall itself the closed form is Hubbert-Willis.
    CHECK(r.wall.pressure == Approx(iksph::cases::hubbert_willis(smax, smin, prm.tensile)));
    check(prm, r, iksph::failure_mode::tensile);
  }
}

TEST_CASE("breakdown with Mohr-Coulomb: the first-row closed form within 10%",
          "[validation][breakdown]") {
  const auto prm = parameters(10e6, 5e6);
  const auto r = iksph::cases::run_breakdown<mohr_coulomb_method>(prm);
  report("Mohr-Coulomb", prm, r);
  // The paper's parameters break the wall in shear, at 21.95 MPa at r = a.
  CHECK(r.wall.pressure ==
        Approx(iksph::cases::mohr_coulomb_wall_breakdown(
            10e6, 5e6, prm.cohesion, prm.friction_deg * std::numbers::pi / 180, prm.tensile)));
  check(prm, r, iksph::failure_mode::shear);
}
