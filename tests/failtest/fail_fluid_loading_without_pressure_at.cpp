// expect: Config::fluid_loading must model iksph::FluidLoading
// Must not compile: a fluid-loading model of iksph 0.1 (pressure(n, t) only): it has no update()
// and does not give the pressure of one water particle (pressure_at).
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

namespace {
struct schedule_only {
  using scalar_type = double;
  static constexpr bool enabled = true;
  [[nodiscard]] double pressure(std::size_t n, double) const noexcept { return 100.0 * n; }
};
struct config : iksph::presets::two_phase_iksph<2> {
  using fluid_loading = schedule_only;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
