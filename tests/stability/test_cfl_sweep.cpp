// CFL sweep: a free vibrating block is stable (bounded energy error) up to the measured limit of
// kick-drift-kick; past it the run is stopped by the guard with a message, before any NaN.
#include <cstdio>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/correction/randles_libersky.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "stability/stability_cases.hpp"

namespace {

using plain = iksph::presets::elastic_solid<2>;
struct corrected : plain {
  using correction = iksph::randles_libersky<2>;
};

struct sweep_row {
  double cfl;
  int corrected;
  iksph::stability::guarded_result r;
};

template <class C>
iksph::stability::guarded_result run_at(double cfl, std::size_t steps) {
  iksph::stability::block_parameters prm;  // 20 x 20 particles of the paper's rock
  prm.cfl = cfl;
  prm.fixed_step = cfl > 1;  // kick_drift_kick accepts C <= 1; beyond, a fixed dt = C h / c_p
  auto s = iksph::stability::make_free_block<C>(prm);
  return iksph::stability::run_sampled(s, steps, 50);
}

}  // namespace

// Measured (docs/stability.md): plain SPH is stable up to C = 1.85 and unstable from C = 1.90;
// with Randles-Libersky correction stable up to 1.14, unstable from 1.16 (h = 1.3 dx, cubic
// spline, free block). The stable side is asserted at 0.95 of the limit, the unstable side at
// 1.05 of it. The energy error of velocity Verlet grows as C^2 (1% at C = 1).
TEST_CASE("CFL sweep: stable up to the limit, stopped by the guard past it", "[stability][cfl]") {
  const std::size_t steps = 3000;
  std::vector<sweep_row> rows;
  for (const double c : {0.25, 0.5, 1.0, 1.5, 1.75, 2.0, 2.5})
    rows.push_back({c, 0, run_at<plain>(c, steps)});
  for (const double c : {0.25, 0.5, 1.0, 1.08, 1.25, 1.5})
    rows.push_back({c, 1, run_at<corrected>(c, steps)});
  const double limit[2] = {1.875, 1.15};
  iksph::io::csv_table t({"cfl", "corrected", "stopped", "steps", "max_dev"});
  for (const auto& row : rows) {
    const auto& r = row.r;
    std::printf("CFL %.2f %-9s: %s after %zu steps, max energy error %.3e %s\n", row.cfl,
                row.corrected ? "corrected" : "plain", r.stopped ? "STOPPED" : "ran", r.steps,
                r.max_dev, r.message.c_str());
    t.add_row({row.cfl, double(row.corrected), r.stopped ? 1.0 : 0.0, double(r.steps), r.max_dev});
    const double lim = limit[row.corrected];
    INFO("C = " << row.cfl << (row.corrected ? " corrected" : " plain") << ": " << r.message);
    if (row.cfl <= 0.95 * lim) {
      CHECK_FALSE(r.stopped);
      CHECK(r.steps == steps);
      // Bounded: second order in dt; measured 1.0% (plain) and 1.1% (corrected) at C = 1,
      // 1.5% corrected at 1.08, 3.2% plain at 1.75.
      CHECK(r.max_dev < 0.014 * row.cfl * row.cfl + 1e-3);
    } else if (row.cfl >= 1.05 * lim) {
      REQUIRE(r.stopped);
      // Stopped by a range guard (strain increment or density), not by a non-finite value.
      CHECK((r.field == "|L| dt" || r.field == "rho/rho0"));
      CHECK(r.message.find("step ") != std::string::npos);
      CHECK(r.message.find("particle ") != std::string::npos);
      CHECK(r.steps < 1000);
    }
  }
  if (const auto dir = iksph::stability::csv_dir(); !dir.empty()) t.write(dir / "cfl_sweep.csv");
}
