// The two pair passes of a step on an engine (core/engine.hpp): the velocity gradient and the
// momentum sum of one row, each with the clean-row sweep (core/pair_sweeps.hpp) and the general
// row loop that folds over the failed-neighbour rule, the momentum form and the pair terms.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <tuple>

#include "iksph/base/openmp.hpp"
#include "iksph/base/pair_term.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/engine.hpp"
#include "iksph/interaction/pair_rule.hpp"

namespace iksph::detail {

template <class E>
[[nodiscard]] sweep_arrays<typename E::scalar_type, E::dimension> sweep_arrays_of(const E& e) {
  return {e.ps.x.data()->data(), e.ps.v.data()->data(), e.ws.vol.data(),
          e.ps.mass.data(),      e.ps.rho.data(),       e.ws.s.data()->data()};
}

/// (1/r) dW/dr at squared distance r2, rounded to the cache's precision (so that both pair
/// passes use the same value); 0 outside the support.
template <class E>
[[nodiscard]] typename E::scalar_type pair_gradient(const E& e, typename E::scalar_type r2) {
  if (r2 >= e.support2) return 0;
  return static_cast<typename E::pair_scalar>(e.pol.kernel.gradient_over_r(std::sqrt(r2)));
}

/// What neighbour j (the q-th of the row) is to intact i: an ordinary pair, a ghost that
/// carries nothing (a pair cut by a dry crack), or a ghost at a water pressure (a failed
/// neighbour - 0 when it is dry - or a pair cut by a water particle, at that particle's pressure).
enum class ghost_role : std::uint8_t { none, silent, loaded };

template <class E>
[[nodiscard]] ghost_role ghost_of(const E& e, std::size_t i, index_type j, std::size_t q,
                                  typename E::scalar_type& pressure) {
  using S = typename E::scalar_type;
  if (j < e.ps.n_real && e.frozen(j)) {
    pressure = e.ps.state[j] == static_cast<std::uint8_t>(particle_state::water)
                   ? S(e.pol.fluid_loading.pressure_at(j, e.ps.x[j]))
                   : S(0);
    return ghost_role::loaded;
  }
  if constexpr (E::pair_rule_type::shields) {
    const std::size_t pair = e.nl.offsets[i] + q;
    const std::uint8_t w = e.tracker.pair_weights()[pair];
    if (E::pair_rule_type::loads_across_cut_pairs && w == 2) {  // across a water-filled crack
      const index_type m = e.tracker.pair_cutters()[pair];
      pressure = S(e.pol.fluid_loading.pressure_at(m, e.ps.x[m]));
      return ghost_role::loaded;
    }
    if (w != 1) return ghost_role::silent;  // the pair is cut
  }
  return ghost_role::none;
}

/// The ghost of a failed neighbour j, or of a pair cut by a crack, in the row of intact i:
/// adds its force to `acc` and returns true, or returns false for an ordinary pair.
template <class E, class Ghost>
bool add_ghost(const E& e, std::size_t i, index_type j, std::size_t q, const Ghost& g0,
               typename E::vector_type& acc) {
  typename E::scalar_type pressure = 0;
  const ghost_role role = ghost_of(e, i, j, q, pressure);
  if (role == ghost_role::loaded) {
    Ghost g = g0;
    g.pressure = pressure;
    acc.noalias() += e.ps.mass[j] * e.pol.pair_rule.ghost_force(g);
  }
  return role != ghost_role::none;
}

/// The pressure moment of intact i's water ghosts, Mgp = -sum V_j p_j g_ij dx dx^T (the ghost
/// moment mg of the velocity-gradient pass, each ghost weighted by its pressure), from the row's
/// cached kernel gradients.
template <class E>
[[nodiscard]] typename E::tensor_type ghost_pressure_moment(const E& e, std::size_t i) {
  using S = typename E::scalar_type;
  using V = typename E::vector_type;
  const std::size_t off = e.nl.offsets[i], len = e.nl.offsets[i + 1] - off;
  typename E::tensor_type mgp = E::tensor_type::Zero();
  for (std::size_t q = 0; q < len; ++q) {
    const S g = static_cast<S>(e.cache.g[off + q]);
    if (g == 0) continue;  // outside the support
    const index_type j = e.nl.indices[off + q];
    S pressure = 0;
    if (ghost_of(e, i, j, q, pressure) != ghost_role::loaded || pressure == 0) continue;
    const V dx = e.ps.x[i] - e.ps.x[j];
    mgp.noalias() -= (e.ws.vol[j] * g * pressure) * dx * dx.transpose();
  }
  return mgp;
}

/// Velocity gradients L (and B) of the real particles from the current positions and velocities;
/// fills the kernel-gradient cache that the momentum pass at the same positions reads.
template <class E>
void velocity_gradient_pass(E& e) {
  using S = typename E::scalar_type;
  using T = typename E::tensor_type;
  using rule_type = typename E::pair_rule_type;
  e.cache.g.resize(e.nl.pair_count());  // allocates only when the list grew
  const auto arrays = sweep_arrays_of(e);
  const auto gradient = [&e](S r2) { return pair_gradient(e, r2); };
  const auto failed = [&e](index_type j) { return j < e.ps.n_real && e.frozen(j); };
  constexpr damaged_row_rule rule{rule_type::failed_in_velocity_gradient,
                                  E::has_states && rule_type::extrapolates, E::has_correction};
  bool balanced = false;  // the pressure moment, allocated on first use
  if constexpr (E::can_balance_pressure) {
    balanced = e.pol.pair_rule.balances_pressure();
    if (balanced) e.ws.q.resize(e.ps.n_real);
  }
  const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(e.ps.n_real);
  IKSPH_OMP_PARALLEL_FOR
  for (std::ptrdiff_t k = 0; k < nr; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const std::size_t off = e.nl.offsets[i], len = e.nl.offsets[i + 1] - off;
    const index_type* const row = e.nl.indices.data() + off;
    typename E::pair_scalar* const g_row = e.cache.g.data() + off;
    T a = T::Zero(), m = T::Zero(), mg = T::Zero();  // mg: moment of the failed neighbours
    bool ghosts = false;
    if (e.opt.clean_sweeps && e.clean(i)) {
      clean_velocity_gradient<E::has_correction>(arrays, i, row, len, g_row, gradient, a, m);
    } else {
      if constexpr (E::has_states) {
        if (e.frozen(i)) {
          e.ws.l[i].setZero();
          if constexpr (E::can_balance_pressure)
            if (balanced) e.ws.q[i].setZero();
          continue;
        }
      }
      const std::uint8_t* w = nullptr;
      if constexpr (E::has_states && rule_type::shields) w = e.tracker.pair_weights().data() + off;
      ghosts = damaged_velocity_gradient<rule>(arrays, i, row, len, g_row, gradient, failed, w, a,
                                               m, mg);
    }
    // With moving ghosts L = a_int + L Mg^T: L = a_int C^T, C = (I - Mg)^-1 (bounded); with
    // correction, L (M_int + Mg)^T = a_int + L Mg^T: the correction over intact neighbours.
    if constexpr (E::has_correction) {
      e.ws.b[i] = e.pol.correction.correction_matrix(m);
      e.ws.l[i].noalias() = a * e.ws.b[i].transpose();
    } else if constexpr (E::has_b) {
      e.ws.b[i] = ghosts ? e.pol.pair_rule.ghost_correction(mg) : T::Identity();
      e.ws.l[i].noalias() = a * e.ws.b[i].transpose();
    } else {
      e.ws.l[i] = a;
    }
    if constexpr (E::can_balance_pressure)
      if (balanced) e.ws.q[i] = ghosts ? T(ghost_pressure_moment(e, i) * e.ws.b[i]) : T::Zero();
  }
  e.cache.valid = true;
}

/// What the clean-row momentum sweep is given for a term it evaluates inline: none.
template <class Scalar>
struct no_viscous_term {
  static constexpr bool enabled = false;
  [[nodiscard]] Scalar viscous_pi(Scalar, Scalar, Scalar) const noexcept { return 0; }
};

/// Index of the first pair term of the tuple that is a scalar viscosity (ViscousTerm), or -1.
template <class Tuple, class Scalar, std::size_t K = 0>
consteval int viscous_index() {
  if constexpr (K == std::tuple_size_v<Tuple>) {
    return -1;
  } else if constexpr (ViscousTerm<std::tuple_element_t<K, Tuple>, Scalar>) {
    return static_cast<int>(K);
  } else {
    return viscous_index<Tuple, Scalar, K + 1>();
  }
}

/// The identity tensor, by reference (B_i of a row without a per-particle B).
template <class T>
[[nodiscard]] const T& identity() {
  static const T id = T::Identity();
  return id;
}

/// The clean-row momentum sweep of row i, with the one viscosity term it evaluates inline.
template <class E>
typename E::vector_type clean_row_momentum(const E& e, std::size_t i, const index_type* row,
                                           std::size_t len, const typename E::pair_scalar* g_row,
                                           typename E::scalar_type& heat) {
  constexpr int visc = viscous_index<typename E::terms_type, typename E::scalar_type>();
  if constexpr (visc >= 0)
    return clean_momentum(sweep_arrays_of(e), i, row, len, g_row,
                          std::get<static_cast<std::size_t>(visc)>(e.terms), heat);
  else
    return clean_momentum(sweep_arrays_of(e), i, row, len, g_row,
                          no_viscous_term<typename E::scalar_type>{}, heat);
}

/// Whether this step's intact rows may take the clean momentum sweep: the momentum form has one,
/// the option allows it, and every pair term is either the one viscosity the sweep evaluates
/// inline or switched off at run time.
template <class E>
[[nodiscard]] bool clean_momentum_allowed(const E& e) {
  if constexpr (!E::momentum_type::clean_sweep) {
    return false;
  } else {
    constexpr int visc = viscous_index<typename E::terms_type, typename E::scalar_type>();
    bool ok = e.opt.clean_sweeps;
    std::size_t k = 0;
    e.for_each_term([&](const auto& term) {
      if (static_cast<int>(k++) != visc) ok = ok && !policy_active(term);
    });
    return ok;
  }
}

/// The momentum sum of the row of intact real particle i in the general loop: each neighbour
/// is a failed neighbour or cut pair (the failed-neighbour rule's ghost force), or an ordinary
/// pair: the momentum form's pair stress plus the terms' `stress`, times grad W, plus the terms'
/// `force`, all times m_j. Adds the pair terms' heating to `heat`.
template <class E>
typename E::vector_type general_row_momentum(const E& e, std::size_t i,
                                             typename E::scalar_type& heat) {
  using S = typename E::scalar_type;
  using V = typename E::vector_type;
  using T = typename E::tensor_type;
  using M = typename E::momentum_type;
  const std::size_t off = e.nl.offsets[i], len = e.nl.offsets[i + 1] - off;
  const V xi = e.ps.x[i];
  const T& si = e.ws.s[i];
  const T& bi = E::has_b ? e.ws.b[i] : identity<T>();
  typename M::template row<V> sum{};
  V acc = V::Zero();
  for (std::size_t q = 0; q < len; ++q) {
    const S g = e.cache.g[off + q];
    if (g == 0) continue;  // outside the support
    const index_type j = e.nl.indices[off + q];
    const V dx = xi - e.ps.x[j], gw = g * dx;
    const S r2 = dx.squaredNorm();
    if constexpr (E::has_states)
      if (add_ghost(e, i, j, q, ghost_pair<V, T, S>{si, bi, gw, dx, r2, 0, e.ps.rho[j]}, acc))
        continue;
    const momentum_pair<E::dimension, S> p{e.ps,          i,  j,  j < e.ps.n_real, dx, r2,
                                           std::sqrt(r2), gw, si, e.ws.s[j],       bi, e.ws.vol[j]};
    T t = M::pair_stress(sum, p);
    e.for_each_term([&](const auto& term) {
      if constexpr (HasPairStress<std::remove_cvref_t<decltype(term)>, decltype(p)>)
        t += term.stress(p);
    });
    V f = t * gw;
    e.for_each_term([&](const auto& term) {
      if constexpr (HasPairForce<std::remove_cvref_t<decltype(term)>, decltype(p), V, S>)
        term.force(p, f, heat);
    });
    acc.noalias() += e.ps.mass[j] * f;
  }
  M::finish(sum, e.ps.rho[i], acc);
  return acc;
}

/// Acceleration of real particle i (the momentum sum of its row, by the clean sweep when
/// `clean_ok` = clean_momentum_allowed(e) and the row is clean); also its heating rate.
template <class E>
typename E::vector_type acceleration_of(E& e, std::size_t i, bool clean_ok) {
  using V = typename E::vector_type;
  typename E::scalar_type heat = 0;
  V acc;
  if (clean_ok && e.clean(i)) {
    const std::size_t off = e.nl.offsets[i];
    acc = clean_row_momentum(e, i, e.nl.indices.data() + off, e.nl.offsets[i + 1] - off,
                             e.cache.g.data() + off, heat);
  } else {
    if constexpr (E::has_states)
      if (e.frozen(i)) return V::Zero();  // xi_i = 0
    acc = general_row_momentum(e, i, heat);
  }
  if constexpr (E::has_heat) e.ws.heat[i] = typename E::scalar_type(0.5) * heat;
  return acc + e.opt.body_force;
}

}  // namespace iksph::detail
