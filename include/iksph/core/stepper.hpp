// The generic SPH stepper for solids: continuity, momentum, energy and motion (paper Eq. 1).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "iksph/base/diagnostics.hpp"
#include "iksph/base/hooks.hpp"
#include "iksph/base/openmp.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/contact_pass.hpp"
#include "iksph/core/engine.hpp"
#include "iksph/core/network_volume.hpp"
#include "iksph/core/passes.hpp"
#include "iksph/core/tip_pass.hpp"

namespace iksph {

/// One SPH solid advanced in time with the policies of `Config`.
///
/// Equations (tension-positive stress sigma = -p I + tau, Sect. 2 of the paper):
/// - velocity gradient  L_i = sum_j V_j (v_j - v_i) (x) B_i grad_i W_ij  (B = I
///   without correction);
/// - continuity   drho_i/dt = -rho_i tr L_i;
/// - momentum     dv_i/dt = sum_j m_j (sigma_i B_i/rho_i^2 + sigma_j B_j/rho_j^2
///                         + pair terms) grad_i W_ij + g;
///   the stress part is the momentum form's (momentum/forms.hpp: the symmetric sum above, or the
///   difference sum), the pair terms are the viscosity -Pi_ij I, the artificial stress
///   f_ij^n (R_i + R_j), hourglass control and the Config's own (base/pair_term.hpp); failed
///   neighbours and cut pairs enter through the failed-neighbour rule (interaction/pair_rule.hpp);
/// - energy       de_i/dt = sigma_i : D_i / rho_i + heating of the pair terms (only
///                when the EOS reads energy);
/// - deviatoric stress by the stress model, pressure by the EOS, motion dx_i/dt = v_i.
/// The continuity and energy forms differ from the paper's pair sums only by
/// rho_i/rho_j = 1 + O(strain); docs/theory.md maps each equation to code, docs/architecture.md
/// shows the data flow of one step.
///
/// Every pair loop is a gather over the particles i it writes, so results are
/// bit-identical for any thread count.
template <class Config>
class stepper {
  static_assert(check_config<Config>());
  using engine_type = engine<Config>;

 public:
  using config_type = Config;
  using scalar_type = typename Config::scalar_type;
  static constexpr int dimension = Config::dimension;
  using particles_type = typename engine_type::particles_type;
  using vector_type = vector_t<scalar_type, dimension>;
  using tensor_type = tensor_t<scalar_type, dimension>;
  using kernel_type = typename Config::kernel;
  using eos_type = typename Config::eos;
  using stress_model_type = typename Config::stress_model;
  using fracture_type = typename Config::fracture;
  using pair_rule_type = typename Config::pair_rule;
  using fluid_loading_type = typename Config::fluid_loading;
  using event_type = fracture_event<scalar_type, dimension>;
  using search_type = typename Config::neighbour_search;
  using integrator_type = typename Config::integrator;
  using boundary_type = typename Config::boundary;
  using options_type = stepper_options<scalar_type, dimension>;
  using momentum_type = momentum_form_t<Config>;
  /// The policy objects, by slot name (core/engine.hpp). Empty ("off") policies take no space.
  using policies = typename engine_type::policies;
  /// The enabled pair terms, in the order of the momentum sum (core/engine.hpp).
  using terms_type = typename engine_type::terms_type;

