// Particle Domain Searching (paper Sect. 4.1): wells and fractures marked through search points.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "iksph/base/particles.hpp"
#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"

namespace iksph::scene {

/// A straight fracture between two end points, m (2D). `row_spacing` > 0 (the lattice spacing
/// dx) narrows what the domain search marks (mark_domain) to one particle across the line: the
/// half-open band -dx/2 < m . (x - a) / (|m_x| + |m_y|) <= dx/2, m the line's unit normal that
/// points up (or right, for a vertical line) whichever way the segment runs: the lattice's
/// 4-connected digital line. A horizontal line marks one row wherever it lies (the row above,
/// for a line midway between two); an oblique one a staircase whose steps share an edge, so no
/// nearest-neighbour pair of intact particles straddles it. The paper's search (row_spacing 0)
/// marks two rows when the line runs midway between two, and the tip then carries almost no
/// stress (docs/fluid.md). The band does not depend on the segment's direction, so two slits
/// from a well along +x and -x take the same row: mirror images, without the couple that slits
/// one row apart at their two tips would put on the plate.
template <class Scalar = double>
struct segment {
  vector_t<Scalar, 2> a, b;
  Scalar row_spacing = 0;  ///< m; 0: every particle within the search radius (paper Sect. 4.1)
};

/// Unit normal of a segment: its direction b - a turned by +90 deg.
template <class Scalar>
[[nodiscard]] vector_t<Scalar, 2> segment_normal(const segment<Scalar>& s) {
  const vector_t<Scalar, 2> d = s.b - s.a;
  return vector_t<Scalar, 2>(-d[1], d[0]).normalized();
}

/// An injection well: a circle, m (2D).
template <class Scalar = double>
struct well {
  vector_t<Scalar, 2> centre;
  Scalar radius;
};

/// The wells and fractures of a scene. Wells and hydraulic fractures become
/// water particles, natural fractures damaged (dry) particles.
template <class Scalar = double>
struct fracture_network {
  std::vector<well<Scalar>> wells;
  std::vector<segment<Scalar>> hydraulic;
  std::vector<segment<Scalar>> natural;
};

/// What set-up marked a particle (for the characteristic loads).
enum class mark_kind : std::uint8_t { none = 0, well = 1, hydraulic = 2, natural = 3 };

/// Per-particle marks of the domain search: kind and index of the primitive.
struct domain_marks {
  std::vector<mark_kind> kind;
  std::vector<std::int32_t> index;  ///< index into wells / hydraulic / natural, -1 if none
};

/// Search points every `spacing` (< dx) along a segment, end points included.
template <class Scalar>
std::vector<vector_t<Scalar, 2>> search_points(const segment<Scalar>& s, Scalar spacing) {
  const Scalar len = (s.b - s.a).norm();
  const std::size_t n = static_cast<std::size_t>(std::ceil(len / spacing));
  std::vector<vector_t<Scalar, 2>> pts;
  for (std::size_t k = 0; k <= n; ++k)
    pts.push_back(s.a + (s.b - s.a) * (n ? Scalar(k) / Scalar(n) : Scalar(0)));
  return pts;
}

/// Search points every `spacing` around a circle.
template <class Scalar>
std::vector<vector_t<Scalar, 2>> search_points(const well<Scalar>& w, Scalar spacing) {
  const Scalar two_pi = Scalar(6.283185307179586);
  const std::size_t n =
      std::max<std::size_t>(8, static_cast<std::size_t>(std::ceil(two_pi * w.radius / spacing)));
  std::vector<vector_t<Scalar, 2>> pts;
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar t = two_pi * Scalar(k) / Scalar(n);
    pts.push_back(w.centre + w.radius * vector_t<Scalar, 2>(std::cos(t), std::sin(t)));
  }
  return pts;
}

namespace detail {

/// Whether a site lies in the band of a segment of row_spacing dx > 0 (segment): -dx/2 <
/// m . (x - a) / (|m_x| + |m_y|) <= dx/2 with m the upward normal, from `reach` before `a` to
/// `reach` past `b` along the line. The band is shifted by 1e-6 dx so that a lattice site on its
/// edge (a line midway between two rows) falls on one side whatever the round-off of its
/// coordinates.
template <class Scalar>
struct segment_band {
  segment_band(const segment<Scalar>& sg, Scalar reach)
      : a(sg.a), ab(sg.b - sg.a), dx(sg.row_spacing), len(ab.norm()), reach(reach) {
    m = segment_normal(sg);
    if (m[1] < 0 || (m[1] == 0 && m[0] < 0)) m = -m;
    l1 = m.template lpNorm<1>();
  }
  [[nodiscard]] bool operator()(const vector_t<Scalar, 2>& x) const {
    const Scalar s = m.dot(x - a) / l1 - Scalar(1e-6) * dx;
    const Scalar t = ab.dot(x - a) / len;
    return -dx / 2 < s && s <= dx / 2 && t >= -reach && t <= len + reach;
  }
  vector_t<Scalar, 2> a, ab, m;
  Scalar dx, len, reach, l1 = 1;
};

}  // namespace detail

