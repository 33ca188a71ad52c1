// The injection rate in physical units (issue #17 acceptance; examples/cases/kgd_case.hpp): the
// breakdown pressure p_b of a notch (a0 = 4 cm, a0/dx = 5, sigma_h = 2 MPa) under a pump of rate
// Q (m^2/s) and 8 Q. Inviscid (volume control, or cubic-law flow at a vanishing viscosity) the
// fluid's pressure is uniform, and a quasi-static breakdown does not depend on the rate; with a
// viscous fluid the pressure falls from the source to the notch's tips, so the source must rise
// higher before the tips break: p_b rises with Q mu_f, as the viscosity-dominated regime says.
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/loading/cubic_law_loading.hpp"
#include "iksph/loading/volume_control.hpp"
#include "iksph/presets/hydrofrac.hpp"

#include "cases/kgd_case.hpp"

namespace {

struct pumped : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::volume_controlled_loading<double>;
};
struct flowing : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::cubic_law_loading<double>;
};

/// p_b at a pump that would raise Sneddon's notch by `rate` Pa of net pressure per period of the
/// plate (0.0625 and 0.5 MPa: Q = 2.95e-4 and 2.36e-3 m^2/s); the run stops at the first failure.
template <class Config>
double breakdown(double rate, double viscosity, const char* label) {
  iksph::cases::kgd_parameters p;
  p.cells_per_notch = 5;
  p.final_ratio = 1.3;  // the first failure ends the run
  p.breakdown_rate = rate;
  p.viscosity = viscosity;
  // With flow the pressure is not uniform, so the layer cannot carry the Westergaard field of a
  // uniform pressure (the window): the plate's sides carry the far field for every model here.
  p.window = false;
  const auto r = iksph::cases::run_kgd<Config>(p);
  std::printf("%s, mu %.3g Pa s, Q %.4g m^2/s: p_b %.4f MPa (%zu steps, %.1f s)\n", label,
              viscosity, r.breakdown_rate, r.breakdown_pressure / 1e6, r.steps, r.seconds);
  REQUIRE(r.broke);
  return r.breakdown_pressure;
}

}  // namespace

TEST_CASE("Inviscid injection: the breakdown pressure does not depend on the rate",
          "[validation][flow][rate]") {
  // Issue #17: within 2% over a factor 8 in Q. Measured +1.01% (volume control) and +0.94% (cubic
  // law at 1e-9 Pa s), 10.73 and 10.72 MPa at Q; 2.5% between 0.125 and 1 MPa per period, where
  // the faster pump's dynamic overshoot shows.
  const double vc = breakdown<pumped>(0.0625e6, 0, "volume control");
  const double vc8 = breakdown<pumped>(0.5e6, 0, "volume control");
  CHECK(std::abs(vc8 / vc - 1) < 0.02);
  const double fl = breakdown<flowing>(0.0625e6, 1e-9, "cubic law");
  const double fl8 = breakdown<flowing>(0.5e6, 1e-9, "cubic law");
  CHECK(std::abs(fl8 / fl - 1) < 0.02);
  CHECK(fl == Approx(vc).epsilon(0.02));  // the inviscid limit of the flow is the pump's
}

TEST_CASE("Viscous injection: the breakdown pressure rises with Q mu_f",
          "[validation][flow][rate]") {
  // Measured at 8 Q: 10.82 (1e-9 Pa s), 11.01 (1e-3), 13.10 MPa (1e-2); at 1e-2 Pa s and Q:
  // 10.94 MPa (+20% from Q to 8 Q, against +0.9% inviscid).
  const double inviscid = breakdown<flowing>(0.5e6, 1e-9, "cubic law");
  const double water = breakdown<flowing>(0.5e6, 1e-3, "cubic law");
  const double slow = breakdown<flowing>(0.0625e6, 1e-2, "cubic law");
  const double fast = breakdown<flowing>(0.5e6, 1e-2, "cubic law");
  CHECK(water > inviscid);
  CHECK(fast > water);
  CHECK(fast > 1.1 * slow);
  CHECK(slow < 1.05 * inviscid);  // slow enough, the viscous fluid evens out too
}
