// The cubic-law loading model (loading/cubic_law_loading.hpp) on a hand-built network: the fluid
// a particle carries when it moves to another node (a face-partner pair split or merged).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/loading/cubic_law_loading.hpp"

namespace {

using net_t = iksph::fluid_network<double>;
using topo_t = iksph::fluid_topology<double>;

constexpr double ds = 0.01;         // m, the particle spacing (storage length of a pair node)
constexpr double dt = 1e-6;         // s
constexpr double open_w = 1e-4;     // m
constexpr double inertia = 26.0;    // rho dx, kg/m^2
constexpr double viscosity = 1e-3;  // Pa s

// Nodes given as lists of particles with their apertures; node k linked to node k + 1.
net_t network(const std::vector<std::vector<iksph::index_type>>& nodes,
              const std::vector<double>& aperture) {
  net_t net;
  topo_t& t = net.topology;
  std::vector<std::pair<iksph::index_type, std::uint32_t>> member;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    for (auto j : nodes[k]) member.emplace_back(j, std::uint32_t(k));
    t.aperture.push_back(aperture[k]);
    t.storage_length.push_back(ds);
    t.faces.push_back(2);
    if (k + 1 < nodes.size()) t.links.push_back({std::uint32_t(k), std::uint32_t(k + 1), ds});
  }
  std::sort(member.begin(), member.end());
  for (auto [j, k] : member) t.particle.push_back(j), t.node_of.push_back(k);
  net.faces = 2 * nodes.size(), net.face_area = double(net.faces) * ds, net.face_inertia = inertia;
  return net;
}

double total_content(const iksph::cubic_law_loading<double>& l) {
  return l.initial_content() + l.fluid_gained();
}

}  // namespace

TEST_CASE(
    "Cubic-law loading: a particle moved from an open pair to a closed one keeps its node's "
    "pressure, and the fluid is conserved",
    "[unit][flow]") {
  // Three nodes in a line: {0, 1} open (a crack two particles wide), {2} open, {3} closed. The
  // pump feeds particle 0's node for 200 steps (about 14 MPa); then particle 1 leaves the open
  // pair and forms a closed pair of its own (its partners changed). Without the remap it would
  // bring half of the open pair's fluid, 5e-7 m^2, into a node of 1e-8 m^2 (w_min ds), whose
  // storage is about 3e-15 m^2 / Pa: over 100 GPa.
  iksph::cubic_law_loading<double> l;
  l.balance_steps = 1, l.viscosity = viscosity, l.source_particle = 0;
  l.injection_rate = 1e-7 / (200 * dt);  // m^2/s
  l.validate();
  const auto before = network({{0, 1}, {2}, {3}}, {open_w, open_w, 0});
  double t = 0;
  l.update(0, t, before);  // the balance: drained at p = 0
  for (std::size_t n = 1; n <= 200; ++n) l.update(n, t += dt, before);
  const double p_before = l.pressure_at(1, 0);
  REQUIRE(p_before > 1e6);
  REQUIRE(l.remapped_volume() == 0);  // the same nodes every step: nothing moved
  const double m_before = total_content(l);

  const auto after = network({{0}, {1}, {2}, {3}}, {open_w, 0, open_w, 0});
  l.injection_rate = 0;
  l.update(201, t += dt, after);
  const double p_moved = l.pressure_at(1, 0);
  INFO("pressure before " << p_before << " Pa, of the moved particle's closed node " << p_moved
                          << " Pa, remapped " << l.remapped_volume() << " m^2");
  // The closed node holds the pressure its particle had (the flow out of it over one step is
  // small: T = w_min^3 / (12 mu ds)); the open node it left lost half its members and keeps its
  // pressure too.
  CHECK(p_moved == Approx(p_before).epsilon(0.05));
  CHECK(l.pressure_at(0, 0) == Approx(p_before).epsilon(0.05));
  CHECK(l.remapped_volume() > 0.9 * 0.5 * open_w * ds);  // most of the moved share went back
  // Exactly conserved: nothing pumped in this step.
  CHECK(total_content(l) == Approx(m_before).epsilon(1e-12));
  CHECK(l.mass_balance_error() < 1e-12);
}

TEST_CASE("Cubic-law loading: a particle that joins a node brings no fluid (the lag)",
          "[unit][flow]") {
  iksph::cubic_law_loading<double> l;
  l.balance_steps = 1, l.viscosity = viscosity, l.source_particle = 0;
  l.injection_rate = 1e-3;
  const auto before = network({{0}, {2}}, {open_w, open_w});
  double t = 0;
  l.update(0, t, before);
  for (std::size_t n = 1; n <= 100; ++n) l.update(n, t += dt, before);
  const double m_before = total_content(l);
  // Particle 5 fails and joins as a node of its own, linked to node {2}: empty, at p = 0.
  l.injection_rate = 0;
  l.update(101, t += dt, network({{0}, {2}, {5}}, {open_w, open_w, open_w}));
  CHECK(l.remapped_volume() == 0);
  CHECK(total_content(l) == Approx(m_before).epsilon(1e-12));
  CHECK(l.part_filled_nodes() >= 1);
  CHECK(l.pressure_at(5, 0) == 0);
}
