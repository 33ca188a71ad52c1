// Interaction modes of a hydraulic-natural fracture run read from the geometry of the new cracks,
// per fracture and per tip, in a time window (issue #16 item 3; docs/modes.md). The booleans of
// analyse_interaction (characteristic_loads.hpp) follow from this report through summarise_modes
// (analysis/mode_report.hpp, with the report's types).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

#include "iksph/analysis/characteristic_loads.hpp"
#include "iksph/analysis/mode_report.hpp"
#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"
#include "iksph/scene/fracture_network.hpp"

namespace iksph {

namespace detail {
/// Whether the open segments pq and ab cross (touching at an end point counts).
template <class Scalar>
bool segments_cross(const vector_t<Scalar, 2>& p, const vector_t<Scalar, 2>& q,
                    const vector_t<Scalar, 2>& a, const vector_t<Scalar, 2>& b) {
  auto cross = [](const vector_t<Scalar, 2>& u, const vector_t<Scalar, 2>& v) {
    return u[0] * v[1] - u[1] * v[0];
  };
  const Scalar d1 = cross(b - a, p - a), d2 = cross(b - a, q - a);
  const Scalar d3 = cross(q - p, a - p), d4 = cross(q - p, b - p);
  return d1 * d2 <= 0 && d3 * d4 <= 0 && (d1 != 0 || d2 != 0);
}

/// Union-find root with path halving.
inline std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// Arms at `tip` (outward unit `out`) among `pts` (see nf_modes::tip_arms).
template <class Scalar>
std::size_t count_arms(const std::vector<vector_t<Scalar, 2>>& pts, const vector_t<Scalar, 2>& tip,
                       const vector_t<Scalar, 2>& out, Scalar r_in, Scalar r_out, Scalar link) {
  std::vector<vector_t<Scalar, 2>> ring;
  for (const auto& p : pts) {
    const Scalar r = (p - tip).norm();
    if (r >= r_in && r <= r_out && (p - tip).dot(out) >= 0) ring.push_back(p);
  }
  std::vector<std::size_t> parent(ring.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (std::size_t i = 0; i < ring.size(); ++i)
    for (std::size_t j = i + 1; j < ring.size(); ++j)
      if ((ring[i] - ring[j]).norm() <= link) parent[find_root(parent, i)] = find_root(parent, j);
  std::vector<Scalar> lo(ring.size(), std::numeric_limits<Scalar>::max()), hi(ring.size(), 0);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const std::size_t c = find_root(parent, i);
    const Scalar r = (ring[i] - tip).norm();
    lo[c] = std::min(lo[c], r);
    hi[c] = std::max(hi[c], r);
  }
  std::size_t arms = 0;
  for (std::size_t i = 0; i < ring.size(); ++i)
    arms += find_root(parent, i) == i && lo[i] <= r_in + link && hi[i] >= r_out - link;
  return arms;
}
}  // namespace detail

/// Mean opening and slip of each NF from the current positions `x` and the set-up positions `x0`
/// (the first x0.size() entries of x): the particles whose set-up position projects inside the
/// NF's span and lies within `band` dx of its line (not on it) form the + face (on the side of
/// the normal n = (-t_y, t_x), t the unit tangent a -> b) and the - face (1e-6 dx tolerance on
/// the limits); with u = x - x0 the mean displacements of the faces, aperture = (u+ - u-).n and
/// slip = (u+ - u-).t, m. A face
/// without particles gives zeros (see n_plus, n_minus). Throws std::invalid_argument when x is
/// shorter than x0 or dx is not positive.
template <class Scalar>
std::vector<nf_face_measure<Scalar>> measure_nf_faces(
    const std::vector<vector_t<Scalar, 2>>& x, const std::vector<vector_t<Scalar, 2>>& x0,
    const scene::fracture_network<Scalar>& network, Scalar dx, Scalar band = 2) {
  if (x.size() < x0.size())
    throw std::invalid_argument("measure_nf_faces: 'x' is shorter than 'x0'");
  if (!(dx > 0)) throw std::invalid_argument("measure_nf_faces: 'dx' must be > 0 m");
  std::vector<nf_face_measure<Scalar>> out(network.natural.size());
  for (std::size_t k = 0; k < network.natural.size(); ++k) {
    const auto& s = network.natural[k];
    const Scalar len = (s.b - s.a).norm();
    if (!(len > 0)) continue;
    const vector_t<Scalar, 2> t = (s.b - s.a) / len, n(-t[1], t[0]);
    const Scalar tol = Scalar(1e-6) * dx;  // rounding of lattice positions
    vector_t<Scalar, 2> up = vector_t<Scalar, 2>::Zero(), um = vector_t<Scalar, 2>::Zero();
    auto& m = out[k];
    for (std::size_t i = 0; i < x0.size(); ++i) {
      const Scalar along = (x0[i] - s.a).dot(t), off = (x0[i] - s.a).dot(n);
      if (along < -tol || along > len + tol || std::abs(off) > band * dx + tol ||
          std::abs(off) < tol)
        continue;
      (off > 0 ? up : um) += x[i] - x0[i];
      ++(off > 0 ? m.n_plus : m.n_minus);
    }
    if (m.n_plus == 0 || m.n_minus == 0) continue;
    const vector_t<Scalar, 2> jump = up / Scalar(m.n_plus) - um / Scalar(m.n_minus);
    m.aperture = jump.dot(n);
    m.slip = jump.dot(t);
  }
  return out;
}

/// Classifies the modes of a run from its event log `events` (fracture_event<Scalar, 2>, e.g.
/// stepper::events()), the set-up positions `x0` and marks (scene::mark_domain), the `network`
/// and the spacing `dx`, m. Only events with first_step <= step <= last_step are read; failures
/// of marked particles are ignored; a particle counts once (its first failure); wetted events
/// count whatever their step (the balance excludes failures only). `faces` (one per NF, optional,
/// e.g. from measure_nf_faces) decides dilated and slipped. The definitions are on the fields of
/// mode_report, nf_modes and crack. Throws std::invalid_argument when dx is not positive or the
/// marks do not match x0.
template <class Scalar, class Events>
mode_report<Scalar> classify_modes(const Events& events, const std::vector<vector_t<Scalar, 2>>& x0,
                                   const scene::domain_marks& marks,
                                   const scene::fracture_network<Scalar>& network, Scalar dx,
                                   const mode_options<Scalar>& opt = {},
                                   const std::vector<nf_face_measure<Scalar>>& faces = {}) {
  using vec = vector_t<Scalar, 2>;
  if (!(dx > 0)) throw std::invalid_argument("classify_modes: 'dx' must be > 0 m");
  if (marks.kind.size() != x0.size() || marks.index.size() != x0.size())
    throw std::invalid_argument("classify_modes: 'marks' and 'x0' differ in size");
  const std::size_t n = x0.size();
  const Scalar link = opt.link_radius * dx, root_r = opt.root_radius * dx;
  const Scalar min_len = opt.min_crack_length * dx - Scalar(1e-3) * dx;  // rounding tolerance
  mode_report<Scalar> rep;
  rep.hydraulic.resize(network.hydraulic.size());
  rep.natural.resize(network.natural.size());
  auto stamp = [](const auto& e) {
    return mode_stamp<Scalar>{e.step, Scalar(e.time), Scalar(e.pressure), std::size_t(e.particle)};
  };
  auto earlier = [](std::optional<mode_stamp<Scalar>>& slot, const mode_stamp<Scalar>& s) {
    if (!slot || s.step < slot->step) slot = s;
  };

  // New failures, one per particle, in order of step (log order within a step).
  std::vector<mode_stamp<Scalar>> fail;
  std::vector<char> seen(n, 0);
  for (const auto& e : events) {
    const std::size_t i = e.particle;
    if (e.step < opt.first_step || e.step > opt.last_step || i >= n) continue;
    if (e.kind == event_kind::wetted) {
      if (marks.kind[i] == scene::mark_kind::natural && marks.index[i] >= 0 &&
          std::size_t(marks.index[i]) < rep.natural.size())
        earlier(rep.natural[std::size_t(marks.index[i])].reached, stamp(e));
      continue;
    }
    if (marks.kind[i] != scene::mark_kind::none || seen[i]) continue;
    seen[i] = 1;
    if (e.step <= opt.balance_steps) {
      ++rep.balance_failures;
      continue;
    }
    fail.push_back(stamp(e));
  }
  std::stable_sort(fail.begin(), fail.end(),
                   [](const auto& a, const auto& b) { return a.step < b.step; });
  rep.new_failures = fail.size();

  // Runaway: the running maximum pressure rises too little over runaway_window failures.
  if (opt.runaway_window > 0) {
    std::vector<Scalar> p_max(fail.size());
    for (std::size_t k = 0; k < fail.size(); ++k)
      p_max[k] = std::max(fail[k].pressure, k ? p_max[k - 1] : fail[k].pressure);
    const std::size_t w = opt.runaway_window;
    for (std::size_t k = w - 1; k < fail.size() && !rep.runaway; ++k)
      if ((p_max[k] - p_max[k + 1 - w]) * Scalar(1e-6) * opt.runaway_rate < Scalar(w))
        rep.runaway = fail[k];
  }

  // Cracks: components of the failures linked within link_radius, not across an NF.
  std::vector<std::size_t> parent(fail.size()), by_x(fail.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  std::iota(by_x.begin(), by_x.end(), std::size_t(0));
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) {
    return x0[fail[a].particle][0] < x0[fail[b].particle][0];
  });
  for (std::size_t u = 0; u < by_x.size(); ++u) {
    const vec& p = x0[fail[by_x[u]].particle];
    for (std::size_t v = u + 1; v < by_x.size(); ++v) {
      const vec& q = x0[fail[by_x[v]].particle];
      if (q[0] - p[0] > link) break;
      if ((q - p).norm() > link) continue;
      bool blocked = false;
      for (const auto& s : network.natural)
        blocked = blocked || detail::segments_cross<Scalar>(p, q, s.a, s.b);
      if (!blocked) parent[detail::find_root(parent, by_x[u])] = detail::find_root(parent, by_x[v]);
    }
  }
  std::vector<std::size_t> slot(fail.size(), std::numeric_limits<std::size_t>::max());
  std::vector<crack<Scalar>> all;
  for (std::size_t k = 0; k < fail.size(); ++k) {
    const std::size_t c = detail::find_root(parent, k);
    if (slot[c] == std::numeric_limits<std::size_t>::max()) {
      slot[c] = all.size();
      all.push_back(crack<Scalar>{});
      all.back().first = fail[k];
    }
    all[slot[c]].particles.push_back(fail[k].particle);
  }
  for (auto& c : all) {
    for (std::size_t a = 0; a < c.particles.size(); ++a)
      for (std::size_t b = a + 1; b < c.particles.size(); ++b)
        c.length = std::max(c.length, (x0[c.particles[a]] - x0[c.particles[b]]).norm());
    if (c.length >= min_len) rep.cracks.push_back(std::move(c));
  }

