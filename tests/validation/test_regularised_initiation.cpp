// Fracture initiation under refinement (issue #15 item 4): a local criterion's initiation load at
// a sharp tip keeps falling as dx shrinks; the criterion on the stress averaged over a material
// length l_c (fracture/regularised.hpp) converges.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>

#include "iksph/analytic/crack.hpp"

#include "cases/initiation_case.hpp"

namespace {

/// The pressurised slit (examples/initiation.cpp --slit): a 0.16 m plate, no confining stress,
/// a water-filled slit from (-0.02, 0) to (0.02, 0) m, Rankine at 25.5 MPa, 1000 Pa/step at 160
/// across (the same Pa/s at the others).
iksph::cases::initiation_parameters slit(int cells, double length) {
  iksph::cases::initiation_parameters p;
  p.geometry = iksph::cases::initiation_geometry::slit;
  p.cells = cells;
  p.length = length;
  p.rankine = true;
  p.half_width = 0.08;
  p.sx = p.sy = 0;
  p.rate = 1000;
  p.reference_cells = 160;
  p.balance_steps = 0;
  return p;
}

double initiation_mpa(const iksph::cases::initiation_parameters& p, const char* what) {
  const auto r = iksph::cases::run_initiation(p);
  REQUIRE(r.initiation);
  std::printf(
      "%s, %3d across, l_c %.3g m = %.2f dx: %.4f MPa at step %zu (%zu particles, "
      "wall %.1f s, cpu %.1f s)\n",
      what, p.cells, p.length, p.length * p.cells / (2 * p.half_width),
      r.initiation->pressure / 1e6, r.initiation->step, r.particles, r.wall_seconds, r.cpu_seconds);
  return r.initiation->pressure / 1e6;
}

}  // namespace

TEST_CASE("notched plate: local initiation keeps falling with dx, regularised converges",
          "[slow][regularised][notch]") {
  const int cells[3] = {40, 80, 160};
  double local[3], reg[3];
  for (int k = 0; k < 3; ++k) local[k] = initiation_mpa(slit(cells[k], 0), "slit, local");
  for (int k = 0; k < 3; ++k) reg[k] = initiation_mpa(slit(cells[k], 0.01), "slit, l_c");
  std::printf("slit local: ratios p(N)/p(2N) %.3f %.3f (sqrt 2 = 1.414)\n", local[0] / local[1],
              local[1] / local[2]);
  std::printf("slit regularised: differences %.2f%% %.2f%%\n",
              100 * std::abs(reg[1] - reg[0]) / reg[1], 100 * std::abs(reg[2] - reg[1]) / reg[2]);
  // Local: the first-row stress grows like 1/sqrt(dx), so each halving lowers the load by a
  // factor near sqrt(2); 1.2 leaves room for the coarse end, where the tip is only 5 dx long.
  CHECK(local[0] / local[1] > 1.2);
  CHECK(local[1] / local[2] > 1.2);
  // Regularised: averaging lowers the tip stress, so it initiates above the local criterion;
  // once l_c is resolved (5 and 10 dx) the figure settles: 28.25, 57.24, 55.88 MPa measured
  // (differences 50.6%, 2.4%). 5% on the last difference: issue #15's tolerance for resolution
  // independence.
  for (int k = 0; k < 3; ++k) CHECK(reg[k] > local[k]);
  CHECK(std::abs(reg[2] - reg[1]) < std::abs(reg[1] - reg[0]));
  CHECK(std::abs(reg[2] - reg[1]) / reg[2] < 0.05);
}

