// Maps a scene's [method] choices to one of the pre-built configurations of configurations.hpp.
#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "config.hpp"

namespace iksph_app {
namespace {

/// The configurations this binary holds: the first IKSPH_APP_CONFIGURATION_COUNT of the table
/// (app/CMakeLists.txt: all of them; 1, the defaults, with IKSPH_APP_ALL_CONFIGURATIONS=OFF; or
/// the number IKSPH_APP_CONFIGURATIONS asks for).
#ifdef IKSPH_APP_CONFIGURATION_COUNT
constexpr std::size_t built_count = IKSPH_APP_CONFIGURATION_COUNT;
#else
constexpr std::size_t built_count = configuration_count;
#endif
static_assert(built_count >= 1 && built_count <= configuration_count,
              "the app holds between 1 and all the configurations of configurations.hpp");
#ifdef IKSPH_APP_TABLE_COUNT
static_assert(IKSPH_APP_TABLE_COUNT == configuration_count,
              "app/CMakeLists.txt read another number of configurations than configurations.hpp "
              "holds: keep each axis on one using-declaration");
#endif

/// "kernel = ..., criterion = ..., pair_rule = ..." of configuration k (configurations.hpp).
std::string describe(std::size_t k) {
  return std::string("kernel = \"") + kernels::name(k / (criteria::size * pair_rules::size)) +
         "\", criterion = \"" + criteria::name(k / pair_rules::size % criteria::size) +
         "\", pair_rule = \"" + pair_rules::name(k % pair_rules::size) + "\"" +
         (pair_rules::contact(k % pair_rules::size) == contact_choice::none
              ? ""
              : std::string(", contact = \"") +
                    contact_names[std::size_t(pair_rules::contact(k % pair_rules::size))] + "\"");
}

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
  if (k >= built_count) {
    std::string allowed;
    for (std::size_t j = 0; j < built_count; ++j) allowed += (j ? "; " : "") + describe(j);
    throw scene_error(s.file.string() + ": field 'method': this iksph was built with " +
                      std::to_string(built_count) + " of the " +
                      std::to_string(configuration_count) +
                      " configurations (IKSPH_APP_CONFIGURATIONS, IKSPH_APP_ALL_CONFIGURATIONS); "
                      "allowed: " +
                      allowed +
                      " (rebuild with -DIKSPH_APP_ALL_CONFIGURATIONS=ON "
                      "-DIKSPH_APP_CONFIGURATIONS= for the others)");
  }
  return runs[k](s, o);
}

}  // namespace iksph_app
