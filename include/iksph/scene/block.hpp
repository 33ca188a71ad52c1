// Scene building: lattice blocks with circular holes, confining layers, initial stress.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "iksph/analytic/kirsch.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/types.hpp"
#include "iksph/boundary/stress_layer.hpp"

namespace iksph::scene {

/// Axis-aligned rectangle (2D) or box (3D), m.
template <int Dim, class Scalar = double>
struct box {
  vector_t<Scalar, Dim> lo, hi;
};

/// A circular hole (2D) or a cylindrical hole along z (3D), m.
template <int Dim, class Scalar = double>
struct circular_hole {
  vector_t<Scalar, Dim> centre;
  Scalar radius;
};

/// Sides of a box, combinable as a bit mask.
enum side : unsigned {
  x_lo = 1u,
  x_hi = 2u,
  y_lo = 4u,
  y_hi = 8u,
  z_lo = 16u,
  z_hi = 32u,
  all_sides = 63u,
};

/// Particles on a square (2D) or cubic (3D) lattice of spacing dx filling a
/// box, sites at lo + (k + 1/2) dx, with the sites inside holes left out.
template <int Dim, class Scalar = double>
struct lattice_block {
  box<Dim, Scalar> domain;
  Scalar dx = 0;
  std::array<std::int64_t, Dim> cells{};
  particle_set<Dim, Scalar> particles;
  std::vector<std::int64_t> site;  ///< lattice site -> particle index, -1 inside a hole

