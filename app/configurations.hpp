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
//
// The pair-rule axis also carries the contact model ([method] contact): each of its entries is
// one (pair_rule, contact) pair the app is built with, named by `name` (the pair rule) and
// `contact` (contact_choice; none when the entry has no `contact`). Which pairs exist is decided
// here only: the scene maps its pair_rule and contact to the entry with both (interaction_of),
// and refuses a pair that has no entry. A contact entry gives `contact_type` and
// `make_contact`; the others are the paper's frozen ghosts (iksph::no_contact, the same type as
// a Config without a contact slot: bit-identical results).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "iksph/contact/concept.hpp"
#include "iksph/contact/coulomb.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/fracture/regularised.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/kernel/cubic_spline.hpp"
#include "iksph/kernel/wendland_c2.hpp"

#include "criterion.hpp"
#include "scene.hpp"

namespace iksph_app {

/// The contact model of an entry of the pair-rule axis: its `contact`, else none.
template <class Entry>
constexpr contact_choice contact_of_entry() {
  if constexpr (requires { Entry::contact; })
    return Entry::contact;
  else
    return contact_choice::none;
}

/// True when `names` is not empty, its names are non-empty whole string literals and no two
/// entries share both name and contact (entries of one name differ in their contact model).
template <std::size_t N>
constexpr bool usable_entries(const std::array<std::string_view, N>& names,
                              const std::array<contact_choice, N>& contacts) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i].empty() || names[i].data()[names[i].size()] != '\0') return false;
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j] && contacts[i] == contacts[j]) return false;
  }
  return N > 0;
}

/// One axis of the table: its entries (each with `name` and `type`, in the pair-rule axis also
/// `contact`); the first is the default.
template <class... Entries>
struct axis {
  static constexpr std::size_t size = sizeof...(Entries);
  static constexpr std::array<std::string_view, size> names{Entries::name...};
  static constexpr std::array<contact_choice, size> contacts{contact_of_entry<Entries>()...};
  static_assert(usable_entries(names, contacts),
                "an axis needs at least one entry, with distinct names (or, for one name, "
                "distinct contact models)");
  /// The I-th entry.
  template <std::size_t I>
  using entry = std::tuple_element_t<I, std::tuple<Entries...>>;

  /// The name of entry i, null-terminated.
  [[nodiscard]] static const char* name(std::size_t i) { return names.at(i).data(); }
  /// The contact model of entry i.
  [[nodiscard]] static contact_choice contact(std::size_t i) { return contacts.at(i); }
  /// The distinct names, in table order (the scene's allowed values).
  [[nodiscard]] static std::vector<std::string> distinct_names() {
    std::vector<std::string> out;
    for (const auto n : names)
      if (std::find(out.begin(), out.end(), n) == out.end()) out.emplace_back(n);
    return out;
  }
  /// The entry of name `n` and contact `c`, if the table has it.
  [[nodiscard]] static std::optional<std::size_t> find(std::string_view n, contact_choice c) {
    for (std::size_t i = 0; i < size; ++i)
      if (names[i] == n && contacts[i] == c) return i;
    return std::nullopt;
  }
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

// --- Pair rules and contact: [method] pair_rule, contact ----------------------------------------
/// [method] water_force of the moving-ghost entries.
inline iksph::water_force water_force_of(const scene_spec& s) {
  return s.balanced_water_force ? iksph::water_force::balanced : iksph::water_force::legacy;
}

// An entry without `contact` has none (contact_type no_contact: failed particles are frozen
// ghosts, the paper). With contact no neighbour is a ghost and a shielding rule would cut the
// pairs the contact loads (check_config refuses it): only "paper" has a contact entry for now.
struct paper {
  static constexpr std::string_view name = "paper";
  using type = iksph::paper_pair_rule<>;
  using contact_type = iksph::no_contact<2>;
  static type make(const scene_spec&) { return type{}; }
};
struct shielded {
  static constexpr std::string_view name = "shielded";
  using type = iksph::shielded_pair_rule<>;
  using contact_type = iksph::no_contact<2>;
  static type make(const scene_spec& s) { return type(s.shield_radius); }
};
struct moving {
  static constexpr std::string_view name = "moving";
  using type = iksph::extrapolated_pair_rule<double, true>;
  using contact_type = iksph::no_contact<2>;
  static type make(const scene_spec& s) { return type(s.shield_radius, water_force_of(s)); }
};
/// pair_rule = "moving" with contact = "coulomb" (presets::hydrofrac's pair): closed failed
/// particles move and carry Coulomb contact, open ones are the moving-ghost rule's ghosts
/// (contact/coulomb.hpp, docs/contact.md).
struct moving_coulomb {
  static constexpr std::string_view name = "moving";
  static constexpr contact_choice contact = contact_choice::coulomb;
  using type = iksph::extrapolated_pair_rule<double, true>;
  using contact_type = iksph::coulomb_contact<2>;
  static type make(const scene_spec& s) { return type(s.shield_radius, water_force_of(s)); }
  static contact_type make_contact(const scene_spec& s) {
    contact_type c(s.residual_friction_angle_deg);
    if (s.tip_toughness > 0)
      c.set_tip_toughness(s.tip_toughness, s.young / (1 - s.poisson * s.poisson));
    return c;
  }
};

}  // namespace table

// The axes (app/CMakeLists.txt reads these three lines to count the configurations).
using kernels = axis<table::cubic_spline, table::wendland_c2>;
using criteria = axis<table::mohr_coulomb, table::rankine>;
using pair_rules = axis<table::paper, table::shielded, table::moving, table::moving_coulomb>;

/// The scene's contact names ([method] contact), indexed by contact_choice.
inline constexpr std::array<const char*, 2> contact_names{"none", "coulomb"};

/// The entry of the pair-rule axis for [method] pair_rule = `rule` and contact = `c`; empty when
/// the app is not built with that pair (the scene's error lists the pairs it has).
inline std::optional<pair_rule_choice> interaction_of(std::string_view rule, contact_choice c) {
  const auto k = pair_rules::find(rule, c);
  return k ? std::optional<pair_rule_choice>(pair_rule_choice(*k)) : std::nullopt;
}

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
