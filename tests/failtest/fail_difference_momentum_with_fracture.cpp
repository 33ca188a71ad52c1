// expect: difference_momentum is supported only without fracture and fluid loading
// Must not compile: the difference momentum sum with the 2P-IKSPH fracture and water slots (the
// ghost-force rules are written for the symmetric sum).
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/momentum/forms.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

namespace {
struct config : iksph::presets::two_phase_iksph<2> {
  using momentum = iksph::difference_momentum;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
