// The fluid network's volume from the kinematics, for a volume-controlled fluid-loading model
// (loading/volume_control.hpp, issue #17): core/stepper.hpp measures it after every drift when
// Config::fluid_loading is a NetworkFluidLoading. Needs a contact model (contact/concept.hpp):
// the opening of a crack is the separation of an open particle's two face partners (the nearest
// intact particles on either side along its crack normal, core/contact_pass.hpp) beyond their
// separation at set-up; a cavity (a well's water, `is_cavity`) is sized from its wall.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"
#include "iksph/loading/volume_control.hpp"

namespace iksph::detail {

/// Whether the contact model marks cavity particles (coulomb_contact: the water of a well).
template <class C>
concept has_cavities = requires(const C& c, std::size_t i) {
  { c.is_cavity(i) } -> std::convertible_to<bool>;
};

/// The cavity's wall at set-up: the intact real particles within 1.5 spacings of a cavity
/// particle, the cavity's centre (the mean of its particles) and the wall's mean distance from
/// it. One cavity only (a well): throws when the cavity particles do not form one compact disc.
template <class E>
void network_setup(E& e) {
  using S = typename E::scalar_type;
  using V = typename E::vector_type;
  e.cavity_wall.clear();
  e.cavity_radius0 = 0;
  if constexpr (has_cavities<typename E::contact_type>) {
    const std::size_t nr = e.ps.n_real;
    std::vector<std::size_t> cav;
    V c = V::Zero();
    for (std::size_t i = 0; i < nr; ++i)
      if (!e.intact(i) && e.pol.contact.is_cavity(i)) cav.push_back(i), c += e.ps.x[i];
    if (cav.empty()) return;
    c /= S(cav.size());
    // One compact cavity: every cavity particle within the radius of a disc (sphere) of the
    // cavity particles' volume, plus two spacings.
    const S vol = S(cav.size()) * std::pow(e.spacing, S(E::dimension));
    const S r_disc = E::dimension == 2 ? std::sqrt(vol / S(3.14159265358979323846))
                                       : std::cbrt(vol * 3 / (4 * S(3.14159265358979323846)));
    for (const std::size_t i : cav)
      if ((e.ps.x[i] - c).norm() > r_disc + 2 * e.spacing)
        throw std::invalid_argument(
            "stepper: volume-controlled loading measures one cavity (a well); the cavity "
            "particles spread " +
            std::to_string((e.ps.x[i] - c).norm()) +
            " m from their centre, beyond the radius of one well (" + std::to_string(r_disc) +
            " m)");
    e.cavity_centre = c;
    const S reach2 = S(2.25) * e.spacing * e.spacing;
    for (std::size_t i = 0; i < nr; ++i) {
      if (!e.intact(i)) continue;
      for (const index_type j : e.nl(static_cast<index_type>(i)))
        if (j < nr && !e.intact(j) && e.pol.contact.is_cavity(j) &&
            (e.ps.x[j] - e.ps.x[i]).squaredNorm() <= reach2) {
          e.cavity_wall.push_back(static_cast<index_type>(i));
          break;
        }
    }
    for (const index_type i : e.cavity_wall) e.cavity_radius0 += (e.ps.x[i] - c).norm();
    if (!e.cavity_wall.empty()) e.cavity_radius0 /= S(e.cavity_wall.size());
  }
}

/// The opening of open crack particle i between its face partners a (+n side) and b: their
/// separation along its normal beyond their separation in the reference positions (particles'
/// x0, the set-up lattice), at least 0. From set-up, not from when i opened: a particle that fails
/// during the run had its faces stretched elastically before, and that stretch is the crack's
/// opening once the particle carries no stress (measured on a growing KGD crack: counted from
/// opening, 19-22% of the volume was missed).
template <class E>
[[nodiscard]] typename E::scalar_type crack_opening(const E& e, std::size_t i, std::size_t a,
                                                    std::size_t b) {
  const auto n = e.pol.contact.normal(i);
  return std::max(typename E::scalar_type(0),
                  n.dot(e.ps.x[a] - e.ps.x[b]) - n.dot(e.ps.x0[a] - e.ps.x0[b]));
}

/// The network's volume now, and the faces the fluid pushes on (two per water crack particle,
/// the cavity's wall). Cavity: its set-up volume (its particles' mass over the reference
/// density) plus the wall's mean radial displacement times the wall's area at set-up,
/// 2 pi R0 dR in 2D (4 pi R0^2 dR in 3D; exact for the Lame field, whose r u_r is constant).
/// Cracks: for each distinct pair of face partners of an open water particle (a crack two
/// particles wide counts once), max(0, separation now - separation at set-up) times the
/// particle spacing (its square in 3D).
template <class E>
[[nodiscard]] fluid_network<typename E::scalar_type> measure_network(const E& e) {
  using S = typename E::scalar_type;
  fluid_network<S> net;
  const std::size_t nr = e.ps.n_real;
  const S ds = E::dimension == 2 ? e.spacing : e.spacing * e.spacing;
  const auto water = static_cast<std::uint8_t>(particle_state::water);
  std::vector<std::tuple<std::int64_t, std::int64_t, S>> seg;
  std::size_t cavity_particles = 0, crack_particles = 0;
  S cavity_mass = 0;
  for (std::size_t i = 0; i < nr; ++i) {
    if (e.ps.state[i] != water) continue;
    if constexpr (has_cavities<typename E::contact_type>)
      if (e.pol.contact.is_cavity(i)) {
        ++cavity_particles, cavity_mass += e.ps.mass[i];
        continue;
      }
    ++crack_particles;  // open or closed: the fluid pushes on its faces either way
    if (!e.pol.contact.is_open(i)) continue;
    const std::int64_t a = e.partner_plus[i], b = e.partner_minus[i];
    if (a < 0 || b < 0) continue;
    seg.emplace_back(a, b, crack_opening(e, i, std::size_t(a), std::size_t(b)));
  }
  std::sort(seg.begin(), seg.end());
  for (std::size_t k = 0; k < seg.size(); ++k) {
    if (k > 0 && std::get<0>(seg[k]) == std::get<0>(seg[k - 1]) &&
        std::get<1>(seg[k]) == std::get<1>(seg[k - 1]))
      continue;
    net.opening += std::get<2>(seg[k]) * ds;
    ++net.segments;
  }
  if (cavity_particles > 0) {
    S r = 0;
    for (const index_type i : e.cavity_wall) r += (e.ps.x[i] - e.cavity_centre).norm();
    const S dr = e.cavity_wall.empty() ? S(0) : r / S(e.cavity_wall.size()) - e.cavity_radius0;
    const S area = E::dimension == 2
                       ? 2 * S(3.14159265358979323846) * e.cavity_radius0
                       : 4 * S(3.14159265358979323846) * e.cavity_radius0 * e.cavity_radius0;
    net.cavity = cavity_mass / S(e.pol.eos.reference_density()) + area * dr;
    net.faces += e.cavity_wall.size();
    net.face_area += S(e.cavity_wall.size()) * ds;
  }
  net.faces += 2 * crack_particles;
  net.face_area += S(2 * crack_particles) * ds;
  net.face_inertia = S(e.pol.eos.reference_density()) * e.spacing;
  return net;
}

/// The network as a graph (loading/volume_control.hpp, fluid_topology) into net.topology, for a
/// flow model: one node per distinct face-partner pair of the open water particles (aperture:
/// their separation's growth since set-up, storage length the particle spacing, two faces), one
/// per other water crack particle (closed or without partners: aperture 0), one for the well's
/// cavity particles (aperture its diameter 2 R0, volume net.cavity, its wall's faces); nodes whose
/// particles are within 1.5 spacings linked at their nearest distance.
template <class E>
void measure_topology(const E& e, fluid_network<typename E::scalar_type>& net) {
  using S = typename E::scalar_type;
  auto& g = net.topology;
  g = {};
  const std::size_t nr = e.ps.n_real;
  const S ds = E::dimension == 2 ? e.spacing : e.spacing * e.spacing;
  const auto water = static_cast<std::uint8_t>(particle_state::water);
  constexpr auto none = ~std::uint32_t(0);
  // Open particles with partners, sorted by their pair: one node per pair.
  std::vector<std::tuple<std::int64_t, std::int64_t, index_type>> paired;
  for (std::size_t i = 0; i < nr; ++i) {
    if (e.ps.state[i] != water) continue;
    g.particle.push_back(static_cast<index_type>(i));
    bool cavity = false;
    if constexpr (has_cavities<typename E::contact_type>) cavity = e.pol.contact.is_cavity(i);
    if (!cavity && e.pol.contact.is_open(i) && e.partner_plus[i] >= 0 && e.partner_minus[i] >= 0)
      paired.emplace_back(e.partner_plus[i], e.partner_minus[i], static_cast<index_type>(i));
  }
  g.node_of.assign(g.particle.size(), none);
  auto slot = [&g](index_type i) {
    return std::size_t(std::lower_bound(g.particle.begin(), g.particle.end(), i) -
                       g.particle.begin());
  };
  auto add_node = [&g](S w, S length, std::uint32_t faces) {
    g.aperture.push_back(w), g.storage_length.push_back(length), g.faces.push_back(faces);
    return static_cast<std::uint32_t>(g.aperture.size() - 1);
  };
  std::sort(paired.begin(), paired.end());
  for (std::size_t k = 0; k < paired.size(); ++k) {
    const auto [a, b, i] = paired[k];
    std::uint32_t node;
    if (k > 0 && std::get<0>(paired[k - 1]) == a && std::get<1>(paired[k - 1]) == b) {
      node = g.node_of[slot(std::get<2>(paired[k - 1]))];
    } else {
      node = add_node(crack_opening(e, i, std::size_t(a), std::size_t(b)), ds, 2);
    }
    g.node_of[slot(i)] = node;
  }
  for (std::size_t k = 0; k < g.particle.size(); ++k) {
    if (g.node_of[k] != none) continue;
    bool cavity = false;
    if constexpr (has_cavities<typename E::contact_type>)
      cavity = e.pol.contact.is_cavity(g.particle[k]);
    if (!cavity) {
      g.node_of[k] = add_node(0, ds, 2);
      continue;
    }
    if (g.cavity < 0) {
      const S w = 2 * std::max(e.cavity_radius0, e.spacing);
      g.cavity = add_node(w, std::max(net.cavity, S(0)) / w,
                          static_cast<std::uint32_t>(e.cavity_wall.size()));
    }
    g.node_of[k] = static_cast<std::uint32_t>(g.cavity);
  }
  // Links between nodes: water neighbours within 1.5 spacings, nearest distance per node pair.
  const S reach2 = S(2.25) * e.spacing * e.spacing;
  for (std::size_t k = 0; k < g.particle.size(); ++k) {
    const index_type i = g.particle[k];
    for (const index_type j : e.nl(i)) {
      if (j <= i || j >= nr || e.ps.state[j] != water) continue;
      const S r2 = (e.ps.x[j] - e.ps.x[i]).squaredNorm();
      if (r2 > reach2) continue;
      const std::uint32_t a = g.node_of[k], b = g.node_of[slot(j)];
      if (a != b) g.links.push_back({std::min(a, b), std::max(a, b), std::sqrt(r2)});
    }
  }
  std::sort(g.links.begin(), g.links.end(), [](const auto& l, const auto& r) {
    return std::tie(l.a, l.b, l.distance) < std::tie(r.a, r.b, r.distance);
  });
  g.links.erase(std::unique(g.links.begin(), g.links.end(),
                            [](const auto& l, const auto& r) { return l.a == r.a && l.b == r.b; }),
                g.links.end());
}

}  // namespace iksph::detail
