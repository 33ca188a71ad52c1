// expect: Config::momentum must model iksph::MomentumForm
// Must not compile: a momentum form without the `difference` flag.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct momentum_without_flag {};
struct config : iksph::presets::elastic_solid<2> {
  using momentum = momentum_without_flag;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
