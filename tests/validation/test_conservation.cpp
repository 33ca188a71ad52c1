// Conservation: energy and linear momentum of a freely vibrating block without viscosity.
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/correction/randles_libersky.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/conservation_case.hpp"

namespace {
struct corrected : iksph::presets::elastic_solid<2> {
  using correction = iksph::randles_libersky<2>;
};

template <class C>
void check_conservation(const char* name) {
  iksph::cases::conservation_parameters prm;  // 20 x 20 particles, 10^4 steps
  const auto r = iksph::cases::run_conservation<C>(prm);
  std::printf(
      "%s: %zu particles, %zu steps, %.2f s: energy drift %.3e (max deviation %.3e), "
      "momentum error %.3e\n",
      name, r.particles, r.steps, r.seconds, r.energy_drift, r.energy_max_dev, r.momentum_error);
  // Issue #2: drift below 0.5% over 10^4 steps. Velocity Verlet with a force
  // that is the gradient of the discrete elastic energy has no secular drift.
  CHECK(r.energy_drift < 0.005);
  CHECK(r.energy_max_dev < 0.005);
  // The pair forces are antisymmetric, so momentum is conserved to round-off:
  // 10^4 steps x ~1e-16 relative per step.
  CHECK(r.momentum_error < 1e-12);
}
}  // namespace

TEST_CASE("free vibration conserves energy (0.5%) and momentum (round-off)",
          "[validation][conservation]") {
  check_conservation<iksph::presets::elastic_solid<2>>("plain SPH");
  check_conservation<corrected>("corrected SPH");
}
