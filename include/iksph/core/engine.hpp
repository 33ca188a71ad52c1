// The data of one SPH solid in time: particles, policies, pair terms, workspace, fracture tracking.
// core/passes.hpp computes on it; core/stepper.hpp is its public face.
#pragma once

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/pair_term.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/types.hpp"
#include "iksph/contact/concept.hpp"
#include "iksph/core/config.hpp"
#include "iksph/core/pair_sweeps.hpp"
#include "iksph/core/stepper_options.hpp"
#include "iksph/core/tracker.hpp"
#include "iksph/core/workspace.hpp"
#include "iksph/interaction/pair_rule.hpp"

namespace iksph {

/// The policy objects of a Config, by slot name (stepper<Config>::policies). Empty ("off")
/// policies take no space.
template <class Config>
struct policy_set {
  typename Config::kernel kernel;
  typename Config::eos eos;
  typename Config::stress_model stress;
  typename Config::integrator integrator = typename Config::integrator{};
  [[no_unique_address]] typename Config::viscosity viscosity = typename Config::viscosity{};
  [[no_unique_address]] typename Config::artificial_stress artificial_stress =
      typename Config::artificial_stress{};
  [[no_unique_address]] typename Config::correction correction = typename Config::correction{};
  [[no_unique_address]] typename Config::hourglass hourglass = typename Config::hourglass{};
  [[no_unique_address]] typename Config::fracture fracture = typename Config::fracture{};
  [[no_unique_address]] typename Config::pair_rule pair_rule = typename Config::pair_rule{};
  [[no_unique_address]] typename Config::fluid_loading fluid_loading =
      typename Config::fluid_loading{};
  [[no_unique_address]] typename Config::boundary boundary = typename Config::boundary{};
  [[no_unique_address]] typename Config::neighbour_search search =
      typename Config::neighbour_search{};
  /// Who becomes water (loading/discrimination.hpp; optional slot, the paper's flood).
  [[no_unique_address]] discrimination_t<Config> discrimination = discrimination_t<Config>{};
  /// What failed particles carry (contact/concept.hpp; optional slot, none: frozen ghosts).
  [[no_unique_address]] contact_t<Config> contact = contact_t<Config>{};
  /// The Config's own pair terms, in the order they are added (optional slot).
  [[no_unique_address]] pair_terms_t<Config> pair_terms = pair_terms_t<Config>{};
};

namespace detail {
template <class T>
auto keep_enabled(T&& t) {
  using term = std::remove_cvref_t<T>;
  if constexpr (term::enabled)
    return std::tuple<term>(std::forward<T>(t));
  else
    return std::tuple<>();
}
}  // namespace detail

/// The enabled pair terms of a Config, in the order of the momentum sum: artificial stress,
/// viscosity, hourglass control (each built from its slot), then Config::pair_terms. Copies of
/// the slot policies: changing `policy().viscosity` after the stepper is built has no effect.
template <class Config>
[[nodiscard]] auto make_pair_terms(const policy_set<Config>& pol) {
  using kernel = typename Config::kernel;
  return std::tuple_cat(
      detail::keep_enabled(artificial_stress_term<typename Config::artificial_stress, kernel>(
          pol.artificial_stress, pol.kernel)),
      detail::keep_enabled(viscosity_term<typename Config::viscosity>(pol.viscosity)),
      detail::keep_enabled(hourglass_term<typename Config::hourglass, kernel, Config::dimension>(
          pol.hourglass, pol.kernel)),
      std::apply([](const auto&... t) { return std::tuple_cat(detail::keep_enabled(t)...); },
                 pol.pair_terms));
}

/// Everything a stepper holds. Public members: the passes (core/passes.hpp) read and write them;
/// users reach them through stepper<Config>.
template <class Config>
struct engine {
  using config_type = Config;
  using scalar_type = typename Config::scalar_type;
  static constexpr int dimension = Config::dimension;
  using vector_type = vector_t<scalar_type, dimension>;
  using tensor_type = tensor_t<scalar_type, dimension>;
  using particles_type = particle_set<dimension, scalar_type>;
  using policies = policy_set<Config>;
  using options_type = stepper_options<scalar_type, dimension>;
  using terms_type = decltype(make_pair_terms<Config>(std::declval<const policies&>()));
  using momentum_type = momentum_form_t<Config>;
  using pair_rule_type = typename Config::pair_rule;
  using tracker_type = detail::fracture_tracker<scalar_type, dimension>;
  using contact_type = contact_t<Config>;
  using pair_scalar = float;  // the kernel-gradient cache's precision (core/pair_sweeps.hpp)

