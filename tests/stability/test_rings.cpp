// Colliding rubber rings (Gray, Monaghan & Swift 2001): with artificial stress the rings bounce
// without fragmenting and the energy stays bounded; without it they tear (the tensile
// instability the test is about), so the test can fail.
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/presets/elastic_solid.hpp"
#include "iksph/stabilisation/gray_monaghan_swift.hpp"
#include "iksph/viscosity/monaghan.hpp"

#include "stability/stability_cases.hpp"

namespace {

/// Gray et al.'s set-up: Monaghan viscosity (alpha = beta = 1), no correction.
struct viscous : iksph::presets::elastic_solid<2> {
  using viscosity = iksph::monaghan_viscosity<>;
};
/// ... plus the artificial stress, epsilon = 0.3, n = 4 (the paper's values, our defaults).
struct stabilised : viscous {
  using artificial_stress = iksph::gray_monaghan_swift<2>;
};

void show(const char* name, const iksph::stability::rings_result& r) {
  std::printf(
      "rings %-6s: %zu particles, %zu steps, %.1f s, approach %.2f m/s: max E/E0 %.4f, broken "
      "bonds %.4f, nearest neighbour %.2f..%.2f dx %s\n",
      name, r.particles, r.run.steps, r.run.seconds, r.approach_speed, r.max_energy_ratio,
      r.broken_fraction, r.min_separation, r.max_gap, r.run.message.c_str());
}

}  // namespace

// dx = 2 mm (5 particles across the 1 cm wall; the paper used 1 mm: docs/stability.md shows
// both), 12 ms: contact, maximum compression, rebound and separation.
TEST_CASE("colliding rubber rings: artificial stress prevents fragmentation",
          "[stability][rings]") {
  iksph::stability::rings_parameters prm;
  prm.dx = 0.002;
  prm.t_end = 0.012;
  prm.name = "rings_as";
  const auto as = iksph::stability::run_rings<stabilised>(prm, [](auto&) {});
  show("AS", as);
  prm.name = "rings_plain";
  const auto plain = iksph::stability::run_rings<viscous>(prm, [](auto&) {});
  show("no AS", plain);

  // With artificial stress: not stopped, no bond (pair closer than 1.5 dx at t = 0) stretched
  // beyond 2.5 dx, no particle pairing (nearest neighbour >= 0.5 dx; measured 0.96), energy
  // bounded by its initial value (viscosity only dissipates; measured max 0.956).
  CHECK_FALSE(as.run.stopped);
  CHECK(as.broken_fraction == 0);
  CHECK(as.min_separation > 0.5);
  CHECK(as.max_energy_ratio < 1.01);

  // Without: the tensile instability appears in the stretched outer fibres after the bounce:
  // particles pair up (measured nearest neighbour 0.13 dx) and bonds tear (2.9% of them).
  CHECK(plain.broken_fraction > 0.01);
  CHECK(plain.min_separation < 0.3);
}
