// expect: Config::boundary must model iksph::Boundary
// Must not compile: a boundary policy without apply().
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct boundary_without_apply {
  static constexpr bool enabled = true;
};
struct config : iksph::presets::elastic_solid<2> {
  using boundary = boundary_without_apply;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
