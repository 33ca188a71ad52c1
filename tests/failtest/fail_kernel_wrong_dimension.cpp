// expect: Config::kernel must have the Config's dimension
// Must not compile: a 3D kernel in a 2D configuration.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/kernel/wendland_c2.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct config : iksph::presets::elastic_solid<2> {
  using kernel = iksph::wendland_c2<3>;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
