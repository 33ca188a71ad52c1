// expect: Config::fracture must model iksph::FractureCriterion
// Must not compile: a fracture criterion whose evaluate() does not return a failure_mode.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

namespace {
struct criterion_returning_bool {
  using scalar_type = double;
  static constexpr bool enabled = true;
  [[nodiscard]] bool evaluate(double s1, double, double) const noexcept { return s1 > 1e6; }
};
struct config : iksph::presets::two_phase_iksph<2> {
  using fracture = criterion_returning_bool;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
