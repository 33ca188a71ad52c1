// expect: Config::stress_model must model iksph::StressModel
// Must not compile: a stress model whose rate returns a bare tensor (no out-of-plane part).
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct stress_model_wrong_rate {
  using scalar_type = double;
  static constexpr int dimension = 2;
  using tensor_type = iksph::tensor_t<double, 2>;
  [[nodiscard]] tensor_type rate(const tensor_type& l, const tensor_type&, double) const {
    return l;
  }
  [[nodiscard]] double shear_modulus() const noexcept { return 1e9; }
};
struct config : iksph::presets::elastic_solid<2> {
  using stress_model = stress_model_wrong_rate;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