  // Geometry: HF tips and directions (away from the nearest well), NF intersections.
  struct hf_geom {
    vec root, tip, dir;
  };
  std::vector<hf_geom> hf;
  for (const auto& s : network.hydraulic) {
    Scalar da = std::numeric_limits<Scalar>::max(), db = da;
    for (const auto& w : network.wells) {
      da = std::min(da, (s.a - w.centre).norm());
      db = std::min(db, (s.b - w.centre).norm());
    }
    const vec root = da <= db ? s.a : s.b, tip = da <= db ? s.b : s.a;
    const Scalar len = (tip - root).norm();
    hf.push_back({root, tip, len > 0 ? vec((tip - root) / len) : vec::Zero()});
  }
  std::vector<vec> hf_dir_at(network.natural.size(), vec::Zero());
  std::vector<std::vector<vec>> band(network.natural.size());
  for (std::size_t i = 0; i < n; ++i)
    if (marks.kind[i] == scene::mark_kind::natural && marks.index[i] >= 0 &&
        std::size_t(marks.index[i]) < band.size())
      band[std::size_t(marks.index[i])].push_back(x0[i]);
  for (std::size_t k = 0; k < network.natural.size(); ++k) {
    const auto& s = network.natural[k];
    Scalar best = std::numeric_limits<Scalar>::max();
    for (const auto& h : hf) {
      // root + r dir = a + u (b - a), r >= 0, 0 <= u <= 1.
      const vec e = s.b - s.a, g = s.a - h.root;
      const Scalar det = h.dir[0] * (-e[1]) - h.dir[1] * (-e[0]);
      if (std::abs(det) < Scalar(1e-12) * e.norm()) continue;
      const Scalar r = (g[0] * (-e[1]) - g[1] * (-e[0])) / det;
      const Scalar u = (h.dir[0] * g[1] - h.dir[1] * g[0]) / det;
      if (r < 0 || u < 0 || u > 1 || r >= best) continue;
      best = r;
      rep.natural[k].intersection = vec(h.root + r * h.dir);
      hf_dir_at[k] = h.dir;
    }
  }
  auto nf_distance = [&](const vec& p, std::size_t k) {
    Scalar d = detail::distance_to_segment(p, network.natural[k]);
    for (const auto& q : band[k]) d = std::min(d, (p - q).norm());
    return d;
  };
  auto far_side = [&](const vec& p, std::size_t k) {
    const auto& s = network.natural[k];
    const vec nrm(-(s.b - s.a)[1], (s.b - s.a)[0]);
    return (p - s.a).dot(nrm) * hf_dir_at[k].dot(nrm) > 0;
  };

