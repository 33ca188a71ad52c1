// Volume-controlled injection into a static crack (issue #17 item 1; examples/cases/
// injection_case.hpp): the pump's volume, the network's measured opening and the pressure from
// the fluid mass balance against Sneddon's crack, (V_0 + C p) exp(p / K_f) = V_0 + V_inj,
// C = 2 pi (1 - nu^2) a^2 / E.
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/fracture/concept.hpp"
#include "iksph/loading/volume_control.hpp"
#include "iksph/presets/hydrofrac.hpp"

#include "cases/injection_case.hpp"

namespace {

/// presets::hydrofrac (moving ghosts, Coulomb contact) with the pump and no fracture.
struct pumped : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::volume_controlled_loading<double>;
  using fracture = iksph::no_fracture<double>;
};

iksph::cases::injection_result run(int cells, double bulk_modulus) {
  iksph::cases::injection_parameters p;
  p.crack.cells_per_half_length = cells;
  p.crack.cfl = 0.2;  // moving ghosts
  p.bulk_modulus = bulk_modulus;
  const auto r = iksph::cases::run_injected_crack<pumped>(p);
  std::printf(
      "volume control, a/dx = %d, K_f = %.3g Pa (used %.3g): p %.4f MPa vs %.4f (%+.2f%%); "
      "opening %.4g m^2 vs Sneddon at that p %.4g (%+.2f%%); mass balance %.2g; %zu segments, "
      "%zu steps, %.1f s\n",
      cells, bulk_modulus, r.effective_bulk_modulus, r.pressure / 1e6, r.expected_pressure / 1e6,
      100 * (r.pressure / r.expected_pressure - 1), r.opening, r.sneddon_opening,
      100 * (r.opening / r.sneddon_opening - 1), r.balance_error, r.segments, r.steps, r.seconds);
  CHECK(r.failures == 0);
  CHECK(r.segments == std::size_t(2 * cells));  // every crack column counted once
  CHECK(r.balance_error < 1e-9);  // the network is full: the fluid fills exactly its volume
  return r;
}

}  // namespace

TEST_CASE("Volume control: a pump fills a static crack to Sneddon's pressure (a/dx = 5)",
          "[validation][volume_control]") {
  // K_f = 1 MPa: below the explicit step's bound, so the run's fluid is the closed form's; half
  // of the injected volume goes into compressing it (V / K_f = C at p = 1 MPa).
  const auto r = run(5, 1e6);
  CHECK(r.effective_bulk_modulus == 1e6);
  // a/dx = 5: the crack is 9% more compliant than Sneddon's (its opening, measured from the face
  // partners), so the pressure lands 4.4% low (measured; 10% and 6% leave room for the machine).
  CHECK(std::abs(r.opening / r.sneddon_opening - 1) < 0.12);
  CHECK(std::abs(r.pressure / r.expected_pressure - 1) < 0.06);
}

TEST_CASE("Volume control with water: the fluid stiffness is bounded by the step (a/dx = 5)",
          "[validation][volume_control]") {
  // K_f = 2.2 GPa exceeds what the explicit step carries: the model uses K below it (reported),
  // which makes the fluid softer than water and the pressure lower than water's closed form.
  const auto r = run(5, 2.2e9);
  CHECK(r.effective_bulk_modulus < 0.1 * 2.2e9);
  CHECK(r.pressure < r.expected_pressure);
  CHECK(r.pressure > 0.6 * r.expected_pressure);              // measured 0.78
  CHECK(std::abs(r.opening / r.sneddon_opening - 1) < 0.12);  // the crack as above
}

TEST_CASE("Volume control converges: a/dx = 10", "[validation][volume_control][slow]") {
  // Measured: p -0.73% (a/dx 5: -4.42%), opening +1.48% (+9.40%); with water p -10.9% (-22.2%)
  // at K 5.4e7 Pa (2.5e7): the bound on K grows like 1/dx.
  const auto r = run(10, 1e6);
  CHECK(std::abs(r.pressure / r.expected_pressure - 1) < 0.02);
  CHECK(std::abs(r.opening / r.sneddon_opening - 1) < 0.03);
  const auto w = run(10, 2.2e9);
  CHECK(w.pressure / w.expected_pressure > 0.85);
}