// The same slit computed right, so that the regularised criterion meets its continuum limit:
// the opening rule (moving ghosts with shielding: the faces carry the water pressure and open as
// Sneddon's crack, docs/validation.md "Pressurised crack"), gradient correction and hourglass
// control (cases::stabilised: without it a zero-energy mode grows at the overstressed tip under
// slow loading and the run at 160 across initiates at 55 MPa), and a window of an infinite plate
// (the boundary layer carries the slit's Westergaard field at the current pressure). The
// continuum limit, analytic::nonlocal_rankine_initiation (the Westergaard field averaged with
// the same bell weight; tests/unit/test_analytic.cpp), is 35.30 MPa for a = 2 cm, l_c = 1 cm,
// sigma_t = 25.5 MPa. Fast ramp to 20 MPa (below every initiation), hold, then 1000 Pa/step at
// 160 across (the same Pa/s coarser, CFL 0.2).
TEST_CASE("slit computed right: regularised initiation converges to the continuum limit",
          "[slow][regularised][notch]") {
  const double exact =
      iksph::analytic::nonlocal_rankine_initiation(25.5e6, 0.02, 0.14, 0.01).pressure / 1e6;
  const int cells[3] = {40, 80, 160};
  double reg[3], err[3];
  for (int k = 0; k < 3; ++k) {
    auto p = slit(cells[k], 0.01);
    p.opening = true;
    p.stabilise = true;
    p.cfl = 0.2;
    p.infinite = true;
    p.fast_to = 20e6;
    reg[k] = initiation_mpa(p, "slit computed right, l_c");
    err[k] = reg[k] / exact - 1;
  }
  std::printf(
      "slit computed right: continuum limit %.3f MPa; SPH %+.2f%% %+.2f%% %+.2f%% "
      "(l_c = 2.5, 5, 10 dx)\n",
      exact, 100 * err[0], 100 * err[1], 100 * err[2]);
  // The error falls as l_c / dx grows (measured -20.3%, -9.5%, +3.5%: 28.15, 31.95, 36.54 MPa),
  // and at l_c = 10 dx the SPH figure lies within 5% of the continuum's (issue #15's tolerance;
  // what is left is the discretisation of the tip at a/dx = 20: held at 36 MPa, the averaged s1
  // ahead of the tip is 0.970 of the continuum's).
  CHECK(std::abs(err[1]) < std::abs(err[0]));
  CHECK(std::abs(err[2]) < std::abs(err[1]));
  CHECK(std::abs(err[2]) < 0.05);
}

// The HF-NF model (the paper's case B2: 10/10 MPa, theta 50 deg, Mohr-Coulomb c = 25 MPa,
// phi = 45 deg, sigma_t = 25.5 MPa, 200 Pa/step at 300 across, the same Pa/s coarser), stopped at
// the first HF initiation, with regularised Mohr-Coulomb (l_c = 0.02 m) and with the local one.
// One resolution per run: IKSPH_HFNF_CELLS (default 100); IKSPH_HFNF_FAST_TO (Pa, default 0)
// ramps at ten times the rate to that pressure, holds 3000 steps (at 300 across), then goes on
// at the paper's rate (at 100 across, to 28 MPa: 34.1116 instead of 34.0308 MPa, +0.24%).
// Issue #15 asks for under 5% between 100, 200 and 300 across: NOT met (docs/validation.md,
// "Regularised initiation": 34.03 MPa at 100, 46.14 at 200). What the test asserts: averaging
// lowers the tip stress, so the regularised initiation lies above the local one; and the figure
// recorded for this resolution is reproduced (the run is deterministic; 0.5% covers a compiler
// change in the last digits of a long undamped run).
TEST_CASE("HF-NF: regularised and local HF initiation pressure at one resolution",
          "[slow][regularised][hfnf_resolution]") {
  iksph::cases::initiation_parameters p;  // the HF-NF model, case B2
  p.cells = 100;
  if (const char* e = std::getenv("IKSPH_HFNF_CELLS")) p.cells = std::atoi(e);
  if (const char* e = std::getenv("IKSPH_HFNF_FAST_TO")) p.fast_to = std::atof(e);
  REQUIRE(p.cells >= 40);
  const double local = initiation_mpa(p, "HF-NF, local Mohr-Coulomb");
  p.length = 0.02;
  const double reg = initiation_mpa(p, "HF-NF, regularised Mohr-Coulomb");
  std::printf(
      "HF-NF %d across: regularised %.4f MPa, local %.4f MPa (recorded: regularised "
      "34.03 at 100, 46.14 at 200 across)\n",
      p.cells, reg, local);
  CHECK(reg > local);
  if (p.cells == 100 && p.fast_to == 0) CHECK(reg == Approx(34.0308).epsilon(0.005));
  if (p.cells == 200 && p.fast_to == 28e6) CHECK(reg == Approx(46.1395).epsilon(0.005));
}
