// Crack tips that grow at the rock's toughness (issue #15 item 4, #17): a propagation rule read
// from the crack's opening, beside the fracture criterion. A local strength criterion breaks the
// particle ahead of a tip when its stress reaches sigma_t; at a spacing dx that stress is
// K / sqrt(2 pi dx) plus the far field, so the tip's effective toughness is
// K_eff ~ sigma_t sqrt(dx) (it falls by sqrt(2) as dx halves) and rises with the confinement.
// The opening behind a tip follows LEFM whatever the spacing, w(r) = (8 K / E') sqrt(r / (2 pi)),
// so reading K from it gives a tip that grows at K_Ic: the energy release rate G = K^2 / E'
// reaches G_c (Irwin), the rule the "energy-based" alternative asks for.
//
// The rule (core/stepper.hpp calls it when the contact model has a tip toughness, e.g.
// coulomb_contact::set_tip_toughness): an open crack particle j (failed, with both face
// partners, not a well's cavity) ends its crack when its failed neighbours within 1.5 dx all lie
// behind it: none within 50 deg of the forward direction f (the opposite of their mean
// direction, in j's crack plane; reference positions x0). Its tip's K is read from the openings
// of the three crack particles behind it (tip_stress_intensity). When K >= K_Ic, of the intact
// real neighbours ahead of j (within 1.5 dx, on the forward side, within 50 deg of j's crack
// plane) the one with the largest normal stress on the plane it would get fails in tension (the
// maximum tangential stress rule): one particle per crack end and step, and the crack turns
// towards it. Its crack plane is the parent's continued to it (not the plane of its principal
// stress, which ahead of a tip under a far field with sigma_xx > sigma_yy lies across the crack:
// its face partners would then be the crack's own particles and the tip would stall, as a first
// version did on A1). A well wall has no crack particles, so it is judged by the fracture
// criterion only; the criterion still judges every particle, tips included.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"
#include "iksph/core/contact_pass.hpp"
#include "iksph/core/network_volume.hpp"