  /// Takes the particles (validated) and the policies; computes the initial neighbour lists,
  /// stresses and forces. Throws std::invalid_argument on inconsistent input, naming the field.
  stepper(particles_type particles, policies pol, options_type opt = {})
      : e_(std::move(particles), std::move(pol), opt) {
    auto& e = e_;
    e.ps.validate();
    e.opt.validate();
    // Every policy's optional validate() (base/hooks.hpp); the pair-term slots through their
    // terms, which validate the model they were built from.
    std::apply([](const auto&... p) { (validate_policy(p), ...); },
               std::tie(e.pol.kernel, e.pol.eos, e.pol.stress, e.pol.integrator, e.pol.correction,
                        e.pol.fracture, e.pol.pair_rule, e.pol.fluid_loading, e.pol.boundary,
                        e.pol.search, e.pol.discrimination, e.pol.contact));
    e.for_each_term([](const auto& term) { validate_policy(term); });
    if (!boundary_type::enabled && e.ps.boundary_count() != 0)
      throw std::invalid_argument(
          "stepper: the particle set has boundary particles but Config::boundary is no_boundary");
    const std::size_t n = e.ps.size(), nr = e.ps.n_real;
    e.ws.a.assign(nr, vector_type::Zero());
    e.ws.l.assign(nr, tensor_type::Zero());
    e.ws.s.assign(n, tensor_type::Zero());
    e.ws.vol.assign(n, scalar_type(0));
    if constexpr (engine_type::has_b) e.ws.b.assign(nr, tensor_type::Identity());
    if constexpr (engine_type::has_heat) e.ws.heat.assign(nr, scalar_type(0));
    const scalar_type k = e.pol.eos.bulk_modulus(), g = e.pol.stress.shear_modulus();
    e.c = std::sqrt((k + scalar_type(4) / 3 * g) / e.pol.eos.reference_density());
    e.h = e.pol.kernel.h();
    e.support2 = e.pol.kernel.support() * e.pol.kernel.support();
    const term_setup<kernel_type, scalar_type> setup{e.pol.kernel, e.h, e.c, k, g, n, nr};
    e.for_each_term([&](auto& term) { term.setup(setup); });
    e.spacing = std::pow(e.ps.mass[0] / e.pol.eos.reference_density(), scalar_type(1) / dimension);
    e.pol.fluid_loading.update(0, e.t);
    if (e.opt.discrimination_factor * e.spacing > e.pol.kernel.support() + e.opt.skin_factor * e.h)
      throw std::invalid_argument(
          "stepper: 'discrimination_factor' times the spacing must not exceed the neighbour-list "
          "radius (kernel support + skin)");
    apply_boundary();
    rebuild_neighbours();
    if constexpr (momentum_type::difference) require_full_support();
    if constexpr (engine_type::has_contact) {
      e.pol.contact.setup(nr);
      e.tracker.keep_failed(true);
      for (std::size_t i = 0; i < nr; ++i)
        if (!e.intact(i) && !e.pol.contact.has_plane(i))
          throw std::invalid_argument(
              "stepper: particle " + std::to_string(i) +
              " is failed at set-up but Config::contact has no plane for it (a crack: "
              "set_crack_plane; a well's water: set_cavity; contact/coulomb.hpp)");
      // Set-up failed particles: open (a ghost, cleared below) or closed (the contact law).
      e.opening.assign(nr, 0);
      e.partner_plus.assign(nr, -1), e.partner_minus.assign(nr, -1);
      e.separation.assign(nr, 0);
      e.widened.assign(nr, 0);
      for (std::size_t i = 0; i < nr; ++i)
        if (!e.intact(i) && !detail::contact_opens(e, i)) detail::contact_return(e, i);
      for (std::size_t i = 0; i < nr; ++i)  // after: partners are the closed or intact ones
        if (!e.intact(i) && detail::contact_opens(e, i)) e.pol.contact.set_open(i, true);
      for (std::size_t i = 0; i < nr; ++i)
        if (e.frozen(i)) detail::contact_find_partners(e, i);
    }
    if constexpr (NetworkFluidLoading<fluid_loading_type>) {
      static_assert(engine_type::has_contact,
                    "stepper: a volume-controlled fluid loading (NetworkFluidLoading, "
                    "loading/volume_control.hpp) needs Config::contact: the cracks' apertures are "
                    "the separations of the contact model's face partners");
      if (measures_network(e.pol.fluid_loading)) {
        detail::network_setup(e);
        update_fluid(0);
      }
    }
    if constexpr (engine_type::has_states) {
      for (std::size_t i = 0; i < nr; ++i)
        if (e.frozen(i)) engine_type::tracker_type::clear_failed(e.ps, i);
      e.tracker.flood(e.ps, e.nl, e.pol.discrimination, flood_radius(), {}, 0, e.t,
                      water_pressure(), true);
      states_changed();
    }
    if constexpr (engine_type::has_b) detail::velocity_gradient_pass(e);
    refresh_derived();
    compute_forces();
  }