  [[nodiscard]] std::int64_t site_index(const std::array<std::int64_t, Dim>& k) const {
    std::int64_t s = 0;
    for (int d = Dim - 1; d >= 0; --d) s = s * cells[d] + k[d];
    return s;
  }
  [[nodiscard]] vector_t<Scalar, Dim> position(const std::array<std::int64_t, Dim>& k) const {
    vector_t<Scalar, Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = domain.lo[d] + (Scalar(k[d]) + Scalar(0.5)) * dx;
    return x;
  }
};

namespace detail {
template <int Dim, class Scalar>
bool in_hole(const vector_t<Scalar, Dim>& x, const circular_hole<Dim, Scalar>& h) {
  const Scalar dx = x[0] - h.centre[0], dy = x[1] - h.centre[1];
  return dx * dx + dy * dy < h.radius * h.radius;
}

template <int Dim>
bool next_index(std::array<std::int64_t, Dim>& k, const std::array<std::int64_t, Dim>& lo,
                const std::array<std::int64_t, Dim>& hi) {
  for (int d = 0; d < Dim; ++d) {
    if (++k[d] < hi[d]) return true;
    k[d] = lo[d];
  }
  return false;
}
}  // namespace detail

/// Fills `domain` with a lattice of spacing dx (each side must be a whole
/// number of dx, within 1e-9 relative) at density rho0, minus the holes.
/// Masses are rho0 dx^Dim (per unit thickness in 2D). Throws
/// std::invalid_argument naming the field for a bad dx, an empty box, or a
/// hole that is not strictly inside the box.
template <int Dim, class Scalar = double>
  requires SpatialDimension<Dim> lattice_block<Dim, Scalar> make_block(
      const box<Dim, Scalar>& domain, Scalar dx, Scalar rho0,
      const std::vector<circular_hole<Dim, Scalar>>& holes = {}) {
    if (!(dx > 0) || !std::isfinite(dx))
      throw std::invalid_argument("make_block: 'dx' must be finite and > 0 m");
    if (!(rho0 > 0) || !std::isfinite(rho0))
      throw std::invalid_argument("make_block: 'rho0' must be finite and > 0 kg/m^3");
    lattice_block<Dim, Scalar> b;
    b.domain = domain;
    b.dx = dx;
    std::int64_t total = 1;
    for (int d = 0; d < Dim; ++d) {
      const Scalar len = domain.hi[d] - domain.lo[d];
      if (!(len > 0) || !std::isfinite(len))
        throw std::invalid_argument("make_block: 'domain' must have hi > lo in every dimension");
      const Scalar n = std::round(len / dx);
      if (n < 1 || std::abs(n * dx - len) > Scalar(1e-9) * len)
        throw std::invalid_argument(
            "make_block: each side of 'domain' must be a whole number of "
            "'dx' (side " +
            std::to_string(d) + " is " + std::to_string(len / dx) + " dx)");
      b.cells[d] = static_cast<std::int64_t>(n);
      total *= b.cells[d];
    }
    for (const auto& h : holes) {
      if (!(h.radius > 0) || !std::isfinite(h.radius))
        throw std::invalid_argument("make_block: hole 'radius' must be finite and > 0 m");
      if (!h.centre.allFinite())
        throw std::invalid_argument("make_block: hole 'centre' must be finite");
      for (int d = 0; d < 2; ++d)
        if (h.centre[d] - h.radius <= domain.lo[d] || h.centre[d] + h.radius >= domain.hi[d])
          throw std::invalid_argument("make_block: a hole must lie strictly inside 'domain'");
    }
    b.site.assign(static_cast<std::size_t>(total), -1);
    b.particles.reserve(static_cast<std::size_t>(total));  // no growth slack: memory per particle
    const Scalar mass = rho0 * std::pow(dx, Dim);
    std::array<std::int64_t, Dim> k{}, lo{};
    do {
      const vector_t<Scalar, Dim> x = b.position(k);
      bool inside = false;
      for (const auto& h : holes) inside = inside || detail::in_hole<Dim, Scalar>(x, h);
      if (inside) continue;
      b.site[static_cast<std::size_t>(b.site_index(k))] =
          static_cast<std::int64_t>(b.particles.size());
      b.particles.add(x, mass, rho0);
    } while (detail::next_index<Dim>(k, lo, b.cells));
    return b;
  }

/// The number of boundary layers that covers a kernel support radius `support` (m) at lattice
/// spacing `dx` (m): ceil(support / dx), a ratio within a tolerance (1e-9, or 16 machine epsilons
/// where that is larger) above a whole number counted as that number. The tolerance absorbs the
/// rounding of h = s dx and support = kappa h: at h = 1.5 dx, dx = 1/40 m, support / dx is
/// 3.0000000000000004 (3 layers, not 4); at h = 1.3 dx (2.6 dx) it never matters. Throws
/// std::invalid_argument unless both are finite and > 0 (and the count fits an int).
template <class Scalar>
int boundary_layers(Scalar support, Scalar dx) {
  if (!(support > 0) || !std::isfinite(support))
    throw std::invalid_argument("boundary_layers: 'support' must be finite and > 0 m");
  if (!(dx > 0) || !std::isfinite(dx))
    throw std::invalid_argument("boundary_layers: 'dx' must be finite and > 0 m");
  const Scalar tol = std::max(Scalar(1e-9), 16 * std::numeric_limits<Scalar>::epsilon());
  const Scalar n = std::ceil(support / dx - tol);
  if (!(n < Scalar(std::numeric_limits<int>::max())))
    throw std::invalid_argument("boundary_layers: 'support' / 'dx' is too large");
  return n < 1 ? 1 : static_cast<int>(n);
}

/// Adds `layers` rows of boundary particles outside the chosen `sides` of the
/// block (corners included where two chosen sides meet) and returns the
/// stress_layer that holds them at `sigma_far` (Pa, tension positive),
/// ramped over `ramp_steps`. Use layers >= support/dx (boundary_layers: 3 for h =
/// 1.3 dx and a support of 2h). Call after all real particles are added, once. Throws
/// std::invalid_argument for layers outside [1, 16], a non-finite or asymmetric sigma_far,
/// a real particle outside `b.domain` (e.g. a lattice perturbed by more than dx/2) or a
/// hole touching a loaded side.
template <int Dim, class Scalar = double>
stress_layer<Dim, Scalar> add_stress_layer(lattice_block<Dim, Scalar>& b, unsigned sides,
                                           int layers, const tensor_t<Scalar, Dim>& sigma_far,
                                           std::size_t ramp_steps = 0) {
  if (layers < 1 || layers > 16)
    throw std::invalid_argument("add_stress_layer: 'layers' must lie in [1, 16]");
  if (!sigma_far.allFinite() || (sigma_far - sigma_far.transpose()).norm() > 0)
    throw std::invalid_argument("add_stress_layer: 'sigma_far' must be finite and symmetric");
  if (b.particles.n_real == 0)
    throw std::invalid_argument("add_stress_layer: the block has no real particles");
  for (std::size_t i = 0; i < b.particles.n_real; ++i)
    for (int d = 0; d < Dim; ++d)
      if (!(b.particles.x[i][d] > b.domain.lo[d] && b.particles.x[i][d] < b.domain.hi[d]))
        throw std::invalid_argument(
            "add_stress_layer: particle " + std::to_string(i) +
            " lies outside the block's 'domain' (coordinate " + std::to_string(d) + " = " +
            std::to_string(b.particles.x[i][d]) + " m, allowed (" + std::to_string(b.domain.lo[d]) +
            ", " + std::to_string(b.domain.hi[d]) +
            ")): the layer's partners assume a lattice inside the box");
  if (b.particles.size() != b.particles.n_real)
    throw std::invalid_argument(
        "add_stress_layer: the block already has boundary particles (call it once)");
  stress_layer<Dim, Scalar> layer;
  layer.sigma_far = sigma_far;
  layer.ramp_steps = ramp_steps;
  const Scalar mass = b.particles.mass.empty() ? Scalar(0) : b.particles.mass[0];
  std::array<std::int64_t, Dim> lo{}, hi{}, k{};
  for (int d = 0; d < Dim; ++d) {
    lo[d] = -layers;
    hi[d] = b.cells[d] + layers;
  }
  k = lo;
  do {
    bool outside = false, allowed = true;
    std::array<std::int64_t, Dim> c = k;
    for (int d = 0; d < Dim; ++d) {
      if (k[d] < 0) {
        outside = true;
        allowed = allowed && (sides & (1u << (2 * d)));
        c[d] = 0;
      } else if (k[d] >= b.cells[d]) {
        outside = true;
        allowed = allowed && (sides & (1u << (2 * d + 1)));
        c[d] = b.cells[d] - 1;
      }
    }
    if (!outside || !allowed) continue;
    const std::int64_t q = b.site[static_cast<std::size_t>(b.site_index(c))];
    if (q < 0) throw std::invalid_argument("add_stress_layer: a hole touches a loaded side");
    const vector_t<Scalar, Dim> x = b.position(k);
    layer.partner.push_back(static_cast<index_type>(q));
    b.particles.add(x, mass, b.particles.rho[static_cast<std::size_t>(q)], /*boundary=*/true);
  } while (detail::next_index<Dim>(k, lo, hi));
  return layer;
}

namespace detail {

/// The density at which `eos` gives pressure p at e = 0 (Newton iterations on eos.pressure).
template <class Eos, class S>
S density_for_pressure(const Eos& eos, S p) {
  const S k = eos.bulk_modulus(), rho0 = eos.reference_density();
  S rho = rho0 * (1 + p / k);
  for (int it = 0; it < 50; ++it) {
    const S f = eos.pressure(rho, S(0)) - p;
    const S drho = rho * S(1e-7);
    const S df = (eos.pressure(rho + drho, S(0)) - eos.pressure(rho - drho, S(0))) / (2 * drho);
    const S step = f / df;
    rho -= step;
    if (std::abs(step) < rho * S(1e-15)) break;
  }
  return rho;
}

}  // namespace detail

/// Sets every real particle i to the stress `field(x_i)` at e = 0. `field` returns a
/// std::pair (sigma, sigma_zz): sigma in Pa, tension positive; sigma_zz the out-of-plane stress
/// of plane strain (ignored in 3D). Then p = -tr(sigma)/3, tau = sigma + p I, and the density is
/// the one the EOS maps to p (Newton iterations on eos.pressure).
template <class Particles, class Eos, class Field>
void set_stress_field(Particles& ps, const Eos& eos, Field&& field) {
  using S = typename Particles::scalar_type;
  constexpr int D = Particles::dimension;
  using T = tensor_t<S, D>;
  S last_p = std::numeric_limits<S>::quiet_NaN(), rho = 0;  // one Newton solve per new p
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const auto [sigma, sigma_zz] = field(ps.x[i]);
    const S p = -(sigma.trace() + (D == 2 ? S(sigma_zz) : S(0))) / 3;
    if (!(p == last_p)) rho = detail::density_for_pressure(eos, last_p = p);
    ps.p[i] = p;
    ps.tau[i] = T(sigma) + p * T::Identity();
    if constexpr (D == 2) ps.tau_zz[i] = S(sigma_zz) + p;
    ps.rho[i] = rho;
    ps.e[i] = 0;
  }
}

