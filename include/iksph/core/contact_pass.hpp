// Contact on an engine (core/engine.hpp; Config::contact, contact/concept.hpp): the pore
// pressure of a failed particle, its return map, and its transitions between open (a ghost of
// the failed-neighbour rule) and closed (the contact law), with the face partners that tell
// when an open crack has closed. core/stepper.hpp calls these only when the engine has contact.
#pragma once

#include <cstddef>
#include <cstdint>

#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"

namespace iksph::detail {

/// The pore pressure of failed particle i: the water pressure of a water particle, else 0.
template <class E>
[[nodiscard]] typename E::scalar_type contact_pore_pressure(const E& e, std::size_t i) {
  using S = typename E::scalar_type;
  const auto& ps = e.ps;
  return ps.state[i] == static_cast<std::uint8_t>(particle_state::water)
             ? S(e.pol.fluid_loading.pressure_at(static_cast<index_type>(i), ps.x[i]))
             : S(0);
}

/// Whether closed failed particle i opens at its current (trial) stress.
template <class E>
[[nodiscard]] bool contact_opens(const E& e, std::size_t i) {
  const auto& ps = e.ps;
  typename E::scalar_type zz = 0;
  if constexpr (E::dimension == 2) zz = ps.tau_zz[i] - ps.p[i];
  return e.pol.contact.opens(i, ps.stress(i), zz, contact_pore_pressure(e, i));
}

/// The face partners of open particle i: the nearest intact real neighbour on each side along
/// its crack normal n (within 60 deg of +-n), and their separation along n.
template <class E>
void contact_find_partners(E& e, std::size_t i) {
  using S = typename E::scalar_type;
  const typename E::vector_type n = e.pol.contact.normal(i);
  std::int64_t best[2] = {-1, -1};
  S d2[2] = {e.support2, e.support2};
  for (const index_type j : e.nl(static_cast<index_type>(i))) {
    if (j >= e.ps.n_real || !e.intact(j)) continue;
    const typename E::vector_type d = e.ps.x[j] - e.ps.x[i];
    const S r2 = d.squaredNorm(), dn = d.dot(n);
    if (dn * dn < S(0.25) * r2) continue;  // outside the cones around +-n
    const int side = dn > 0 ? 0 : 1;
    if (r2 < d2[side]) d2[side] = r2, best[side] = static_cast<std::int64_t>(j);
  }
  e.partner_plus[i] = best[0], e.partner_minus[i] = best[1];
  e.widened[i] = 0;
  e.separation[i] = best[0] >= 0 && best[1] >= 0
                        ? n.dot(e.ps.x[std::size_t(best[0])] - e.ps.x[std::size_t(best[1])])
                        : S(0);
}

/// How far an open crack's faces must first separate (along n, past their separation at
/// opening) before it may close, in units of dx: a margin over the faces' oscillation right
/// after opening, which would otherwise close and reopen the crack step after step.
inline constexpr double contact_widening = 0.01;

/// Whether open particle i closes: it may, it has both partners, they have separated by
/// `widening` dx since it opened (recorded here), and they are now closer along n than at
/// opening.
template <class E>
[[nodiscard]] bool contact_closes(E& e, std::size_t i) {
  const std::int64_t a = e.partner_plus[i], b = e.partner_minus[i];
  if (a < 0 || b < 0 || !e.pol.contact.can_close(i)) return false;
  const typename E::vector_type n = e.pol.contact.normal(i);
  const typename E::scalar_type sep = n.dot(e.ps.x[std::size_t(a)] - e.ps.x[std::size_t(b)]);
  if (sep > e.separation[i] + typename E::scalar_type(contact_widening) * e.spacing)
    e.widened[i] = 1;
  return e.widened[i] && sep < e.separation[i];
}

/// Open and close failed particles (contact): those whose trial opened them this step become
/// ghosts (stress free, at rest); open ones whose faces came back (closer than at opening)
/// close, with their moving neighbours' mean velocity and zero effective stress. Returns true
/// when any changed.
template <class E>
bool contact_transitions(E& e) {
  using V = typename E::vector_type;
  bool any = false;
  for (std::size_t i = 0; i < e.ps.n_real; ++i) {
    if (e.intact(i)) continue;
    if (e.opening[i]) {
      e.opening[i] = 0;
      E::tracker_type::clear_failed(e.ps, i);
      e.pol.contact.set_open(i, true);
      contact_find_partners(e, i);
      any = true;
    } else if (e.pol.contact.is_open(i) && contact_closes(e, i)) {
      V v = V::Zero();
      std::size_t count = 0;
      for (const index_type j : e.nl(static_cast<index_type>(i)))
        if (j < e.ps.n_real && !e.frozen(j)) v += e.ps.v[j], ++count;
      e.ps.v[i] = count ? V(v / typename E::scalar_type(count)) : v;
      // Zero effective stress: the water pressure of a water particle, nothing of a dry one.
      e.ps.p[i] = contact_pore_pressure(e, i);
      e.ps.tau[i].setZero();
      if constexpr (E::dimension == 2) e.ps.tau_zz[i] = 0;
      e.pol.contact.set_open(i, false);
      any = true;
    }
  }
  return any;
}

/// The contact model's return map on failed particle i (water: with its water pressure).
template <class E>
void contact_return(E& e, std::size_t i) {
  using S = typename E::scalar_type;
  using T = typename E::tensor_type;
  auto& ps = e.ps;
  const S pf = contact_pore_pressure(e, i);
  T s = ps.stress(i);
  S zz = 0;
  if constexpr (E::dimension == 2) zz = ps.tau_zz[i] - ps.p[i];
  if (!e.pol.contact.return_map(i, s, zz, pf)) return;
  const S p = -(s.trace() + zz) / 3;
  ps.p[i] = p;
  ps.tau[i] = s + p * T::Identity();
  if constexpr (E::dimension == 2) ps.tau_zz[i] = zz + p;
}

/// Failed particle i, its plane set: open (a ghost, with its face partners) when its trial
/// stress opens it, else the return map.
template <class E>
void contact_settle(E& e, std::size_t i) {
  if (contact_opens(e, i)) {
    E::tracker_type::clear_failed(e.ps, i);
    e.pol.contact.set_open(i, true);
    contact_find_partners(e, i);
  } else {
    contact_return(e, i);
  }
}

/// The particles that failed in the last check get their plane and the return map.
template <class E>
void contact_failed(E& e) {
  for (const index_type k : e.tracker.fresh()) {
    const std::size_t i = k;
    typename E::scalar_type zz = 0;
    if constexpr (E::dimension == 2) zz = e.ps.tau_zz[i] - e.ps.p[i];
    e.pol.contact.on_failure(i, e.ps.stress(i), zz, e.tracker.mode(i));
    contact_settle(e, i);
  }
}

}  // namespace iksph::detail