/// Particle Domain Searching Method (paper Sect. 4.1): search points are put
/// along every primitive with spacing `point_spacing` (must be below the
/// particle spacing); every real particle within `search_radius` of a search
/// point is marked. A segment of `row_spacing` > 0 marks its band instead (segment), from
/// `search_radius` before its first end to `search_radius` past its second. Wells are also filled
/// (particles inside the circle are water too: the well holds the fluid). Wells and hydraulic
/// fractures set the particle state to water, natural fractures to damaged (a particle claimed by
/// both stays water). Throws std::invalid_argument naming the field when the particle set is empty,
/// a primitive leaves the particles' bounding box (the domain), a primitive marks no particle (it
/// lies in a hole, or the search radius is too small), a radius or spacing is not finite and
/// positive, or a segment's `row_spacing` is not finite and >= 0. Nothing is marked then.
template <class Scalar>
domain_marks mark_domain(particle_set<2, Scalar>& ps, const fracture_network<Scalar>& net,
                         Scalar search_radius, Scalar point_spacing) {
  if (!(search_radius > 0) || !std::isfinite(search_radius))
    throw std::invalid_argument("mark_domain: 'search_radius' must be finite and > 0 m");
  if (!(point_spacing > 0) || !std::isfinite(point_spacing))
    throw std::invalid_argument("mark_domain: 'point_spacing' must be finite and > 0 m");
  if (ps.n_real == 0)
    throw std::invalid_argument("mark_domain: the particle set is empty (n_real = 0)");
  for (const auto& w : net.wells)
    if (!(w.radius > 0) || !std::isfinite(w.radius) || !w.centre.allFinite())
      throw std::invalid_argument(
          "mark_domain: well 'radius' must be finite and > 0 m and its 'centre' finite");
  for (const auto* list : {&net.hydraulic, &net.natural})
    for (const auto& sg : *list)
      if (!(sg.row_spacing >= 0) || !std::isfinite(sg.row_spacing))
        throw std::invalid_argument(
            "mark_domain: a fracture's 'row_spacing' must be finite and >= 0 m (0: no band)");
  vector_t<Scalar, 2> lo = ps.x[0], hi = ps.x[0];
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    lo = lo.cwiseMin(ps.x[i]);
    hi = hi.cwiseMax(ps.x[i]);
  }
  auto inside = [&](const vector_t<Scalar, 2>& p) {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  };
  domain_marks marks{std::vector<mark_kind>(ps.n_real, mark_kind::none),
                     std::vector<std::int32_t>(ps.n_real, -1)};
  const Scalar r2 = search_radius * search_radius;
  auto mark = [&](const std::vector<vector_t<Scalar, 2>>& pts, mark_kind kind, std::int32_t idx,
                  const char* field, const segment<Scalar>* sg) {
    for (const auto& p : pts)
      if (!inside(p))
        throw std::invalid_argument(std::string("mark_domain: a point of '") + field +
                                    "' lies outside the particles' domain");
    const bool band = sg && sg->row_spacing > 0;
    std::optional<detail::segment_band<Scalar>> in_band;
    if (band) in_band.emplace(*sg, search_radius);
    bool any = false;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      bool hit = band && (*in_band)(ps.x[i]);
      if (!band)
        for (const auto& p : pts) hit = hit || (ps.x[i] - p).squaredNorm() <= r2;
      if (!hit) continue;
      any = true;
      if (marks.kind[i] != mark_kind::none && kind == mark_kind::natural) continue;
      marks.kind[i] = kind;
      marks.index[i] = idx;
    }
    if (!any && kind != mark_kind::well)  // a well also marks the particles it encloses
      throw std::invalid_argument(std::string("mark_domain: '") + field + "' " +
                                  std::to_string(idx) +
                                  " marks no particle (it lies in a hole or gap, or "
                                  "'search_radius' is below the distance to the particles)");
  };
  for (std::size_t k = 0; k < net.natural.size(); ++k)
    mark(search_points(net.natural[k], point_spacing), mark_kind::natural, std::int32_t(k),
         "natural", &net.natural[k]);
  for (std::size_t k = 0; k < net.hydraulic.size(); ++k)
    mark(search_points(net.hydraulic[k], point_spacing), mark_kind::hydraulic, std::int32_t(k),
         "hydraulic", &net.hydraulic[k]);
  for (std::size_t k = 0; k < net.wells.size(); ++k) {
    const auto& w = net.wells[k];
    mark(search_points(w, point_spacing), mark_kind::well, std::int32_t(k), "wells", nullptr);
    for (std::size_t i = 0; i < ps.n_real; ++i)
      if ((ps.x[i] - w.centre).squaredNorm() <= w.radius * w.radius) {
        marks.kind[i] = mark_kind::well;
        marks.index[i] = std::int32_t(k);
      }
  }
  for (std::size_t k = 0; k < net.wells.size(); ++k) {
    bool any = false;
    for (std::size_t i = 0; i < ps.n_real && !any; ++i)
      any = marks.kind[i] == mark_kind::well && marks.index[i] == std::int32_t(k);
    if (!any)
      throw std::invalid_argument("mark_domain: 'wells' " + std::to_string(k) +
                                  " marks no particle (it lies in a hole or gap)");
  }
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (marks.kind[i] == mark_kind::none) continue;
    ps.state[i] = static_cast<std::uint8_t>(
        marks.kind[i] == mark_kind::natural ? particle_state::damaged : particle_state::water);
  }
  return marks;
}

}  // namespace iksph::scene
