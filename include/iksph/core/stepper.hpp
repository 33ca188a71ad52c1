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

#include "iksph/core/config.hpp"
#include "iksph/base/diagnostics.hpp"
#include "iksph/core/pair_sweeps.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/core/stepper_options.hpp"
#include "iksph/base/types.hpp"
#include "iksph/base/bounded_inverse.hpp"
#include "iksph/base/openmp.hpp"
#include "iksph/interaction/ghost_force.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/tracker.hpp"
#include "iksph/momentum/forms.hpp"
#include "iksph/search/neighbour_list.hpp"

namespace iksph {

namespace detail {
template <class Config>
struct checkpoint_access;  // io/checkpoint.hpp
}  // namespace detail

/// One SPH solid advanced in time with the policies of `Config`.
///
/// Equations (tension-positive stress sigma = -p I + tau, Sect. 2 of the paper):
/// - velocity gradient  L_i = sum_j V_j (v_j - v_i) (x) B_i grad_i W_ij  (B = I
///   without correction);
/// - continuity   drho_i/dt = -rho_i tr L_i;
/// - momentum     dv_i/dt = sum_j m_j (sigma_i B_i/rho_i^2 + sigma_j B_j/rho_j^2
///                         - Pi_ij I + f_ij^n (R_i + R_j)) grad_i W_ij + g;
///   with the B of the velocity gradient (I for boundary particles): to first order in
///   strain the gradient of the discrete elastic energy (Bonet & Lok 1999), antisymmetric;
///   with `Config::momentum = difference_momentum` the stress part is instead
///   (1/rho_i) sum_j V_j (sigma_j - sigma_i) B_i grad_i W_ij (momentum/forms.hpp);
/// - energy       de_i/dt = sigma_i : D_i / rho_i + viscous heating (only
///                when the EOS reads energy);
/// - deviatoric stress by the stress model, pressure by the EOS, motion dx_i/dt = v_i.
/// The continuity and energy forms differ from the paper's pair sums only by
/// rho_i/rho_j = 1 + O(strain); docs/theory.md maps each equation to code.
///
/// Every pair loop is a gather over the particles i it writes, so results are
/// bit-identical for any thread count.
template <class Config>
class stepper {
  static_assert(check_config<Config>());

 public:
  using config_type = Config;
  using scalar_type = typename Config::scalar_type;
  static constexpr int dimension = Config::dimension;
  using particles_type = particle_set<dimension, scalar_type>;
  using vector_type = vector_t<scalar_type, dimension>;
  using tensor_type = tensor_t<scalar_type, dimension>;
  using kernel_type = typename Config::kernel;
  using eos_type = typename Config::eos;
  using stress_model_type = typename Config::stress_model;
  using viscosity_type = typename Config::viscosity;
  using artificial_stress_type = typename Config::artificial_stress;
  using correction_type = typename Config::correction;
  using hourglass_type = typename Config::hourglass;
  using fracture_type = typename Config::fracture;
  using pair_rule_type = typename Config::pair_rule;
  using fluid_loading_type = typename Config::fluid_loading;
  using event_type = fracture_event<scalar_type, dimension>;
  using search_type = typename Config::neighbour_search;
  using integrator_type = typename Config::integrator;
  using boundary_type = typename Config::boundary;
  using options_type = stepper_options<scalar_type, dimension>;
  using momentum_type = momentum_form_t<Config>;

