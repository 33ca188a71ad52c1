// expect: Config::viscosity must model iksph::ArtificialViscosity
// Must not compile: an artificial viscosity without the `enabled` flag.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct viscosity_without_enabled {
  using scalar_type = double;
  [[nodiscard]] double pi(double, double, double, double, double) const noexcept { return 0; }
};
struct config : iksph::presets::elastic_solid<2> {
  using viscosity = viscosity_without_enabled;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
