// expect: Config::hourglass must model iksph::HourglassControl
// Must not compile: an hourglass control without stiffness(E).
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct hourglass_without_stiffness {
  using scalar_type = double;
  static constexpr bool enabled = true;
};
struct config : iksph::presets::elastic_solid<2> {
  using hourglass = hourglass_without_stiffness;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