  static constexpr bool has_energy = eos_type::uses_energy;
  static constexpr bool has_viscosity = viscosity_type::enabled;
  static constexpr bool has_artificial_stress = artificial_stress_type::enabled;
  static constexpr bool has_correction = correction_type::enabled;
  static constexpr bool has_hourglass = hourglass_type::enabled;
  static constexpr bool has_fracture = fracture_type::enabled;
  static constexpr bool has_fluid = fluid_loading_type::enabled;
  /// Particle states (intact, damaged, water) are read only when fracture or
  /// water loading is on; otherwise every particle is treated as intact.
  static constexpr bool has_states = has_fracture || has_fluid;
  static constexpr bool has_shielding = has_states && pair_rule_type::shields;
  /// Failed neighbours enter the velocity gradient with the velocity extrapolated from i.
  static constexpr bool has_extrapolation = has_states && extrapolates_failed<pair_rule_type>;
  /// A per-particle matrix B multiplies sigma_i in the momentum sum.
  static constexpr bool has_b = has_correction || has_extrapolation;
  static constexpr bool has_boundary = boundary_type::enabled;
  /// The momentum sum in difference form (sigma_j - sigma_i) instead of the symmetric one.
  static constexpr bool has_difference = momentum_type::difference;
  static_assert(!(has_difference && has_states),
                "Config::momentum = difference_momentum is supported only without fracture and "
                "fluid loading (momentum/forms.hpp)");

  /// The policy objects, by slot name. Empty ("off") policies take no space.
  struct policies {
    kernel_type kernel;
    eos_type eos;
    stress_model_type stress;
    integrator_type integrator = integrator_type{};
    [[no_unique_address]] viscosity_type viscosity = viscosity_type{};
    [[no_unique_address]] artificial_stress_type artificial_stress = artificial_stress_type{};
    [[no_unique_address]] correction_type correction = correction_type{};
    [[no_unique_address]] hourglass_type hourglass = hourglass_type{};
    [[no_unique_address]] fracture_type fracture = fracture_type{};
    [[no_unique_address]] pair_rule_type pair_rule = pair_rule_type{};
    [[no_unique_address]] fluid_loading_type fluid_loading = fluid_loading_type{};
    [[no_unique_address]] boundary_type boundary = boundary_type{};
    [[no_unique_address]] search_type search = search_type{};
  };

  /// Takes the particles (validated) and the policies; computes the initial neighbour lists,
  /// stresses and forces. Throws std::invalid_argument on inconsistent input, naming the field.
  stepper(particles_type particles, policies pol, options_type opt = {})
      : ps_(std::move(particles)), pol_(std::move(pol)), opt_(opt) {
    ps_.validate();
    opt_.validate();
    if constexpr (requires { pol_.viscosity.validate(); }) pol_.viscosity.validate();
    if constexpr (!has_boundary) {
      if (ps_.boundary_count() != 0)
        throw std::invalid_argument(
            "stepper: the particle set has boundary particles but Config::boundary is no_boundary");
    }
    const std::size_t n = ps_.size(), nr = ps_.n_real;
    a_.assign(nr, vector_type::Zero());
    l_.assign(nr, tensor_type::Zero());
    s_rho2_.assign(n, tensor_type::Zero());
    vol_.assign(n, scalar_type(0));
    if constexpr (has_artificial_stress) r_.assign(n, tensor_type::Zero());
    if constexpr (has_b) b_.assign(nr, tensor_type::Identity());
    if constexpr (has_hourglass) f_.assign(nr, tensor_type::Identity());
    if constexpr (has_energy && has_viscosity) heat_.assign(nr, scalar_type(0));
    c_ = std::sqrt((pol_.eos.bulk_modulus() + scalar_type(4) / 3 * pol_.stress.shear_modulus()) /
                   pol_.eos.reference_density());
    h_ = pol_.kernel.h();
    if constexpr (has_hourglass) {
      const scalar_type k = pol_.eos.bulk_modulus(), g = pol_.stress.shear_modulus();
      hg_k_ = pol_.hourglass.stiffness(9 * k * g / (3 * k + g));
    }
    support2_ = pol_.kernel.support() * pol_.kernel.support();
    if constexpr (has_artificial_stress) {
      const scalar_type w_dx = pol_.kernel.value(pol_.artificial_stress.spacing(h_));
      if (!(w_dx > 0))
        throw std::invalid_argument(
            "stepper: 'artificial_stress.spacing(h)' must lie inside the kernel support");
      inv_w_dx_ = 1 / w_dx;
    }
    spacing_ = std::pow(ps_.mass[0] / pol_.eos.reference_density(), scalar_type(1) / dimension);
    if constexpr (requires { pol_.fluid_loading.schedule.validate(); })
      pol_.fluid_loading.schedule.validate();
    if constexpr (has_fluid) {
      if constexpr (requires { pol_.fluid_loading.mark_balance_end(step_, t_); })
        pol_.fluid_loading.mark_balance_end(0, t_);
      p_l_ = pol_.fluid_loading.pressure(0, t_);
    }
    if (opt_.discrimination_factor * spacing_ > pol_.kernel.support() + opt_.skin_factor * h_)
      throw std::invalid_argument(
          "stepper: 'discrimination_factor' times the spacing must not exceed the neighbour-list "
          "radius (kernel support + skin)");
    apply_boundary();
    rebuild_neighbours();
    if constexpr (has_difference) require_full_support();
    if constexpr (has_states) {
      for (std::size_t i = 0; i < nr; ++i)
        if (!tracker_type::intact(ps_, i)) tracker_type::clear_failed(ps_, i);
      tracker_.flood(ps_, nl_, opt_.discrimination_factor * spacing_, {}, 0, t_, p_l_, true);
      if constexpr (has_shielding) refresh_shielding();
      refresh_clean();
    }
    if constexpr (has_b) velocity_gradient_pass();
    refresh_derived(0, n);
    compute_forces();
  }

