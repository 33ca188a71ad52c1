// Kirsch: stresses around a traction-free circular hole under biaxial far-field stress.
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/kirsch_case.hpp"

namespace {
struct confined : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};

iksph::cases::kirsch_result run(int cells_per_radius) {
  iksph::cases::kirsch_parameters prm;
  prm.cells_per_radius = cells_per_radius;
  const auto r = iksph::cases::run_kirsch<confined>(prm);
  std::printf(
      "Kirsch a/dx = %2d: %6zu particles, %5zu steps, %6.2f s: rel. L2 (r >= a + 2dx, r <= 4a) "
      "%.4f (s_rr %.4f, s_tt %.4f); on the fixed annulus 1.5a..4a %.4f\n",
      cells_per_radius, r.particles, r.steps, r.seconds, r.error_l2, r.error_rr, r.error_tt,
      r.error_fixed);
  return r;
}
}  // namespace

// Tolerance 5% relative L2 (issue #2) at a/dx = 8. The hole is carved out of a
// square lattice, so its effective radius is off by O(dx) and the error is
// first order; the order is measured on a fixed annulus so that the sample
// region does not move with dx.
TEST_CASE("Kirsch hole: stresses within 5% and converging", "[validation][kirsch]") {
  const auto coarse = run(4);
  const auto fine = run(8);
  const double order = std::log2(coarse.error_fixed / fine.error_fixed);
  std::printf("Kirsch observed order (fixed annulus, a/dx 4 -> 8): %.2f\n", order);
  CHECK(fine.error_l2 < 0.05);
  CHECK(fine.error_fixed < coarse.error_fixed);
  CHECK(order > 0.5);
}
