// expect: Config::integrator must model iksph::TimeIntegrator
// Must not compile: a time integrator without the damping() rate.
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct integrator_without_damping {
  using scalar_type = double;
  [[nodiscard]] double cfl() const noexcept { return 0.25; }
  template <class Ops>
  void advance(Ops& s, double dt) const {
    s.kick(dt);
  }
};
struct config : iksph::presets::elastic_solid<2> {
  using integrator = integrator_without_damping;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