  /// Advances one step with the CFL (or fixed) time step; returns dt in s.
  scalar_type step() {
    const scalar_type dt = next_dt();
    pol_.integrator.advance(*this, dt);
    ++step_;
    return dt;
  }

  /// Advances `n` steps.
  void run(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) step();
  }

  /// The time step the next `step()` takes: the fixed one, or
  /// min(C h / (c_p + max|v|), C sqrt(h / max|a|)), s.
  [[nodiscard]] scalar_type next_dt() const {
    if (opt_.fixed_dt > 0) return opt_.fixed_dt;
    scalar_type v2 = 0, a2 = 0;  // maxima: exact in any order, so any thread count
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(ps_.n_real);
    IKSPH_OMP(parallel for schedule(static) reduction(max : v2, a2))
    for (std::ptrdiff_t i = 0; i < nr; ++i) {
      v2 = std::max(v2, ps_.v[i].squaredNorm());
      a2 = std::max(a2, a_[i].squaredNorm());
    }
    const scalar_type cfl = pol_.integrator.cfl();
    scalar_type dt = cfl * h_ / (c_ + std::sqrt(v2));
    if (a2 > 0) dt = std::min(dt, cfl * std::sqrt(h_ / std::sqrt(a2)));
    return dt;
  }

  /// v += dt (a - gamma v) for real particles; constraints and boundary re-applied.
  void kick(scalar_type dt) {
    const scalar_type gamma = pol_.integrator.damping();
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(ps_.n_real);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < nr; ++i) {
      vector_type& v = ps_.v[i];
      v += dt * (a_[i] - gamma * v);
      if (const std::uint8_t f = ps_.fixed[i])
        for (int d = 0; d < dimension; ++d)
          if (f & (1u << d)) v[d] = 0;
    }
    apply_boundary();
  }

  /// x += dt v (all particles); advances the time; refreshes boundary particles and, when a
  /// particle moved more than half the skin, the neighbour lists.
  void drift(scalar_type dt) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(ps_.size());
    scalar_type moved2 = 0;  // largest squared displacement since the last list build
    IKSPH_OMP(parallel for schedule(static) reduction(max : moved2))
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      ps_.x[i] += dt * ps_.v[i];
      moved2 = std::max(moved2, (ps_.x[i] - x_build_[i]).squaredNorm());
    }
    cache_.valid = false;
    t_ += dt;
    if constexpr (has_fluid) {
      if constexpr (requires { pol_.fluid_loading.mark_balance_end(step_, t_); })
        pol_.fluid_loading.mark_balance_end(step_ + 1, t_);
      p_l_ = pol_.fluid_loading.pressure(step_ + 1, t_);
    }
    apply_boundary();
    if (moved2 > skin_half2_) {
      rebuild_neighbours();
      if constexpr (has_shielding) refresh_shielding();
      refresh_clean();
    }
  }

  /// Velocity-gradient pass, then density, stress and energy advanced by dt.
  void update_material(scalar_type dt) {
    velocity_gradient_pass();
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(ps_.n_real);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < nr; ++i) {
      if constexpr (has_states)
        if (!tracker_type::intact(ps_, static_cast<std::size_t>(i))) continue;
      advance_particle(static_cast<std::size_t>(i), dt);
    }
    if constexpr (has_fracture) {
      const bool changed = tracker_.check_failures(
          ps_, nl_, pol_.fracture, opt_.discrimination_factor * spacing_, step_ + 1, t_, p_l_);
      if (changed) {
        if constexpr (has_shielding) refresh_shielding();
        refresh_clean();
      }
    }
    refresh_derived(0, ps_.size());
  }

  /// Momentum pass: a_i = dv_i/dt at the current positions, velocities, stresses.
  void compute_forces() {
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(ps_.n_real);
    if (!cache_.valid)
      cache_.refresh_gradients(std::span<const vector_type>(ps_.x), ps_.n_real, nl_,
                               [this](scalar_type r2) { return pair_gradient(r2); });
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < nr; ++i) a_[i] = acceleration_of(static_cast<std::size_t>(i));
  }

  [[nodiscard]] const particles_type& particles() const noexcept { return ps_; }
  [[nodiscard]] const policies& policy() const noexcept { return pol_; }
  /// Mutable policies (e.g. to change the damping or the confining stress
  /// between steps). Changing the kernel's h is not supported.
  [[nodiscard]] policies& policy() noexcept { return pol_; }
  [[nodiscard]] const options_type& options() const noexcept { return opt_; }
  [[nodiscard]] scalar_type time() const noexcept { return t_; }
  [[nodiscard]] std::size_t step_count() const noexcept { return step_; }
  [[nodiscard]] std::size_t neighbour_rebuilds() const noexcept { return rebuilds_; }
  [[nodiscard]] const neighbour_list& neighbours() const noexcept { return nl_; }
  [[nodiscard]] std::span<const vector_type> accelerations() const noexcept { return a_; }
  [[nodiscard]] std::span<const tensor_type> velocity_gradients() const noexcept { return l_; }
  /// Failure and wetting events in the order they happened (empty without fracture).
  [[nodiscard]] const std::vector<event_type>& events() const noexcept { return tracker_.events(); }
  /// Water pressure p_l of the current step, Pa (0 without fluid loading).
  [[nodiscard]] scalar_type water_pressure() const noexcept { return p_l_; }
  /// Particle spacing dx = (m/rho0)^(1/Dim) of particle 0, m.
  [[nodiscard]] scalar_type spacing() const noexcept { return spacing_; }
  /// P-wave speed sqrt((K + 4G/3)/rho0) used by the time step and the viscosity, m/s.
  [[nodiscard]] scalar_type wave_speed() const noexcept { return c_; }

  /// Sets the velocity of real particle i (e.g. an initial condition), m/s.
  void set_velocity(std::size_t i, const vector_type& v) {
    ps_.v.at(i) = v;
    apply_boundary();
  }

  /// Total kinetic energy sum m |v|^2 / 2 of real particles, J (J/m in 2D).
  [[nodiscard]] scalar_type kinetic_energy() const { return detail::kinetic_energy(ps_); }

  /// Stored elastic energy sum V_i (p^2 / (2K) + tau:tau / (4G)) over real particles (tau_zz
  /// included in plane strain), J (J/m in 2D). Exact for the linear EOS.
  [[nodiscard]] scalar_type elastic_energy() const {
    return detail::elastic_energy(ps_, pol_.eos.bulk_modulus(), pol_.stress.shear_modulus());
  }

  /// Total linear momentum sum m v of real particles, kg m/s.
  [[nodiscard]] vector_type momentum() const { return detail::momentum(ps_); }

 private:
  template <class C>
  friend struct detail::checkpoint_access;
  /// The matrix a failed neighbour's force on i is built from (fracture/ghost_force.hpp).
  tensor_type ghost_matrix(std::size_t i, const tensor_type& si) const {
    if constexpr (has_extrapolation) return b_[i];
    return si;
  }
  /// The difference momentum sum knows no traction-free surface (a free block's energy grows
  /// 14 to 5e5-fold within 100 steps, docs/stability.md): every real particle needs a full kernel
  /// support, boundary particles on every side. Checked by the Shepard sum sum_j V_j W_ij (1
  /// inside, ~0.6 at an edge, ~0.35 at a corner), which must be at least 0.8.
  void require_full_support() const {
    for (std::size_t i = 0; i < ps_.n_real; ++i) {
      scalar_type shepard = ps_.mass[i] / ps_.rho[i] * pol_.kernel.value(0);
      for (const index_type j : nl_(static_cast<index_type>(i)))
        shepard += ps_.mass[j] / ps_.rho[j] * pol_.kernel.value((ps_.x[i] - ps_.x[j]).norm());
      if (!(shepard >= scalar_type(0.8)))
        throw std::invalid_argument(
            "stepper: Config::momentum = difference_momentum needs a full kernel support at every "
            "real particle (boundary particles on every side, no free surface); particle " +
            std::to_string(i) + " has the Shepard sum sum_j V_j W_ij = " + std::to_string(shepard) +
            " (must be >= 0.8)");
    }
  }
  void refresh_shielding() {
    tracker_.compute_shielding(ps_, nl_, pol_.pair_rule.shield_radius(h_));
  }

  void apply_boundary() {
    if constexpr (has_boundary) pol_.boundary.apply(ps_, l_, t_, step_);
  }

  void rebuild_neighbours() {
    const scalar_type skin = opt_.skin_factor * h_;
    const scalar_type radius = pol_.kernel.support() + skin;
    pol_.search.build(std::span<const vector_type>(ps_.x), ps_.n_real, radius, nl_);
    x_build_ = ps_.x;
    cache_.valid = false;
    skin_half2_ = skin * skin / 4;
    ++rebuilds_;
  }

  /// Volumes, sigma/rho^2 and artificial-stress tensors of particles [b, e).
  void refresh_derived(std::size_t b, std::size_t e) {
    const std::ptrdiff_t lo = static_cast<std::ptrdiff_t>(b), hi = static_cast<std::ptrdiff_t>(e);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      const scalar_type rho = ps_.rho[i];
      vol_[i] = ps_.mass[i] / rho;
      const tensor_type sigma = ps_.tau[i] - ps_.p[i] * tensor_type::Identity();
      if constexpr (has_difference) {
        s_rho2_[i] = sigma;  // B_i multiplies the kernel gradient in the difference sum
      } else {
        s_rho2_[i] = sigma / (rho * rho);
        if constexpr (has_b)
          if (i < ps_.n_real) s_rho2_[i] = s_rho2_[i] * b_[i];
      }
      if constexpr (has_artificial_stress) r_[i] = pol_.artificial_stress.particle_term(sigma, rho);
    }
  }

  /// Velocity gradients L (and B) of the real particles from the current positions and
  /// velocities; fills the kernel-gradient cache that the momentum pass at the same positions
  /// reads. Clean rows take the branch-free sweep (core/pair_sweeps.hpp).
  void velocity_gradient_pass();

  /// (1/r) dW/dr at squared distance r2, rounded to the cache's precision (so that both pair
  /// passes use the same value); 0 outside the support.
  [[nodiscard]] scalar_type pair_gradient(scalar_type r2) const {
    if (r2 >= support2_) return 0;
    return static_cast<pair_scalar>(pol_.kernel.gradient_over_r(std::sqrt(r2)));
  }

  /// False when the artificial stress is compiled out, or when its policy has an `active()`
  /// member that says it is switched off at run time: then clean rows keep the fast sweep.
  [[nodiscard]] bool artificial_stress_active() const {
    if constexpr (!has_artificial_stress)
      return false;
    else if constexpr (requires { bool(pol_.artificial_stress.active()); })
      return pol_.artificial_stress.active();
    else
      return true;
  }
  [[nodiscard]] scalar_type artificial_stress_factor(scalar_type r) const {
    return pol_.artificial_stress.pair_factor(pol_.kernel.value(r) * inv_w_dx_);
  }

  [[nodiscard]] bool clean(std::size_t i) const {  // always true without particle states
    if constexpr (has_states) return cache_.clean[i] != 0;
    return true;
  }
  void refresh_clean() {  // after the list or any state or shielding weight changed
    if constexpr (has_states)
      cache_.refresh_clean(
          ps_.n_real, nl_,
          [this](index_type j) { return j >= ps_.n_real || tracker_type::intact(ps_, j); },
          has_shielding ? tracker_.pair_weights().data() : nullptr);
  }

  [[nodiscard]] detail::sweep_arrays<scalar_type, dimension> sweep_arrays() const {
    return {ps_.x.data()->data(), ps_.v.data()->data(), vol_.data(),
            ps_.mass.data(),      ps_.rho.data(),       s_rho2_.data()->data()};
  }

  /// Continuity, stress and energy of real particle i advanced by dt from l_[i].
  void advance_particle(std::size_t i, scalar_type dt) {
    const tensor_type& l = l_[i];
    const scalar_type div_v = l.trace();
    if constexpr (has_energy) {
      const tensor_type sigma = ps_.tau[i] - ps_.p[i] * tensor_type::Identity();
      scalar_type power = (sigma.array() * l.array()).sum() / ps_.rho[i];
      if constexpr (has_viscosity) power += heat_[i];
      ps_.e[i] += dt * power;
    }
    const deviatoric_rate<scalar_type, dimension> r =
        pol_.stress.rate(l, ps_.tau[i], dimension == 2 ? ps_.tau_zz[i] : scalar_type(0));
    if constexpr (has_hourglass) f_[i] += dt * l * f_[i];
    ps_.tau[i] += dt * r.in_plane;
    if constexpr (dimension == 2) ps_.tau_zz[i] += dt * r.zz;
    ps_.rho[i] *= 1 - dt * div_v;
    ps_.p[i] = pol_.eos.pressure(ps_.rho[i], ps_.e[i]);
  }

  /// Acceleration of real particle i; also its viscous heating rate.
  [[nodiscard]] vector_type acceleration_of(std::size_t i);

  using tracker_type = detail::fracture_tracker<scalar_type, dimension>;

  particles_type ps_;
  policies pol_;
  options_type opt_;
  neighbour_list nl_;
  std::vector<vector_type> a_;       // acceleration of real particles, m/s^2
  std::vector<tensor_type> l_;       // velocity gradient of real particles, 1/s
  std::vector<tensor_type> s_rho2_;  // sigma B / rho^2 of all particles (B = I when uncorrected);
                                     // sigma itself with the difference momentum
  std::vector<tensor_type> b_;       // gradient correction B of real particles (only when enabled)
  std::vector<scalar_type> vol_;     // m / rho of all particles, m^3
  std::vector<tensor_type> r_;       // artificial stress (only when enabled)
  std::vector<scalar_type> heat_;    // viscous heating rate (only with energy and viscosity)
  std::vector<tensor_type>
      f_;  // deformation gradient of real particles (only with hourglass control)
  std::vector<vector_type> x_build_;  // positions at the last neighbour build
  using pair_scalar = float;
  detail::pair_cache<pair_scalar> cache_;  // kernel gradients per pair, clean rows
  tracker_type tracker_;                   // fracture events and shielding (empty when unused)
  scalar_type p_l_ = 0, spacing_ = 0;
  scalar_type t_ = 0, c_ = 0, h_ = 0, hg_k_ = 0, support2_ = 0, skin_half2_ = 0, inv_w_dx_ = 0;
  std::size_t step_ = 0, rebuilds_ = 0;
};

}  // namespace iksph

#include "iksph/core/stepper_passes.hpp"  // the pair passes
