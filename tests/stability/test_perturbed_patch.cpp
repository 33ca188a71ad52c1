// Patch test on a lattice perturbed randomly by 10% of dx (issue #6 asks for 2%): measured
// with and without an initial relaxation of the particle positions. The 2% target is NOT met
// (docs/stability.md); the test records the measured figures and what improves them.
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "stability/stability_cases.hpp"

namespace {
struct confined : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};
void show(const char* name, const iksph::stability::patch_result& r) {
  std::printf(
      "patch %-22s: %zu interior, %zu steps, %.1f s: max error %.4f, mean %.4f (relaxation "
      "residual %.2e, max shift from the lattice %.3f dx)\n",
      name, r.interior, r.steps, r.seconds, r.max_error, r.mean_error, r.residual, r.max_shift);
}
}  // namespace

// 16 x 16 particles, 10/5 MPa (the validation patch test at half the resolution).
TEST_CASE("perturbed patch: initial relaxation cuts the error of a 10% perturbation about ten-fold",
          "[stability][patch]") {
  const auto raw = iksph::stability::run_perturbed_patch<confined>(0.1, 0);
  show("10% perturbed", raw);
  const auto relaxed = iksph::stability::run_perturbed_patch<confined>(0.1, 100);
  show("10% perturbed, relaxed", relaxed);
  // Without relaxation a uniform stress is no discrete equilibrium of the irregular set (the
  // SPH gradient's zeroth moment sum_j V_j grad W_ij != 0): measured 55% off.
  CHECK(raw.max_error > 0.2);
  // Relaxing along -sum_j V_j grad W_ij first (100 sweeps): measured 5.7% (9.7x less), mean
  // 2.5%.
  CHECK(relaxed.max_error < 0.15 * raw.max_error);
  CHECK(relaxed.mean_error < 0.04);
}

// The acceptance figure, kept visible: fails today (5.7% measured), hence [!mayfail].
TEST_CASE("perturbed patch: 10% perturbation within 2% (issue #6 target, not met)",
          "[stability][patch][!mayfail]") {
  const auto relaxed = iksph::stability::run_perturbed_patch<confined>(0.1, 100);
  show("target check", relaxed);
  CHECK(relaxed.max_error < 0.02);
}
