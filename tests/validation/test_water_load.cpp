// Water particles as the load (2P-IKSPH, paper Eq. 6-9): a pressurised hole filled with water
// particles, against Kirsch (biaxial far field and wall pressure) and the finite-disc Lame
// solution. Measured with the paper's pair rule and with moving ghosts (extrapolated_pair_rule).
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/kirsch_case.hpp"
#include "cases/lame_case.hpp"

namespace {

/// Elastic rock with water particles (no fracture), the pair rule under test.
template <class Rule>
struct wet : iksph::presets::elastic_solid<2> {
  using fluid_loading = iksph::two_phase_loading<double>;
  using pair_rule = Rule;
};
template <class Rule>
struct wet_confined : wet<Rule> {
  using boundary = iksph::stress_layer<2>;
};
using moving = iksph::extrapolated_pair_rule<double>;

}  // namespace

// Kirsch with a wall pressure of 20 MPa carried by water particles, far field 10/5 MPa, on the
// square lattice. The tolerance is the 5% relative L2 for r >= a + 2 dx; measured 3.56%.
// CFL 0.2: moving ghosts amplify the wall particles' stress by up to C = 2, which raises their
// stiffness; at 0.25-0.3 the damped run keeps a slow oscillation and does not settle.
TEST_CASE("water-filled hole: Kirsch with wall pressure within 5% (moving ghosts)",
          "[validation][water]") {
  iksph::cases::kirsch_parameters prm;
  prm.water_filled = true;
  prm.wall_pressure = 20e6;
  prm.cells_per_radius = 8;
  prm.cfl = 0.2;
  const auto r = iksph::cases::run_kirsch<wet_confined<moving>>(prm);
  std::printf(
      "water-filled Kirsch a/dx = 8, p_w = 20 MPa, moving ghosts: %zu particles, %zu steps, "
      "%.1f s: rel. L2 %.4f (s_rr %.4f, s_tt %.4f), fixed annulus %.4f\n",
      r.particles, r.steps, r.seconds, r.error_l2, r.error_rr, r.error_tt, r.error_fixed);
  CHECK(r.steps < prm.max_steps);  // settled
  CHECK(r.error_l2 < 0.05);
}

// The same hole without pressure: damaged ghosts with moving velocities act as a free surface,
// and the first-order correction they imply at the wall makes it more accurate than a carved
// hole (3.4% at a/dx = 8, test_kirsch.cpp): measured 2.9%.
TEST_CASE("ghost-filled hole at zero pressure: Kirsch within 3.4% (moving ghosts)",
          "[validation][water]") {
  iksph::cases::kirsch_parameters prm;
  prm.water_filled = true;
  prm.wall_pressure = 0;
  prm.cells_per_radius = 8;
  prm.cfl = 0.2;
  const auto r = iksph::cases::run_kirsch<wet_confined<moving>>(prm);
  std::printf("ghost-filled Kirsch a/dx = 8, p_w = 0, moving ghosts: rel. L2 %.4f, %.1f s\n",
              r.error_l2, r.seconds);
  CHECK(r.steps < prm.max_steps);
  CHECK(r.error_l2 < 0.034);
}

// Lame disc (b = 5a, free rim, p = 20 MPa in water particles), the exact finite-disc solution.
// With concentric rings (a smooth wall): measured 4.12% at a/dx = 4 and 3.95% at a/dx = 8,
// within the 5%. On the square lattice the staircase wall concentrates the hoop stress
// at its corners: 9.3% at a/dx = 8 (reported, not asserted).
TEST_CASE("water-filled hole: Lame disc within 5% (moving ghosts, ring particles)",
          "[validation][water]") {
  iksph::cases::lame_parameters prm;
  for (const int cells : {4, 8}) {
    prm.cells_per_radius = cells;
    const auto r = iksph::cases::run_lame<wet<moving>>(prm);
    std::printf(
        "Lame disc, rings, moving ghosts, a/dx = %d: rel. L2 %.4f (s_rr %.4f, s_tt %.4f), %zu "
        "particles, %zu steps, %.1f s\n",
        cells, r.error_l2, r.error_rr, r.error_tt, r.particles, r.steps, r.seconds);
    INFO("a/dx = " << cells);
    CHECK(r.steps < prm.max_steps);
    CHECK(r.error_l2 < 0.05);
  }
  prm.rings = false;
  const auto lattice = iksph::cases::run_lame<wet<moving>>(prm);
  std::printf("Lame disc, square lattice, moving ghosts, a/dx = 8: rel. L2 %.4f (reported)\n",
              lattice.error_l2);
  CHECK(std::isfinite(lattice.error_l2));
}
