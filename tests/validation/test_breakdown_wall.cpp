// Breakdown judged at the wall (issue #15 item 2): with surface_extrapolated<rankine> the first
// ring's stress is extrapolated half a spacing to the wall, and the SPH breakdown pressure is
// compared with Hubbert-Willis at r = a (3 S_min - S_max + sigma_t), not at the first row
// (test_breakdown.cpp compares the local criterion with the closed form at r1 = a + dx/2, which
// lies 13-22% above the wall's at a/dx = 8 and 6-11% at 16).
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/fracture/surface_extrapolated.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

#include "cases/breakdown_case.hpp"

namespace {

// 2P-IKSPH with moving ghosts and shielding (as test_breakdown.cpp), Rankine judged at the wall.
struct at_wall : iksph::presets::two_phase_iksph<2> {
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;
  using fracture = iksph::surface_extrapolated<iksph::rankine<>>;
};

/// test_breakdown.cpp's loading, its rates scaled with the time step (dt ~ dx): p_l rises to 70%
/// of the first-row closed form, is held, then ramps (4 kPa/step at a/dx = 8).
iksph::cases::breakdown_parameters parameters(double smax, double smin, int cells) {
  iksph::cases::breakdown_parameters prm;  // rings, disc of radius 4a, in-situ start
  prm.sxx = smax;
  prm.syy = smin;
  prm.cells_per_radius = cells;
  const double k = 8.0 / cells;
  prm.approach_rate = 40000 * k;
  prm.start_fraction = 0.7;
  prm.cfl = 0.2;
  prm.hold_steps = static_cast<std::size_t>(500 / k);
  prm.rate = 4000 * k;
  prm.max_steps = static_cast<std::size_t>(40000 / k);
  return prm;
}

void check_state(double smax, double smin, int cells) {
  const auto prm = parameters(smax, smin, cells);
  const auto r = iksph::cases::run_breakdown<at_wall>(prm);
  const double vs_wall = r.pressure / r.wall.pressure - 1;
  std::printf(
      "breakdown at the wall, a/dx = %2d, S = (%4.1f, %4.1f) MPa: Hubbert-Willis at r = a %.2f, "
      "at the first row %.2f MPa | SPH %.2f MPa (%+.2f%% vs the wall, %+.2f%% vs the row), %s "
      "at %.1f deg; %zu steps, %.1f s\n",
      cells, smax / 1e6, smin / 1e6, r.wall.pressure / 1e6, r.row.solution.pressure / 1e6,
      r.pressure / 1e6, 100 * vs_wall, 100 * r.error_row(), r.tensile ? "tensile" : "shear",
      r.first_angle_deg, r.steps, r.seconds);
  REQUIRE(r.broke);
  CHECK(!r.broke_in_hold);
  CHECK(r.tensile);
  // Issue #15: within 5% of Hubbert-Willis at the wall (measured +3.0 to +3.4% at a/dx = 8 and
  // 16, session 8). The local criterion lands at the first row's closed form instead.
  CHECK(std::abs(vs_wall) < 0.05);
  // Where: on the S_max axis when the far field is anisotropic (the hoop stress is least there).
  if (smax > smin) CHECK(r.first_angle_deg < 1);
}

}  // namespace

TEST_CASE("breakdown judged at the wall: Rankine within 5% of Hubbert-Willis at r = a, a/dx = 8",
          "[validation][breakdown][surface]") {
  check_state(0, 0, 8);
  check_state(10e6, 5e6, 8);
  check_state(15e6, 5e6, 8);
}

TEST_CASE("breakdown judged at the wall: Rankine within 5% of Hubbert-Willis at r = a, a/dx = 16",
          "[validation][breakdown][surface][slow]") {
  check_state(0, 0, 16);
  check_state(10e6, 5e6, 16);
  check_state(15e6, 5e6, 16);
}