namespace iksph::detail {

/// A contact model whose crack tips may grow at a toughness (coulomb_contact).
template <class C>
concept has_tip_toughness = requires(const C& c) {
  { c.tip_toughness() } -> std::convertible_to<double>;
  { c.plane_modulus() } -> std::convertible_to<double>;
};

/// The rule's reach (1.5 spacings) and cone (50 deg): cos and tan of the half-angle.
inline constexpr double tip_reach = 1.5, tip_cone_cos = 0.6427876096865393,
                        tip_cone_tan = 1.19175359259421;

/// The squared reach of the rule in m^2, with a margin for round-off of the lattice.
template <class E>
[[nodiscard]] typename E::scalar_type tip_reach2(const E& e) {
  using S = typename E::scalar_type;
  return S(tip_reach * tip_reach) * e.spacing * e.spacing * (1 + S(1e-6));
}

/// Whether particle m counts as crack behind a tip: failed and not a cavity (open or closed).
template <class E>
[[nodiscard]] bool tip_failed(const E& e, std::size_t m) {
  if (m >= e.ps.n_real || e.intact(m)) return false;
  if constexpr (has_cavities<typename E::contact_type>)
    if (e.pol.contact.is_cavity(m)) return false;
  return true;
}

/// Whether particle j is a crack particle whose opening the tip rule reads: failed, open, not a
/// cavity, with both face partners.
template <class E>
[[nodiscard]] bool tip_crack_particle(const E& e, std::size_t j) {
  return tip_failed(e, j) && e.pol.contact.is_open(j) && e.partner_plus[j] >= 0 &&
         e.partner_minus[j] >= 0;
}

/// The stress intensity at the tip ahead of crack end j, whose crack runs from j along -f (f:
/// unit, in j's crack plane), Pa m^0.5: the openings w_q of the open crack particles q = 1, 2, 3
/// behind j (each the failed neighbour of the one before that lies furthest along -f, within
/// 50 deg of it) at r_q = f . (x0_j - x0_q) + dx / 2 from the tip (taken half a spacing beyond
/// j) fitted to LEFM's w = (8 K / E') sqrt(r / (2 pi)) by least squares, w = A sqrt(r). The end
/// particle itself is left out: the intact particles ahead stretch its faces (measured on the
/// KGD notch at a0/dx 10: 1.34 times Sneddon's opening there, 0.91-0.97 one to five particles
/// back). Measured on the KGD crack at a0/dx 10: within 1% of (p - sigma_h) sqrt(pi l) once
/// l >= 16 dx; 0.86 of it at the notch (l = 10 dx), where the LEFM asymptote overestimates a
/// short crack's opening (Sneddon: w^2 = (8 K / E')^2 r (1 - r / (2 l)) / (2 pi)). 0 when no
/// particle behind j is open with both face partners.
template <class E>
[[nodiscard]] typename E::scalar_type tip_stress_intensity(const E& e, std::size_t j,
                                                           const typename E::vector_type& f) {
  using S = typename E::scalar_type;
  using V = typename E::vector_type;
  const auto& ps = e.ps;
  const S reach2 = tip_reach2(e), cos50 = S(tip_cone_cos);
  S num = 0, den = 0;
  std::size_t prev = j;
  for (int q = 1; q <= 3; ++q) {
    std::int64_t next = -1;
    S best = cos50;
    for (const index_type m : e.nl(static_cast<index_type>(prev))) {
      if (m == prev || m == j || !tip_failed(e, m)) continue;
      const V d = ps.x0[m] - ps.x0[prev];
      const S r2 = d.squaredNorm();
      if (r2 > reach2 || !(r2 > 0)) continue;
      const S c = -d.dot(f) / std::sqrt(r2);
      if (c > best) best = c, next = static_cast<std::int64_t>(m);
    }
    if (next < 0) break;
    prev = std::size_t(next);
    if (!tip_crack_particle(e, prev)) continue;  // closed or without partners: no opening
    const S r = f.dot(ps.x0[j] - ps.x0[prev]) + e.spacing / 2;
    const S w = crack_opening(e, prev, std::size_t(e.partner_plus[prev]),
                              std::size_t(e.partner_minus[prev]));
    num += w * std::sqrt(r), den += r;
  }
  if (!(den > 0)) return 0;
  return S(e.pol.contact.plane_modulus()) * (num / den) * std::sqrt(2 * S(3.14159265358979323846)) /
         8;
}

/// The plane of a crack continued from its end along the unit direction d: the parent's unit
/// normal n with its component along d removed (n itself when d lies along n).
template <class V>
[[nodiscard]] V continued_plane(const V& n, const V& d) {
  const V m = n - n.dot(d) * d;
  return m.norm() > 1e-6 ? V(m.normalized()) : n;
}

/// The intact particles that the tip rule breaks this step (file comment), each with the plane
/// of its crack: the parent crack's, continued from its end j to it (j's normal with its
/// component along x0_i - x0_j removed). Sorted by particle, one entry per particle (the first
/// end's when two ends pick the same). Serial: deterministic.
template <class E>
[[nodiscard]] std::vector<std::pair<index_type, typename E::vector_type>> tip_verdicts(const E& e) {
  using S = typename E::scalar_type;
  using V = typename E::vector_type;
  const S k_ic = S(e.pol.contact.tip_toughness());
  const S reach2 = tip_reach2(e), cos50 = S(tip_cone_cos), tan50 = S(tip_cone_tan);
  const auto& ps = e.ps;
  std::vector<std::pair<index_type, V>> marks;
  for (std::size_t j = 0; j < ps.n_real; ++j) {
    if (!tip_crack_particle(e, j)) continue;
    const V n = e.pol.contact.normal(j);
    // The crack runs back from j along the mean direction of its failed neighbours; forward is
    // the opposite, in j's crack plane.
    V back = V::Zero();
    for (const index_type m : e.nl(static_cast<index_type>(j))) {
      if (m == j || !tip_failed(e, m)) continue;
      const V d = ps.x0[m] - ps.x0[j];
      if (d.squaredNorm() <= reach2) back += d.normalized();
    }
    V f = -(back - back.dot(n) * n);
    if (!(f.norm() > S(1e-6))) continue;  // no crack behind j, or only across it
    f.normalize();
    // j ends its crack: no failed neighbour within 50 deg of f.
    bool end = true;
    for (const index_type m : e.nl(static_cast<index_type>(j))) {
      if (m == j || !tip_failed(e, m)) continue;
      const V d = ps.x0[m] - ps.x0[j];
      const S r2 = d.squaredNorm();
      if (r2 <= reach2 && d.dot(f) > cos50 * std::sqrt(r2)) {
        end = false;
        break;
      }
    }
    if (!end) continue;
    const S k = tip_stress_intensity(e, j, f);
    if (!(k >= k_ic)) continue;
    // Of the intact neighbours ahead (within 1.5 dx, within 50 deg of j's crack plane, on the
    // forward side), the one with the largest normal stress on the plane it would get fails
    // (the maximum tangential stress rule, Erdogan and Sih: the crack grows where the stress
    // opening its continued plane is largest). Ties go to the one most nearly straight ahead.
    std::int64_t best = -1;
    S best_s = 0, best_align = 0;
    V best_m = n;
    for (const index_type i : e.nl(static_cast<index_type>(j))) {
      if (i >= ps.n_real || !e.intact(i)) continue;
      const V d = ps.x0[i] - ps.x0[j];
      const S r2 = d.squaredNorm();
      if (r2 > reach2 || !(d.dot(f) > 0)) continue;
      const S dn = n.dot(d), dp = (d - dn * n).norm();
      if (!(dp > 0) || std::abs(dn) > tan50 * dp) continue;
      const S r = std::sqrt(r2);
      const V m = continued_plane(n, V(d / r));
      const S sn = m.dot(ps.stress(i) * m);
      const S align = d.dot(f) / r;
      if (best < 0 || sn > best_s || (sn == best_s && align > best_align))
        best = static_cast<std::int64_t>(i), best_s = sn, best_align = align, best_m = m;
    }
    if (best < 0) continue;
    marks.emplace_back(static_cast<index_type>(best), best_m);
  }
  std::stable_sort(marks.begin(), marks.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  marks.erase(std::unique(marks.begin(), marks.end(),
                          [](const auto& a, const auto& b) { return a.first == b.first; }),
              marks.end());
  return marks;
}

/// The tip rule's step (core/stepper.hpp, after the weak planes; contact models with a tip
/// toughness > 0): the particles tip_verdicts picks fail in tension, are logged and flooded as
/// the criterion's failures are (`flood_radius`, m; `pressure`, Pa, logged), and take the
/// parent crack's plane. Returns true when any state changed.
template <class E>
bool tip_pass(E& e, typename E::scalar_type flood_radius, typename E::scalar_type pressure) {
  if (!(e.pol.contact.tip_toughness() > 0)) return false;
  const auto marks = tip_verdicts(e);
  if (marks.empty()) return false;
  const bool changed =
      e.tracker.check_marked(e.ps, e.nl, e.pol.discrimination, flood_radius, e.step + 1, e.t,
                             pressure, [&marks](std::vector<std::uint8_t>& modes) {
                               for (const auto& mk : marks)
                                 modes[mk.first] = static_cast<std::uint8_t>(failure_mode::tensile);
                             });
  for (const index_type i : e.tracker.fresh()) {
    const auto it = std::lower_bound(marks.begin(), marks.end(), i,
                                     [](const auto& mk, index_type k) { return mk.first < k; });
    e.pol.contact.set_crack_plane(e.ps.n_real, i, it->second);
    contact_settle(e, i);
  }
  return changed;
}

}  // namespace iksph::detail
