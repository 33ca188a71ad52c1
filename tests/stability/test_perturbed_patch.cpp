// Patch test on a lattice perturbed randomly by 10% of dx (issue #6 asks for 2%). With the
// default symmetric momentum sum a uniform stress is no discrete equilibrium of an irregular set
// (measured with and without an initial relaxation of the positions); the difference form with
// a gradient correction makes a uniform strain an exact equilibrium (docs/stability.md).
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/drive/guard.hpp"
#include "iksph/hourglass/ganzenmueller.hpp"
#include "iksph/momentum/forms.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "stability/stability_cases.hpp"

namespace {
struct confined : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};
struct confined_difference : confined {
  using momentum = iksph::difference_momentum;
};
struct confined_difference_corrected : confined_difference {
  using correction = iksph::randles_libersky<2>;
};
struct confined_consistent : confined_difference_corrected {
  using hourglass = iksph::ganzenmueller_hourglass<double>;
};
void show(const char* name, const iksph::stability::patch_result& r) {
  std::printf(
      "patch %-22s: %zu interior, %zu steps, %.1f s: max error %.2e, mean %.2e (relaxation "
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

// The acceptance figure: the difference momentum sum with the Randles-Libersky
// correction and hourglass control, no relaxation. A linear displacement then gives the same
// corrected strain and stress at every particle, the difference sum of a uniform stress is zero
// on any arrangement, and the hourglass force of a linear displacement is zero: the uniform
// stress is an exact discrete equilibrium. 5000 steps at least, so that an instability would
// show (the variants below blow up within 500-7300 steps).
TEST_CASE(
    "perturbed patch: 10% and 20% perturbations within 2% (difference momentum, "
    "correction, hourglass control)",
    "[stability][patch]") {
  for (const double perturbation : {0.1, 0.2}) {
    const auto r =
        iksph::stability::run_perturbed_patch<confined_consistent>(perturbation, 0, 16, 5000);
    show(perturbation < 0.15 ? "10%, consistent" : "20%, consistent", r);
    CHECK(r.interior > 0);
    CHECK(r.max_error < 0.02);
  }
  const auto r32 = iksph::stability::run_perturbed_patch<confined_consistent>(0.1, 0, 32, 5000);
  show("10%, consistent, 32 x 32", r32);
  CHECK(r32.max_error < 0.02);
}

// Each ingredient is needed, so the test above can fail: without the correction the difference
// sum is inconsistent (a linear displacement gives the strain M_i eps, not uniform) and without
// hourglass control the corrected sums have zero-energy modes; both runs grow until the guard
// stops them (measured: step 6560 and step 7280 of the 16 x 16 patch at 10%).
TEST_CASE(
    "perturbed patch: the difference sum without correction or hourglass control is "
    "unstable",
    "[stability][patch]") {
  CHECK_THROWS_AS(iksph::stability::run_perturbed_patch<confined_difference>(0.1, 0, 16, 10000),
                  iksph::guard_error);
  CHECK_THROWS_AS(
      iksph::stability::run_perturbed_patch<confined_difference_corrected>(0.1, 0, 16, 10000),
      iksph::guard_error);
}
