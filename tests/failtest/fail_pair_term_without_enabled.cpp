// expect: Config::pair_terms must be a std::tuple of types modelling iksph::PairTerm
// Must not compile: a user pair term without the `enabled` flag.
#include <cstddef>
#include <tuple>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct term_without_enabled {
  template <class Pair, class Vector>
  void force(const Pair&, Vector&, double&) const {}
};
struct config : iksph::presets::elastic_solid<2> {
  using pair_terms = std::tuple<term_without_enabled>;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