/// Sets every real particle to the uniform stress sigma (Pa, tension
/// positive; `sigma_zz` the out-of-plane stress of plane strain, ignored in
/// 3D) at e = 0: set_stress_field with a constant field.
template <class Particles, class Eos>
void set_uniform_stress(
    Particles& ps, const Eos& eos,
    const tensor_t<typename Particles::scalar_type, Particles::dimension>& sigma,
    typename Particles::scalar_type sigma_zz = 0) {
  set_stress_field(ps, eos, [&](const auto&) { return std::pair{sigma, sigma_zz}; });
}

/// The plane-strain Kirsch field around a dry circular hole (centre, radius a) in an infinite
/// plate under the far-field stress `far` (Pa, TENSION POSITIVE, principal axes along x and y:
/// far(0, 1) must be 0), as a field for set_stress_field: the static equilibrium that an
/// in-situ balance converges to, so a run started from it releases nothing at the wall.
/// sigma_zz = nu (sigma_xx + sigma_yy). Inside the hole (r < a) the far field is returned.
/// `wall_pressure` (Pa, pushing the wall outwards) loads the hole (analytic::kirsch's p_w).
template <class Scalar = double>
struct kirsch_field {
  vector_t<Scalar, 2> centre;
  Scalar radius;
  tensor_t<Scalar, 2> far;
  Scalar poisson;
  Scalar wall_pressure = 0;

  [[nodiscard]] std::pair<tensor_t<Scalar, 2>, Scalar> operator()(
      const vector_t<Scalar, 2>& x) const {
    if (!(radius > 0)) throw std::invalid_argument("kirsch_field: 'radius' must be > 0 m");
    if (far(0, 1) != 0 || far(1, 0) != 0)
      throw std::invalid_argument("kirsch_field: 'far' must be diagonal (principal axes x, y)");
    const vector_t<Scalar, 2> d = x - centre;
    const Scalar r = d.norm();
    if (r < radius) return {far, poisson * far.trace()};
    const Scalar th = std::atan2(d[1], d[0]);
    // analytic::kirsch is compression positive.
    const auto k = analytic::kirsch<Scalar>(radius, wall_pressure, -far(0, 0), -far(1, 1), r, th);
    const Scalar c = std::cos(th), s = std::sin(th);
    tensor_t<Scalar, 2> rot;
    rot << c, -s, s, c;
    tensor_t<Scalar, 2> polar;
    polar << -k.rr, -k.rt, -k.rt, -k.tt;
    const tensor_t<Scalar, 2> sigma = rot * polar * rot.transpose();
    return {sigma, poisson * sigma.trace()};
  }
};

}  // namespace iksph::scene
