// expect: Config::pair_rule (the failed-neighbour slot) must model iksph::FailedNeighbourRule
// Must not compile: a failed-neighbour rule of iksph 0.1 (flags only): it does not say what
// force a failed neighbour exerts (ghost_force) nor whether it loads across cut pairs.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

namespace {
struct flags_only_rule {
  using scalar_type = double;
  static constexpr bool failed_in_velocity_gradient = true;
  static constexpr bool extrapolates = false;
  static constexpr bool shields = false;
  [[nodiscard]] double shield_radius(double) const noexcept { return 0; }
};
struct config : iksph::presets::two_phase_iksph<2> {
  using pair_rule = flags_only_rule;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
