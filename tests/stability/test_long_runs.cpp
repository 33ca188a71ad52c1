// 10^5-step runs (Catch tag [slow]: `ctest -L stability_slow`): free vibration without
// viscosity keeps its energy within 1%; a plate held in tension just below its strength does
// not fail, just above it fails everywhere at once, in tension.
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "stability/stability_cases.hpp"

namespace {
/// Elastic rock with the Rankine (tension cut-off) criterion and a confining layer.
struct tensile_rock : iksph::presets::elastic_solid<2> {
  using fracture = iksph::rankine<>;
  using boundary = iksph::stress_layer<2>;
};
}  // namespace

TEST_CASE("free vibration, 10^5 steps without viscosity: energy drift below 1%",
          "[stability][drift][slow]") {
  iksph::stability::block_parameters prm;  // free 20 x 20 block, C = 0.3
  auto s = iksph::stability::make_free_block<iksph::presets::elastic_solid<2>>(prm);
  const auto r = iksph::stability::run_sampled(s, 100000, 500);
  std::printf("free vibration: %zu steps, %.1f s: energy drift %.3e, max deviation %.3e %s\n",
              r.steps, r.seconds, r.drift, r.max_dev, r.message.c_str());
  CHECK_FALSE(r.stopped);
  CHECK(r.steps == 100000);
  CHECK(r.drift < 0.01);
  CHECK(r.max_dev < 0.01);
  if (const auto dir = iksph::stability::csv_dir(); !dir.empty()) {
    iksph::io::csv_table t({"step", "energy_ratio"});
    for (std::size_t k = 0; k < r.energy.size(); ++k)
      t.add_row({double(k * 500), r.energy[k] / r.energy[0]});
    t.write(dir / "drift.csv");
  }
}

TEST_CASE("plate in tension for 10^5 steps: no failure at 0.98 sigma_t, failure at 1.02",
          "[stability][tension][slow]") {
  const double st = 25.5e6;  // the paper's tensile strength
  const auto below = iksph::stability::run_tension_plate<tensile_rock>(0.98 * st, st, 100000);
  std::printf("tension 0.98 sigma_t: %zu particles, %zu steps, %.1f s: %zu failures %s\n",
              below.particles, below.steps, below.seconds, below.failures, below.message.c_str());
  CHECK_FALSE(below.stopped);
  CHECK(below.steps == 100000);
  CHECK(below.failures == 0);
  // Just above: the uniform stress exceeds the cut-off everywhere, so every particle fails in
  // tension on the first step (nowhere else is "expected": the state is uniform).
  const auto above = iksph::stability::run_tension_plate<tensile_rock>(1.02 * st, st, 1000);
  std::printf("tension 1.02 sigma_t: %zu failures (%zu tensile), first at step %zu %s\n",
              above.failures, above.tensile, above.first_step, above.message.c_str());
  CHECK_FALSE(above.stopped);
  CHECK(above.failures == above.particles);
  CHECK(above.tensile == above.failures);
  CHECK(above.first_step <= 1);
}