  // Roots, in the order of crack_root.
  for (auto& c : rep.cracks) {
    const vec& r = x0[c.first.particle];
    auto set = [&](crack_root kind, std::size_t idx) {
      c.root = kind;
      c.root_index = std::int32_t(idx);
    };
    for (std::size_t w = 0; w < network.wells.size() && c.root == crack_root::other; ++w)
      if ((r - network.wells[w].centre).norm() <= network.wells[w].radius + root_r)
        set(crack_root::well, w);
    for (std::size_t h = 0; h < hf.size() && c.root == crack_root::other; ++h)
      if ((r - hf[h].tip).norm() <= root_r) set(crack_root::hf_tip, h);
    for (std::size_t k = 0; k < network.natural.size() && c.root == crack_root::other; ++k)
      for (int t = 0; t < 2 && c.root == crack_root::other; ++t)
        if ((r - (t ? network.natural[k].b : network.natural[k].a)).norm() <= root_r) {
          set(crack_root::nf_tip, k);
          c.tip = t;
        }
    for (std::size_t k = 0; k < network.natural.size() && c.root == crack_root::other; ++k)
      if (rep.natural[k].intersection && (r - *rep.natural[k].intersection).norm() <= root_r)
        set(crack_root::nf_intersection, k);
    for (std::size_t k = 0; k < network.natural.size() && c.root == crack_root::other; ++k)
      if (detail::distance_to_segment(r, network.natural[k]) <= root_r)
        set(crack_root::nf_along, k);
    if (c.root_index >= 0 && c.root >= crack_root::nf_tip)
      c.far_side = far_side(r, std::size_t(c.root_index));
  }