  /// Advances one step with the CFL (or fixed) time step; returns dt in s.
  scalar_type step() {
    const scalar_type dt = next_dt();
    e_.pol.integrator.advance(*this, dt);
    ++e_.step;
    return dt;
  }

  /// Advances `n` steps.
  void run(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) step();
  }

  /// The time step the next `step()` takes: the fixed one, or
  /// min(C h / (c_p + max|v|), C sqrt(h / max|a|)), s.
  [[nodiscard]] scalar_type next_dt() const {
    if (e_.opt.fixed_dt > 0) return e_.opt.fixed_dt;
    scalar_type v2 = 0, a2 = 0;  // maxima: exact in any order, so any thread count
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(e_.ps.n_real);
    IKSPH_OMP(parallel for schedule(static) reduction(max : v2, a2))
    for (std::ptrdiff_t i = 0; i < nr; ++i) {
      v2 = std::max(v2, e_.ps.v[i].squaredNorm());
      a2 = std::max(a2, e_.ws.a[i].squaredNorm());
    }
    const scalar_type cfl = e_.pol.integrator.cfl();
    scalar_type dt = cfl * e_.h / (e_.c + std::sqrt(v2));
    if (a2 > 0) dt = std::min(dt, cfl * std::sqrt(e_.h / std::sqrt(a2)));
    return dt;
  }

