// Patch tests: a block under confining stress settles to the uniform state (2D and 3D).
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/patch_case.hpp"

namespace {
template <int D>
struct confined : iksph::presets::elastic_solid<D> {
  using boundary = iksph::stress_layer<D>;
};
}  // namespace

// Tolerance 1% (issue #2). A uniform stress is an exact discrete equilibrium of
// the SPH sums with the stress layer, so the residual measures how well the
// dynamic relaxation and the moving boundary layer reach it.
TEST_CASE("patch test 2D: biaxial 10/5 MPa settles to the uniform stress within 1%",
          "[validation][patch]") {
  iksph::cases::patch_parameters prm;  // 32 x 32 particles, paper's rock
  const auto r = iksph::cases::run_patch<confined<2>>(prm);
  std::printf(
      "patch 2D: %zu particles, %zu interior, %zu steps, %.2f s: max error %.3e, mean %.3e\n",
      r.particles, r.interior, r.steps, r.seconds, r.max_error, r.mean_error);
  CHECK(r.interior > 200);
  CHECK(r.max_error < 0.01);
}

TEST_CASE("patch test 3D: triaxial 10/5/7.5 MPa settles to the uniform stress within 1%",
          "[validation][patch][3d]") {
  iksph::cases::patch_parameters prm;
  prm.cells = 14;
  const auto r = iksph::cases::run_patch<confined<3>>(prm);
  std::printf(
      "patch 3D: %zu particles, %zu interior, %zu steps, %.2f s: max error %.3e, mean %.3e\n",
      r.particles, r.interior, r.steps, r.seconds, r.max_error, r.mean_error);
  CHECK(r.interior > 100);
  CHECK(r.max_error < 0.01);
}
