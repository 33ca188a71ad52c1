// expect: Config::artificial_stress must model iksph::ArtificialStress
// Must not compile: an artificial stress without the reference spacing of W(dx).
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct artificial_stress_without_spacing {
  using scalar_type = double;
  static constexpr int dimension = 2;
  static constexpr bool enabled = true;
  using tensor_type = iksph::tensor_t<double, 2>;
  [[nodiscard]] tensor_type particle_term(const tensor_type& s, double) const { return s; }
  [[nodiscard]] double pair_factor(double w) const noexcept { return w; }
};
struct config : iksph::presets::elastic_solid<2> {
  using artificial_stress = artificial_stress_without_spacing;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