  /// v += dt (a - gamma v) for real particles; constraints and boundary re-applied.
  void kick(scalar_type dt) {
    const scalar_type gamma = e_.pol.integrator.damping();
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(e_.ps.n_real);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < nr; ++i) {
      vector_type& v = e_.ps.v[i];
      v += dt * (e_.ws.a[i] - gamma * v);
      if (const std::uint8_t f = e_.ps.fixed[i])
        for (int d = 0; d < dimension; ++d)
          if (f & (1u << d)) v[d] = 0;
    }
    apply_boundary();
  }

  /// x += dt v (all particles); advances the time and the fluid loading; refreshes boundary
  /// particles and, when a particle moved more than half the skin, the neighbour lists.
  void drift(scalar_type dt) {
    auto& e = e_;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(e.ps.size());
    scalar_type moved2 = 0;  // largest squared displacement since the last list build
    IKSPH_OMP(parallel for schedule(static) reduction(max : moved2))
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      e.ps.x[i] += dt * e.ps.v[i];
      moved2 = std::max(moved2, (e.ps.x[i] - e.ws.x_build[i]).squaredNorm());
    }
    e.cache.valid = false;
    e.t += dt;
    update_fluid(e.step + 1);
    apply_boundary();
    if (moved2 > e.skin_half2) {
      rebuild_neighbours();
      states_changed();
    }
  }

  /// Velocity-gradient pass, then density, stress and energy advanced by dt; failures checked.
  void update_material(scalar_type dt) {
    auto& e = e_;
    detail::velocity_gradient_pass(e);
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(e.ps.n_real);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < nr; ++i) {
      if constexpr (engine_type::has_states)
        if (e.frozen(static_cast<std::size_t>(i))) continue;
      advance_particle(static_cast<std::size_t>(i), dt);
    }
    bool changed = false;
    if constexpr (engine_type::has_contact) {
      changed = detail::contact_transitions(e);
      // Weak planes first (they fail at lower stress than the rock), then the rock.
      changed |= e.tracker.check_planes(
          e.ps, e.nl, e.pol.contact, e.pol.discrimination, flood_radius(), e.step + 1, e.t,
          water_pressure(),
          [&e](index_type j) { return e.pol.fluid_loading.pressure_at(j, e.ps.x[j]); });
      if (!e.tracker.fresh().empty()) detail::contact_failed(e);
      if constexpr (detail::has_tip_toughness<typename engine_type::contact_type>)
        changed |= detail::tip_pass(e, flood_radius(), water_pressure());
    }
    if constexpr (fracture_type::enabled) {
      if (e.tracker.check_failures(e.ps, e.nl, e.pol.fracture, e.pol.discrimination, flood_radius(),
                                   e.step + 1, e.t, water_pressure(), e.pol.kernel.support(),
                                   e.spacing)) {
        changed = true;
        if constexpr (engine_type::has_contact) detail::contact_failed(e);
      }
    }
    if (changed) states_changed();
    refresh_derived();
  }

  /// Momentum pass: a_i = dv_i/dt at the current positions, velocities, stresses.
  void compute_forces() {
    auto& e = e_;
    if (!e.cache.valid)
      e.cache.refresh_gradients(std::span<const vector_type>(e.ps.x), e.ps.n_real, e.nl,
                                [&e](scalar_type r2) { return detail::pair_gradient(e, r2); });
    const bool clean_ok = detail::clean_momentum_allowed(e);
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(e.ps.n_real);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < nr; ++i)
      e.ws.a[i] = detail::acceleration_of(e, static_cast<std::size_t>(i), clean_ok);
  }

  [[nodiscard]] const particles_type& particles() const noexcept { return e_.ps; }
  [[nodiscard]] const policies& policy() const noexcept { return e_.pol; }
  /// Mutable policies (e.g. to change the damping or the confining stress between steps).
  /// Changing the kernel's h is not supported; the pair-term slots (viscosity, artificial
  /// stress, hourglass) were copied into `terms()` when the stepper was built.
  [[nodiscard]] policies& policy() noexcept { return e_.pol; }
  /// The enabled pair terms (core/engine.hpp), with the state they own.
  [[nodiscard]] const terms_type& terms() const noexcept { return e_.terms; }
  [[nodiscard]] const options_type& options() const noexcept { return e_.opt; }
  [[nodiscard]] scalar_type time() const noexcept { return e_.t; }
  [[nodiscard]] std::size_t step_count() const noexcept { return e_.step; }
  [[nodiscard]] std::size_t neighbour_rebuilds() const noexcept { return e_.rebuilds; }
  [[nodiscard]] const neighbour_list& neighbours() const noexcept { return e_.nl; }
  [[nodiscard]] std::span<const vector_type> accelerations() const noexcept { return e_.ws.a; }
  [[nodiscard]] std::span<const tensor_type> velocity_gradients() const noexcept { return e_.ws.l; }
  /// Failure and wetting events in the order they happened (empty without fracture).
  [[nodiscard]] const std::vector<event_type>& events() const noexcept {
    return e_.tracker.events();
  }
  /// Network water pressure p_l of the current step, Pa (0 without fluid loading).
  [[nodiscard]] scalar_type water_pressure() const { return e_.pol.fluid_loading.pressure(); }
  /// Particle spacing dx = (m/rho0)^(1/Dim) of particle 0, m.
  [[nodiscard]] scalar_type spacing() const noexcept { return e_.spacing; }
  /// P-wave speed sqrt((K + 4G/3)/rho0) used by the time step and the viscosity, m/s.
  [[nodiscard]] scalar_type wave_speed() const noexcept { return e_.c; }

  /// Sets the velocity of real particle i (e.g. an initial condition), m/s.
  void set_velocity(std::size_t i, const vector_type& v) {
    e_.ps.v.at(i) = v;
    apply_boundary();
  }

  /// Total kinetic energy sum m |v|^2 / 2 of real particles, J (J/m in 2D).
  [[nodiscard]] scalar_type kinetic_energy() const { return detail::kinetic_energy(e_.ps); }

  /// Stored elastic energy sum V_i (p^2 / (2K) + tau:tau / (4G)) over real particles (tau_zz
  /// included in plane strain), J (J/m in 2D). Exact for the linear EOS.
  [[nodiscard]] scalar_type elastic_energy() const {
    return detail::elastic_energy(e_.ps, e_.pol.eos.bulk_modulus(), e_.pol.stress.shear_modulus());
  }

  /// Total linear momentum sum m v of real particles, kg m/s.
  [[nodiscard]] vector_type momentum() const { return detail::momentum(e_.ps); }

  /// Visits the whole run-time state (base/hooks.hpp) in a fixed order: the particle set, the
  /// workspace, the pair terms' and the fracture tracker's fields, the clock, and the state of
  /// the integrator, the fluid loading and the discrimination. The const overload saves; the
  /// other restores, after which `restored()` must be called. drive/checkpoint.hpp uses both.
  template <class V>
  void visit_state(V& v) const {
    visit(e_, v);
  }
  template <class V>
  void visit_state(V& v) {
    visit(e_, v);
  }
  /// Rebuilds what the state does not store (the neighbour list of the last build, from the
  /// positions it was built at; the clean flags) after `visit_state` restored it.
  void restored() {
    auto& e = e_;
    const scalar_type skin = e.opt.skin_factor * e.h;
    e.pol.search.build(std::span<const vector_type>(e.ws.x_build), e.ps.n_real,
                       e.pol.kernel.support() + skin, e.nl);
    e.skin_half2 = skin * skin / 4;
    e.cache.valid = false;  // derived state: recomputed, not stored
    if constexpr (engine_type::has_states) refresh_clean();
  }

 private:
  template <class E, class V>
  static void visit(E& e, V& v) {
    e.ps.fields(v);
    e.ws.fields(v);
    std::apply([&](auto&... term) { (visit_policy_state(term, v), ...); }, e.terms);
    e.tracker.fields(v);
    v("time", e.t), v("step", e.step), v("rebuilds", e.rebuilds);
    visit_policy_state(e.pol.integrator, v);
    visit_policy_state(e.pol.fluid_loading, v);
    visit_policy_state(e.pol.discrimination, v);
    visit_policy_state(e.pol.contact, v);
    if constexpr (engine_type::has_contact) {
      v("contact_opening", e.opening, true), v("contact_partner_plus", e.partner_plus, true);
      v("contact_partner_minus", e.partner_minus, true),
          v("contact_separation", e.separation, true);
      v("contact_widened", e.widened, true);
    }
  }

  [[nodiscard]] scalar_type flood_radius() const {
    return e_.opt.discrimination_factor * e_.spacing;
  }

  /// The difference momentum sum knows no traction-free surface (a free block's energy grows
  /// 14 to 5e5-fold within 100 steps, docs/stability.md): every real particle needs a full kernel
  /// support, boundary particles on every side. Checked by the Shepard sum sum_j V_j W_ij (1
  /// inside, ~0.6 at an edge, ~0.35 at a corner), which must be at least 0.8.
  void require_full_support() const {
    const auto& ps = e_.ps;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      scalar_type shepard = ps.mass[i] / ps.rho[i] * e_.pol.kernel.value(0);
      for (const index_type j : e_.nl(static_cast<index_type>(i)))
        shepard += ps.mass[j] / ps.rho[j] * e_.pol.kernel.value((ps.x[i] - ps.x[j]).norm());
      if (!(shepard >= scalar_type(0.8)))
        throw std::invalid_argument(
            "stepper: Config::momentum = difference_momentum needs a full kernel support at every "
            "real particle (boundary particles on every side, no free surface); particle " +
            std::to_string(i) + " has the Shepard sum sum_j V_j W_ij = " + std::to_string(shepard) +
            " (must be >= 0.8)");
    }
  }

  /// After the neighbour list or any particle state changed: the shielding weights of the
  /// failed-neighbour rule and the clean flags.
  void states_changed() {
    if constexpr (engine_type::has_states) {
      if constexpr (pair_rule_type::shields)
        e_.tracker.compute_shielding(
            e_.ps, e_.nl, e_.pol.pair_rule.shield_radius(e_.h),
            [this](std::size_t k) { return e_.frozen(k); }, pair_rule_type::loads_across_cut_pairs);
      refresh_clean();
    }
  }
  void refresh_clean() {
    e_.cache.refresh_clean(
        e_.ps.n_real, e_.nl, [this](index_type j) { return j >= e_.ps.n_real || !e_.frozen(j); },
        pair_rule_type::shields ? e_.tracker.pair_weights().data() : nullptr);
  }

  void apply_boundary() { e_.pol.boundary.apply(e_.ps, e_.ws.l, e_.t, e_.step); }
  /// The fluid loading at step n: with the measured network for a volume-controlled model.
  void update_fluid(std::size_t n) {
    if constexpr (NetworkFluidLoading<fluid_loading_type>)
      if (measures_network(e_.pol.fluid_loading)) {
        auto net = detail::measure_network(e_);
        if constexpr (wants_topology<fluid_loading_type>())
          if (measures_topology(e_.pol.fluid_loading)) detail::measure_topology(e_, net);
        e_.pol.fluid_loading.update(n, e_.t, net);
        return;
      }
    e_.pol.fluid_loading.update(n, e_.t);
  }

  void rebuild_neighbours() {
    auto& e = e_;
    const scalar_type skin = e.opt.skin_factor * e.h;
    e.pol.search.build(std::span<const vector_type>(e.ps.x), e.ps.n_real,
                       e.pol.kernel.support() + skin, e.nl);
    e.ws.x_build = e.ps.x;
    e.cache.valid = false;
    e.skin_half2 = skin * skin / 4;
    ++e.rebuilds;
  }

  /// Volumes and stored stresses of every particle; the pair terms' `prepare`.
  void refresh_derived() {
    auto& e = e_;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(e.ps.size());
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      const scalar_type rho = e.ps.rho[i];
      e.ws.vol[i] = e.ps.mass[i] / rho;
      const tensor_type sigma = e.ps.tau[i] - e.ps.p[i] * tensor_type::Identity();
      const tensor_type* b = nullptr;
      if constexpr (engine_type::has_b)
        if (i < e.ps.n_real) b = &e.ws.b[i];
      e.ws.s[i] = momentum_type::particle_stress(sigma, rho, b);
      e.for_each_term([&](auto& term) {
        if constexpr (HasPrepare<std::remove_cvref_t<decltype(term)>, scalar_type, tensor_type>)
          term.prepare(i, sigma, rho);
      });
    }
    if constexpr (engine_type::can_balance_pressure)
      if (e.pol.pair_rule.balances_pressure()) {  // the water ghosts' pressure moment Q_i
        const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(e.ps.n_real);
        IKSPH_OMP_PARALLEL_FOR
        for (std::ptrdiff_t k = 0; k < nr; ++k) {
          const std::size_t i = static_cast<std::size_t>(k);
          e.ws.s[i] += e.ws.q[i] / (e.ps.rho[i] * e.ps.rho[i]);
        }
      }
  }

  /// Continuity, stress and energy of real particle i advanced by dt from its L; the pair
  /// terms' `advance`.
  void advance_particle(std::size_t i, scalar_type dt) {
    auto& e = e_;
    const tensor_type& l = e.ws.l[i];
    const scalar_type div_v = l.trace();
    // A failed particle under contact: its pressure is not the EOS's of its density (the return
    // map changes it), so it takes the EOS's increment over the step as the elastic trial.
    scalar_type p_trial_base = 0;
    bool failed = false;
    if constexpr (engine_type::has_contact) {
      failed = !e.intact(i);
      if (failed) p_trial_base = e.ps.p[i] - e.pol.eos.pressure(e.ps.rho[i], e.ps.e[i]);
    }
    if constexpr (engine_type::has_energy) {
      const tensor_type sigma = e.ps.tau[i] - e.ps.p[i] * tensor_type::Identity();
      scalar_type power = (sigma.array() * l.array()).sum() / e.ps.rho[i];
      if constexpr (engine_type::has_heat) power += e.ws.heat[i];
      e.ps.e[i] += dt * power;
    }
    const deviatoric_rate<scalar_type, dimension> r =
        e.pol.stress.rate(l, e.ps.tau[i], dimension == 2 ? e.ps.tau_zz[i] : scalar_type(0));
    e.for_each_term([&](auto& term) {
      if constexpr (HasAdvance<std::remove_cvref_t<decltype(term)>, scalar_type, tensor_type>)
        term.advance(i, l, dt);
    });
    e.ps.tau[i] += dt * r.in_plane;
    if constexpr (dimension == 2) e.ps.tau_zz[i] += dt * r.zz;
    e.ps.rho[i] *= 1 - dt * div_v;
    e.ps.p[i] = e.pol.eos.pressure(e.ps.rho[i], e.ps.e[i]);
    if constexpr (engine_type::has_contact) {
      if (failed) {
        e.ps.p[i] += p_trial_base;
        if (detail::contact_opens(e, i))
          e.opening[i] = 1;  // contact_transitions opens it (serially)
        else
          detail::contact_return(e, i);
      }
    }
  }

  engine_type e_;
};

}  // namespace iksph
