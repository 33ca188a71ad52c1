// expect: Config::eos must model iksph::EquationOfState
// Must not compile: an equation of state that does not say whether it reads the energy.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct eos_without_uses_energy {
  using scalar_type = double;
  [[nodiscard]] double pressure(double rho, double) const noexcept { return rho - 1000; }
  [[nodiscard]] double reference_density() const noexcept { return 1000; }
  [[nodiscard]] double bulk_modulus() const noexcept { return 1e9; }
};
struct config : iksph::presets::elastic_solid<2> {
  using eos = eos_without_uses_energy;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