  /// The engine's five compile-time switches; every other feature is a policy of its own.
  /// Particle states (intact, damaged, water) are read only with fracture or water loading.
  static constexpr bool has_states = Config::fracture::enabled || Config::fluid_loading::enabled;
  static constexpr bool has_energy = Config::eos::uses_energy;
  static constexpr bool has_correction = Config::correction::enabled;
  /// Failed particles carry a contact law and move (contact/concept.hpp) instead of being frozen
  /// ghosts of the failed-neighbour rule.
  static constexpr bool has_contact = has_states && contact_type::enabled;
  /// A per-particle B: the gradient correction, or C_i of moving ghosts.
  static constexpr bool has_b = has_correction || (has_states && pair_rule_type::extrapolates);
  /// The rule may ask for the water ghosts' pressure moment Q_i in the stored stress (at run
  /// time: `pol.pair_rule.balances_pressure()`; interaction/pair_rule.hpp, `balanced_ghost_force`).
  static constexpr bool can_balance_pressure =
      has_states && pair_rule_type::extrapolates && BalancesPressure<pair_rule_type>;
  /// Pair terms heat the particles (read only when the EOS uses energy).
  static constexpr bool has_heat = has_energy && std::tuple_size_v<terms_type> > 0;

  engine(particles_type particles, policies pol, options_type opt)
      : ps(std::move(particles)),
        pol(std::move(pol)),
        opt(opt),
        terms(make_pair_terms(this->pol)) {}

  particles_type ps;
  policies pol;
  options_type opt;
  terms_type terms;
  neighbour_list nl;
  workspace<scalar_type, dimension> ws;
  detail::pair_cache<pair_scalar> cache;  // kernel gradients per pair, clean rows
  tracker_type tracker;                   // fracture events and shielding (empty when unused)
  scalar_type t = 0, c = 0, h = 0, spacing = 0, support2 = 0, skin_half2 = 0;
  std::size_t step = 0, rebuilds = 0;
  /// Contact: closed failed particles whose trial opens them this step; for each open one its
  /// two face partners (-1: none), their separation along the crack normal at opening (m) and
  /// whether they have since separated by the stepper's widening margin.
  std::vector<std::uint8_t> opening, widened;
  std::vector<std::int64_t> partner_plus, partner_minus;
  std::vector<scalar_type> separation;
  /// Volume-controlled loading (core/network_volume.hpp): the wall of the set-up cavity (a
  /// well), the cavity's centre and the wall's mean distance from it at set-up, m.
  std::vector<index_type> cavity_wall;
  vector_type cavity_centre = vector_type::Zero();
  scalar_type cavity_radius0 = 0;

  /// Calls f(term) for every enabled pair term, in order.
  template <class F>
  void for_each_term(F&& f) {
    std::apply([&](auto&... term) { (f(term), ...); }, terms);
  }
  template <class F>
  void for_each_term(F&& f) const {
    std::apply([&](const auto&... term) { (f(term), ...); }, terms);
  }

  [[nodiscard]] bool intact(std::size_t i) const {
    return ps.state[i] == static_cast<std::uint8_t>(particle_state::intact);
  }
  /// Particle i is frozen: failed, and open when there is a contact model (xi_i = 0: no kernel
  /// gradient, no motion; a ghost in its neighbours' rows).
  [[nodiscard]] bool frozen(std::size_t i) const {
    if constexpr (has_contact)
      return !intact(i) && pol.contact.is_open(i);
    else
      return !intact(i);
  }
  /// The row of i is clean (every neighbour intact, no pair cut); always true without states.
  [[nodiscard]] bool clean(std::size_t i) const {
    if constexpr (has_states) return cache.clean[i] != 0;
    return true;
  }
};

}  // namespace iksph
