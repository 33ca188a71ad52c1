// expect: Config::neighbour_search must model iksph::NeighbourSearch
// Must not compile: a neighbour search without build().
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct search_without_build {
  static constexpr const char* name = "search_without_build";
};
struct config : iksph::presets::elastic_solid<2> {
  using neighbour_search = search_without_build;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
