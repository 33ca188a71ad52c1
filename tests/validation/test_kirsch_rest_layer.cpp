// Kirsch at a/dx = 16 (docs/status.md open problem 2) with the confining layer at rest and
// hourglass control: the setting that removes the stress layer's growing mode
// (tests/stability/test_confined_energy.cpp; docs/stability.md, "The undamped stress layer").
// With the default layer the a/dx = 16 plate does not settle within 20000 steps (14.4%).
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/hourglass/ganzenmueller.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/kirsch_case.hpp"
#include "support/rest_layer.hpp"

namespace {
using iksph::testing::rest_layer;
struct rest_hourglass : iksph::presets::elastic_solid<2> {
  using boundary = rest_layer;
  using hourglass = iksph::ganzenmueller_hourglass<double>;
};

iksph::cases::kirsch_result run(int cells_per_radius) {
  iksph::cases::kirsch_parameters prm;
  prm.cells_per_radius = cells_per_radius;
  prm.max_steps = 20000;
  const auto r = iksph::cases::run_kirsch<rest_hourglass>(prm);
  std::printf(
      "Kirsch, layer at rest + hourglass, a/dx = %2d: %6zu particles, %5zu steps, %6.1f s: rel. "
      "L2 %.4f (fixed annulus %.4f)\n",
      cells_per_radius, r.particles, r.steps, r.seconds, r.error_l2, r.error_fixed);
  return r;
}
}  // namespace

TEST_CASE("Kirsch hole at a/dx = 16 settles with the layer at rest and hourglass control",
          "[validation][kirsch][slow]") {
  const auto coarse = run(8), fine = run(16);
  // Settled well before the step limit (the default layer runs into it at a/dx = 16).
  CHECK(fine.steps < 20000);
  // Issue #15's target at a/dx = 16 (2.5%); measured 2.20% (session 7).
  CHECK(fine.error_l2 <= 0.025);
  // Converging: the fixed annulus's error falls with resolution (2.72% -> 2.09% measured).
  CHECK(fine.error_fixed < coarse.error_fixed);
}
