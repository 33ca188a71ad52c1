// expect: Config::kernel must model iksph::Kernel
// Must not compile: a kernel without gradient_over_r in the kernel slot.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct kernel_without_gradient {
  using scalar_type = double;
  static constexpr int dimension = 2;
  static constexpr double support_factor = 2;
  [[nodiscard]] double h() const noexcept { return 1; }
  [[nodiscard]] double support() const noexcept { return 2; }
  [[nodiscard]] double value(double) const noexcept { return 0; }
};
struct config : iksph::presets::elastic_solid<2> {
  using kernel = kernel_without_gradient;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
