// Maps a scene's [method] choices to one of the pre-built configurations of configurations.hpp.
#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "config.hpp"

#ifndef IKSPH_APP_ALL_CONFIGURATIONS
#define IKSPH_APP_ALL_CONFIGURATIONS 1
#endif

namespace iksph_app {
namespace {

/// The configurations this binary holds: all of the table, or only configuration 0 (the
/// defaults) with IKSPH_APP_ALL_CONFIGURATIONS=OFF.
constexpr std::size_t built_count = IKSPH_APP_ALL_CONFIGURATIONS ? configuration_count : 1;

#ifdef IKSPH_APP_CONFIGURATION_COUNT
static_assert(built_count == IKSPH_APP_CONFIGURATION_COUNT,
              "app/CMakeLists.txt generated another number of instance translation units than "
              "configurations.hpp holds: keep each axis on one using-declaration");
#endif

using run_function = run_outcome (*)(const scene_spec&, const run_options&);

/// run_scene<configuration<K>> for every built K (each instantiated in its own unit).
template <std::size_t... K>
constexpr std::array<run_function, sizeof...(K)> runs_of(std::index_sequence<K...>) {
  return {&run_scene<configuration<K>>...};
}
constexpr auto runs = runs_of(std::make_index_sequence<built_count>{});

}  // namespace

run_outcome dispatch(const scene_spec& s, const run_options& o) {
  const std::size_t k = configuration_index(s);
  if (k >= built_count)
    throw scene_error(s.file.string() +
                      ": field 'method': this iksph was built with "
                      "IKSPH_APP_ALL_CONFIGURATIONS=OFF and runs only kernel = \"" +
                      kernels::name(0) + "\", criterion = \"" + criteria::name(0) +
                      "\", pair_rule = \"" + pair_rules::name(0) +
                      "\"; allowed: that configuration (rebuild with "
                      "-DIKSPH_APP_ALL_CONFIGURATIONS=ON for the others)");
  return runs[k](s, o);
}

}  // namespace iksph_app