  // Per HF tip, per NF.
  const Scalar r_out = root_r + opt.branch_ring * dx;
  for (std::size_t ci = 0; ci < rep.cracks.size(); ++ci) {
    const auto& c = rep.cracks[ci];
    const auto idx = std::size_t(c.root_index);
    if (c.root == crack_root::well || c.root == crack_root::hf_tip) {
      earlier(rep.hf_initiation, c.first);
      if (c.root == crack_root::hf_tip) earlier(rep.hydraulic[idx].initiation, c.first);
      for (std::size_t k = 0; k < network.natural.size(); ++k)
        for (std::size_t m = 0; m < c.particles.size(); ++m)
          if (nf_distance(x0[c.particles[m]], k) <= opt.touch_radius * dx) {
            // The first member to come close: its own failure event.
            const auto it = std::find_if(fail.begin(), fail.end(), [&](const auto& f) {
              return f.particle == c.particles[m];
            });
            earlier(rep.natural[k].reached, *it);
            break;
          }
      continue;
    }
    if (c.root == crack_root::other) continue;
    auto& nf = rep.natural[idx];
    earlier(nf.initiation, c.first);
    if (c.root == crack_root::nf_along) nf.offset_cracks.push_back(ci);
    if (c.root == crack_root::nf_tip) {
      const bool fresh = std::none_of(nf.activated_tips.begin(), nf.activated_tips.end(),
                                      [&](const auto& a) { return a.tip == c.tip; });
      if (fresh) nf.activated_tips.push_back({c.tip, c.first});
    }
    if (c.root == crack_root::nf_intersection && c.far_side) {
      const vec& P = *nf.intersection;
      vec f = P;
      for (const auto i : c.particles)
        if ((x0[i] - P).norm() > (f - P).norm()) f = x0[i];
      const Scalar reach = (f - P).norm();
      if (reach >= min_len && (f - P).dot(hf_dir_at[idx]) >= reach * std::cos(opt.crossing_cone))
        earlier(nf.crossed, c.first);
    }
  }
  auto members_rooted = [&](crack_root kind, std::size_t idx, int tip) {
    std::vector<vec> pts;
    for (const auto& c : rep.cracks)
      if (c.root == kind && c.root_index == std::int32_t(idx) && c.tip == tip)
        for (const auto i : c.particles) pts.push_back(x0[i]);
    return pts;
  };
  for (std::size_t h = 0; h < hf.size(); ++h)
    rep.hydraulic[h].arms = detail::count_arms(members_rooted(crack_root::hf_tip, h, -1), hf[h].tip,
                                               hf[h].dir, root_r, r_out, link);
  for (std::size_t k = 0; k < network.natural.size(); ++k) {
    auto& nf = rep.natural[k];
    const auto& s = network.natural[k];
    for (int t = 0; t < 2; ++t) {
      const vec tip = t ? s.b : s.a, other = t ? s.a : s.b;
      const vec out = (tip - other).norm() > 0 ? vec((tip - other).normalized()) : vec::Zero();
      nf.tip_arms[std::size_t(t)] = detail::count_arms(members_rooted(crack_root::nf_tip, k, t),
                                                       tip, out, root_r, r_out, link);
    }
    nf.branches = std::max(nf.tip_arms[0], nf.tip_arms[1]);
    std::stable_sort(nf.activated_tips.begin(), nf.activated_tips.end(),
                     [](const auto& a, const auto& b) { return a.at.step < b.at.step; });
    nf.arrested = nf.reached.has_value() && !nf.crossed.has_value();
    if (k < faces.size()) {
      nf.dilated = faces[k].aperture > opt.aperture_threshold * dx;
      nf.slipped = std::abs(faces[k].slip) > opt.slip_threshold * dx;
    }
  }
  return rep;
}

}  // namespace iksph
