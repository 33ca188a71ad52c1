// Oscillating plate (Gray, Monaghan & Swift 2001): period against thin-plate theory.
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/correction/randles_libersky.hpp"
#include "iksph/hourglass/ganzenmueller.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/plate_case.hpp"

namespace {
// Kernel gradient correction (accurate strain at the free faces) and
// hourglass control (no zero-energy modes): without them the updated
// Lagrangian plate is too soft (periods 8-45% long, worse with resolution;
// docs/theory.md has the measurements).
struct plate_config : iksph::presets::elastic_solid<2> {
  using correction = iksph::randles_libersky<2>;
  using hourglass = iksph::ganzenmueller_hourglass<>;
};

iksph::cases::plate_result run(int cells) {
  iksph::cases::plate_parameters prm;
  prm.cells_across = cells;
  prm.vf = 0.001;  // linear regime (tip deflection ~ 1.5% of L)
  prm.periods = 1.6;
  const auto r = iksph::cases::run_plate<plate_config>(prm);
  std::printf(
      "plate H/dx = %2d: %5zu particles, %6zu steps, %6.1f s: period %.4f s, thin-plate "
      "%.4f s, error %.4f\n",
      cells, r.particles, r.steps, r.seconds, r.period, r.exact, r.relative_error);
  return r;
}
}  // namespace

// Tolerance 5% (issue #2). Thin-plate theory ignores shear deformation and
// rotary inertia, which lengthen the period by about 1% at L/H = 10.
TEST_CASE("oscillating plate: period within 5% of thin-plate theory", "[validation][plate]") {
  const auto r = run(12);
  CHECK(r.period > 0);
  CHECK(r.relative_error < 0.05);
}

TEST_CASE("oscillating plate converges with resolution (slow)", "[validation][plate][slow]") {
  const auto coarse = run(10);
  const auto fine = run(20);
  CHECK(fine.relative_error < coarse.relative_error);
  CHECK(fine.relative_error < 0.025);
}
