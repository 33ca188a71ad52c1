// expect: Config::discrimination must model iksph::Discrimination
// Must not compile: a discrimination model (who becomes water) without the `enabled` flag.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

namespace {
struct no_flag {
  template <class View, class Wet>
  void flood(const View&, Wet&&) const {}
};
struct config : iksph::presets::two_phase_iksph<2> {
  using discrimination = no_flag;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
