// expect: success
// Control case: the all-off preset with one slot overridden by a valid model compiles with the
// same harness (class and the step / construction code paths instantiated), so the failures of
// the other cases come from their wrong slot alone.
#include <cstddef>
#include <utility>

#include "iksph/core/stepper.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct config : iksph::presets::elastic_solid<2> {
  using correction = iksph::randles_libersky<2>;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }

double iksph_failtest_step(iksph::particle_set<2> ps, iksph::stepper<config>::policies pol) {
  iksph::stepper<config> s(std::move(ps), std::move(pol));
  return s.step();
}
