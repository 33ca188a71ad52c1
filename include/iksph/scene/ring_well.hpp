// Body-fitted wells: concentric rings of particles around a circular well, blended into a square
// lattice (a smooth wall instead of the lattice's staircase, whose corners concentrate the hoop
// stress by up to +52%).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string>

#include "iksph/base/particles.hpp"
#include "iksph/base/types.hpp"

namespace iksph::scene {

/// The default extent of a ring well's ring region, in well radii (hfnf_model::ring_extent).
inline constexpr double default_ring_extent = 3;

/// Adds one ring of radius r (m) around `centre` to `ps`: n particles, n the multiple of 4 that
/// spaces them closest to dx (at least 4), the first on the +x axis, each of mass rho0 times its
/// cell area dx * 2 pi r / n (so a ring of spacing dx carries the area of the annulus
/// [r - dx/2, r + dx/2]). Boundary particles when `boundary` (added after every real one).
/// Returns n. Throws std::invalid_argument unless r, dx and rho0 are finite and > 0.
template <class Scalar>
std::size_t add_ring(particle_set<2, Scalar>& ps, const vector_t<Scalar, 2>& centre, Scalar r,
                     Scalar dx, Scalar rho0, bool boundary = false) {
  if (!(r > 0) || !std::isfinite(r) || !(dx > 0) || !std::isfinite(dx) || !(rho0 > 0) ||
      !std::isfinite(rho0))
    throw std::invalid_argument("add_ring: 'r', 'dx' and 'rho0' must be finite and > 0");
  const Scalar pi = std::numbers::pi_v<Scalar>;
  const int n = std::max(4, 4 * static_cast<int>(std::lround(2 * pi * r / (4 * dx))));
  const Scalar m = rho0 * dx * 2 * pi * r / Scalar(n);
  for (int j = 0; j < n; ++j) {
    const Scalar t = 2 * pi * Scalar(j) / Scalar(n);
    ps.add(centre + vector_t<Scalar, 2>(r * std::cos(t), r * std::sin(t)), m, rho0, boundary);
  }
  return static_cast<std::size_t>(n);
}

/// The rings of a body-fitted well of radius a at spacing dx: `solid_rings` solid rings at
/// r = a + (k + 1/2) dx (k < solid_rings), so the ring region is the annulus a <= r < outer()
/// with outer() = a + solid_rings dx; inside the well, water rings at r = a - (k + 1/2) dx while
/// r > 0.75 dx, and one particle at the centre (mass rho0 dx^2).
template <class Scalar = double>
struct ring_well {
  vector_t<Scalar, 2> centre = vector_t<Scalar, 2>::Zero();  ///< m
  Scalar radius = 0;                                         ///< a, m
  Scalar dx = 0;                                             ///< ring spacing, m
  int solid_rings = 0;                                       ///< rings outside the wall

  /// Outer radius of the ring region, a + solid_rings dx, m: a lattice blended with the rings
  /// leaves out its sites at r < outer() (make_block's holes), whose cells cover, on average,
  /// the disc of that radius.
  [[nodiscard]] Scalar outer() const { return radius + Scalar(solid_rings) * dx; }

  /// The ring count that takes the ring region out to `extent` well radii (outer() closest to
  /// extent * a, at least `min_rings`).
  [[nodiscard]] static int rings_for(Scalar a, Scalar dx, Scalar extent, int min_rings = 2) {
    return std::max(min_rings, static_cast<int>(std::lround((extent - 1) * a / dx)));
  }

  /// Throws std::invalid_argument naming the field: radius and dx finite and > 0, radius >= dx/2,
  /// solid_rings in [1, 100000], centre finite.
  void validate() const {
    if (!(radius > 0) || !std::isfinite(radius))
      throw std::invalid_argument("ring_well: 'radius' must be finite and > 0 m");
    if (!(dx > 0) || !std::isfinite(dx))
      throw std::invalid_argument("ring_well: 'dx' must be finite and > 0 m");
    if (radius < dx / 2) throw std::invalid_argument("ring_well: 'radius' must be >= dx / 2");
    if (solid_rings < 1 || solid_rings > 100000)
      throw std::invalid_argument("ring_well: 'solid_rings' must lie in [1, 100000]");
    if (!centre.allFinite()) throw std::invalid_argument("ring_well: 'centre' must be finite");
  }
};

/// Where add_ring_well put a well's particles (indices into the particle set).
struct ring_well_range {
  std::size_t solid_begin = 0, solid_end = 0;  ///< the solid rings, innermost first
  std::size_t water_begin = 0,
              water_end = 0;  ///< the water rings, outermost first, then the centre
};

/// Adds the rings of `w` to `ps` as real particles at density rho0 (solid rings first, then the
/// water rings and the centre particle), all intact (state 0: the caller, e.g. mark_domain, makes
/// the inner ones water). Throws what ring_well::validate throws.
template <class Scalar>
ring_well_range add_ring_well(particle_set<2, Scalar>& ps, const ring_well<Scalar>& w,
                              Scalar rho0) {
  w.validate();
  ring_well_range out;
  out.solid_begin = ps.size();
  for (int k = 0; k < w.solid_rings; ++k)
    add_ring(ps, w.centre, w.radius + (Scalar(k) + Scalar(0.5)) * w.dx, w.dx, rho0);
  out.solid_end = out.water_begin = ps.size();
  for (Scalar r = w.radius - Scalar(0.5) * w.dx; r > Scalar(0.75) * w.dx; r -= w.dx)
    add_ring(ps, w.centre, r, w.dx, rho0);
  ps.add(w.centre, rho0 * w.dx * w.dx, rho0);
  out.water_end = ps.size();
  return out;
}

}  // namespace iksph::scene
