// The app's compiled configurations, listed once. Each axis (kernels, criteria, pair_rules) is a
// list of entries; an entry carries its scene name (the string of [method] kernel / criterion /
// pair_rule), its policy type and, for criteria and pair rules, how the policy is built from the
// scene (`make`; a kernel is built from h, as every iksph kernel is). The configurations are the
// product of the axes. Generated from this table:
//   - the scene's allowed values, its error messages and to_string (scene.cpp);
//   - the dispatch from a scene to its configuration (dispatch.cpp);
//   - one explicit-instantiation translation unit per configuration (app/CMakeLists.txt counts
//     the entries of the three axis lists below: keep each list on one using-declaration).
// The first entry of each axis is the scene's default, and configuration 0 (all three defaults)
// is the only one built with IKSPH_APP_ALL_CONFIGURATIONS=OFF.
//
// Adding a criterion (or a kernel, a pair rule): include its header here and add its entry to
// the axis; nothing else (app/README.md).
#pragma once

#include <array>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <tuple>

#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/fracture/regularised.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/kernel/cubic_spline.hpp"
#include "iksph/kernel/wendland_c2.hpp"

#include "criterion.hpp"
#include "scene.hpp"

namespace iksph_app {

/// True when `names` is not empty and its names are distinct, non-empty whole string literals
/// (to_string hands out names[i].data()).
template <std::size_t N>
constexpr bool usable_names(const std::array<std::string_view, N>& names) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i].empty() || names[i].data()[names[i].size()] != '\0') return false;
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j]) return false;
  }
  return N > 0;
}

/// One axis of the table: its entries (each with `name` and `type`); the first is the default.
template <class... Entries>
struct axis {
  static constexpr std::size_t size = sizeof...(Entries);
  static constexpr std::array<std::string_view, size> names{Entries::name...};
  static_assert(usable_names(names), "an axis needs at least one entry, with distinct names");
  /// The I-th entry.
  template <std::size_t I>
  using entry = std::tuple_element_t<I, std::tuple<Entries...>>;

  /// The name of entry i, null-terminated.
  [[nodiscard]] static const char* name(std::size_t i) { return names.at(i).data(); }
};

namespace table {

// --- Kernels: [method] kernel; built from h = domain.smoothing * dx ---------------------------
struct cubic_spline {
  static constexpr std::string_view name = "cubic_spline";
  using type = iksph::cubic_spline<2>;
};
struct wendland_c2 {
  static constexpr std::string_view name = "wendland_c2";
  using type = iksph::wendland_c2<2>;
};

// --- Fracture criteria: [method] criterion ------------------------------------------------------
// Each wrapped in app_criterion<> (criterion.hpp): [method] criterion_length = l_c
// (fracture/regularised.hpp) and criterion_at (fracture/surface_extrapolated.hpp); l_c = 0 at the
// particle is the local criterion, exactly (the paper's results unchanged).
struct mohr_coulomb {
  static constexpr std::string_view name = "mohr_coulomb";
  using type = app_criterion<iksph::mohr_coulomb<>>;
  static type make(const scene_spec& s) {
    return type(iksph::mohr_coulomb<>(s.cohesion, s.friction_angle_deg * std::numbers::pi / 180,
                                      s.tensile_strength),
                s.criterion_length, s.criterion_at_wall);
  }
};
struct rankine {
  static constexpr std::string_view name = "rankine";
  using type = app_criterion<iksph::rankine<>>;
  static type make(const scene_spec& s) {
    return type(iksph::rankine<>(s.tensile_strength), s.criterion_length, s.criterion_at_wall);
  }
};

// --- Pair rules: [method] pair_rule -------------------------------------------------------------
struct paper {
  static constexpr std::string_view name = "paper";
  using type = iksph::paper_pair_rule<>;
  static type make(const scene_spec&) { return type{}; }
};
struct shielded {
  static constexpr std::string_view name = "shielded";
  using type = iksph::shielded_pair_rule<>;
  static type make(const scene_spec& s) { return type(s.shield_radius); }
};
struct moving {
  static constexpr std::string_view name = "moving";
  using type = iksph::extrapolated_pair_rule<double, true>;
  static type make(const scene_spec& s) { return type(s.shield_radius); }
};

}  // namespace table

// The axes (app/CMakeLists.txt reads these three lines to count the configurations).
using kernels = axis<table::cubic_spline, table::wendland_c2>;
using criteria = axis<table::mohr_coulomb, table::rankine>;
using pair_rules = axis<table::paper, table::shielded, table::moving>;

// --- The configurations: kernels x criteria x pair_rules -----------------------------------------

template <class KernelEntry, class CriterionEntry, class PairRuleEntry>
struct app_config;  // config.hpp

/// How many configurations the table holds.
inline constexpr std::size_t configuration_count =
    kernels::size * criteria::size * pair_rules::size;

/// Configuration K (0 <= K < configuration_count; the pair rule varies fastest, then the
/// criterion, then the kernel): app_config of one entry of each axis.
template <std::size_t K>
using configuration = app_config<kernels::entry<K / (criteria::size * pair_rules::size)>,
                                 criteria::entry<K / pair_rules::size % criteria::size>,
                                 pair_rules::entry<K % pair_rules::size>>;

/// The index of the scene's [method] choices (kernel, criterion, pair_rule) in the product.
inline std::size_t configuration_index(const scene_spec& s) {
  const auto k = static_cast<std::size_t>(s.kernel), c = static_cast<std::size_t>(s.criterion),
             r = static_cast<std::size_t>(s.pair_rule);
  if (k >= kernels::size || c >= criteria::size || r >= pair_rules::size)
    throw std::out_of_range("iksph_app::configuration_index: a choice outside the table");
  return (k * criteria::size + c) * pair_rules::size + r;
}

}  // namespace iksph_app
