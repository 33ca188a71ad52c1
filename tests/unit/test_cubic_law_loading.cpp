// The cubic-law loading model (loading/cubic_law_loading.hpp) on a hand-built network: the fluid
// a node keeps when its members change (a face-partner pair split or merged) or its pair closes
// or re-opens (`remap`). Each network has a reservoir node (the well: aperture 1 m, 1e-2 m^2),
// the pump's source, so a remap's imbalance is a small, computable change of a large network's
// pressure, as in a run, and not the whole of a few tiny nodes' compressed fluid.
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
constexpr double well_w = 1.0;      // m: the reservoir node (V = 1e-2 m^2)
constexpr double K_f = 2.2e9;       // Pa, the default bulk modulus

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

// Pump `volume` into the source's node over 200 steps, then let the network settle 300 steps
// at rest and one more at a viscosity that moves almost nothing in a step (1e3 Pa s).
double charge(iksph::cubic_law_loading<double>& l, const net_t& net, double volume, double& t,
              std::size_t& n) {
  l.balance_steps = 1, l.viscosity = viscosity;
  l.injection_rate = volume / (200 * dt);
  l.validate();
  l.update(n++, t, net);  // the balance: drained at p = 0
  for (int k = 0; k < 200; ++k) l.update(n++, t += dt, net);
  l.injection_rate = 0;
  for (int k = 0; k < 300; ++k) l.update(n++, t += dt, net);
  l.viscosity = 1e3;
  l.update(n++, t += dt, net);
  return total_content(l);
}

}  // namespace

TEST_CASE(
    "Cubic-law loading: a particle moved from an open pair to a closed one keeps its node's "
    "pressure, and the fluid is conserved",
    "[unit][flow]") {
  // {0, 1} an open pair (a crack two particles wide), {2} the well (the pump's source), {3}
  // closed. Then particle 1 leaves the open pair and forms a closed pair of its own (its
  // partners changed). Without the remap it would bring half of the open pair's fluid, 5e-7
  // m^2, into a node of 1e-8 m^2 (w_min ds): K_f ln 50 = 8.6 GPa there, and the pair it left
  // half empty at p = 0.
  iksph::cubic_law_loading<double> l;
  l.source_particle = 2;
  const auto before = network({{0, 1}, {2}, {3}}, {open_w, well_w, 0});
  double t = 0;
  std::size_t n = 0;
  const double m_before = charge(l, before, 1e-2 * 16e6 / K_f, t, n);
  const double p_before = l.pressure_at(1, 0);
  REQUIRE(p_before > 10e6);
  REQUIRE(l.remapped_volume() == 0);  // the same nodes every step: nothing moved

  l.update(n++, t += dt, network({{0}, {1}, {2}, {3}}, {open_w, 0, well_w, 0}));
  const double p_moved = l.pressure_at(1, 0), p_left = l.pressure_at(0, 0);
  INFO("pressure before " << p_before << " Pa; the moved particle's closed node " << p_moved
                          << " Pa, the pair it left " << p_left << " Pa, the well "
                          << l.pressure_at(2, 0) << " Pa; remapped " << l.remapped_volume()
                          << " m^2");
  // The new closed node takes w_min ds e^{p/K} + A p, about 5.8e-8 m^2 (4.8e-8 of it the
  // storage A that steadies the explicit step), out of the well's compressed fluid: a drop of
  // 5.8e-8 / (1e-2 / K_f) = 13 kPa, 8e-4 of p.
  CHECK(p_moved == Approx(p_before).epsilon(1e-3));
  CHECK(p_left == Approx(p_before).epsilon(1e-3));
  CHECK(p_moved < p_before);
  CHECK(l.remapped_volume() > 0.9 * 0.5 * open_w * ds);  // most of the moved share went back
  CHECK(total_content(l) == Approx(m_before).epsilon(1e-12));
}

TEST_CASE("Cubic-law loading: a particle that joins a node brings no fluid (the lag)",
          "[unit][flow]") {
  iksph::cubic_law_loading<double> l;
  l.source_particle = 0;
  const auto before = network({{0}, {2}}, {well_w, open_w});
  double t = 0;
  std::size_t n = 0;
  const double m_before = charge(l, before, 1e-2 * 5e6 / K_f, t, n);
  // Particle 5 fails and joins as a node of its own, linked to node {2}: empty, at p = 0.
  l.update(n++, t += dt, network({{0}, {2}, {5}}, {well_w, open_w, open_w}));
  CHECK(l.remapped_volume() == 0);
  CHECK(total_content(l) == Approx(m_before).epsilon(1e-12));
  CHECK(l.part_filled_nodes() >= 1);
  CHECK(l.pressure_at(5, 0) == 0);
}

TEST_CASE(
    "Cubic-law loading: a pair that closes on its fluid gives it to the network, and one that "
    "re-opens takes what holds its pressure, as a uniform drop of the network's",
    "[unit][flow]") {
  // The well {0} and two one-particle open pairs {1}, {2} at about 16 MPa. Then particle 2's
  // pair closes (its members are the same: only its aperture says so): its fluid, about 1e-6
  // m^2, cannot stay in w_min ds = 1e-8 m^2. Then it re-opens.
  iksph::cubic_law_loading<double> l;
  l.source_particle = 0;
  const auto open = network({{0}, {1}, {2}}, {well_w, open_w, open_w});
  double t = 0;
  std::size_t n = 0;
  const double m_before = charge(l, open, 1e-2 * 16e6 / K_f, t, n);
  const double p_open = l.pressure_at(2, 0), p_well = l.pressure_at(0, 0);
  REQUIRE(p_open > 10e6);
  // The well's compliance dominates the network's: the imbalance over it is the change.
  const double c_well = 1e-2 / K_f;

  l.update(n++, t += dt, network({{0}, {1}, {2}}, {well_w, open_w, 0}));
  const double p_closed = l.pressure_at(2, 0), rise = l.pressure_at(0, 0) - p_well;
  const double surplus = (open_w - 1e-6) * ds * std::exp(p_open / K_f);
  INFO("open " << p_open << " Pa; closed " << p_closed << " Pa; the well rose " << rise
               << " Pa (the surplus over its compliance " << surplus / c_well << " Pa); remapped "
               << l.remapped_volume() << " m^2");
  // The closed node keeps its pressure; its fluid raises the rest. Without the open / closed
  // mark in the node key the remap does not see the closure: 338 MPa in the closed node (its
  // storage A holding most of the 1e-6 m^2), the rest unchanged.
  CHECK(p_closed == Approx(p_open).epsilon(1e-4));
  CHECK(rise == Approx(surplus / c_well).epsilon(0.05));
  CHECK(l.pressure_at(1, 0) - p_open == Approx(rise).epsilon(0.05));
  CHECK(total_content(l) == Approx(m_before).epsilon(1e-12));

  const double p_rest = l.pressure_at(1, 0);
  l.update(n++, t += dt, open);
  const double p_reopened = l.pressure_at(2, 0), drop = p_rest - l.pressure_at(1, 0);
  INFO("re-opened " << p_reopened << " Pa; the rest dropped " << drop << " Pa");
  // It takes the fluid that holds its pressure in its opened volume, the whole network's
  // pressure falling alike (the same fluid went back: the drop is the rise; the closed node
  // kept p_open, the flow evens the rest out over the next steps).
  CHECK(p_reopened == Approx(p_closed - drop).epsilon(1e-3));
  CHECK(drop == Approx(rise).epsilon(0.05));
  CHECK(l.part_filled_nodes() == 0);
  CHECK(total_content(l) == Approx(m_before).epsilon(1e-12));
}

TEST_CASE(
    "Cubic-law loading: a re-opening that needs more than all the compressed fluid leaves the "
    "network at p = 0, full, and the opened node part-filled",
    "[unit][flow]") {
  // No well: 1e-8 m^2 pumped into two open pairs and a closed one (about 1 MPa: the storage
  // A that steadies the explicit step holds most of it);
  // a third, closed, re-opens to 1e-6 m^2.
  iksph::cubic_law_loading<double> l;
  l.source_particle = 0;
  const auto closed = network({{0}, {1}, {2}}, {open_w, open_w, 0});
  double t = 0;
  std::size_t n = 0;
  const double m_before = charge(l, closed, 1e-8, t, n);
  REQUIRE(l.pressure_at(0, 0) > 0.3e6);
  l.update(n++, t += dt, network({{0}, {1}, {2}}, {open_w, open_w, open_w}));
  INFO("pressures " << l.pressure_at(0, 0) << ", " << l.pressure_at(1, 0) << ", "
                    << l.pressure_at(2, 0) << " Pa; part-filled " << l.part_filled_nodes());
  CHECK(l.pressure_at(0, 0) == 0);
  CHECK(l.pressure_at(2, 0) == 0);
  CHECK(l.part_filled_nodes() >= 1);
  CHECK(l.pressure_at(1, 0) == 0);  // the open pair that gave its compressed fluid too
  CHECK(total_content(l) == Approx(m_before).epsilon(1e-12));
}

TEST_CASE(
    "Cubic-law loading: with storage_lag_floor a closed node follows the well within steps, "
    "without it over hundreds; its volume and the content unchanged",
    "[unit][flow]") {
  // {0} the well (the pump's source), {1} a closed pair (w_min ds = 1e-8 m^2). The step's bound
  // gives the closed node a storage A = 2 ds dt^2 / (0.25 rho dx) - V / K_f = 3.1e-15 m^2/Pa;
  // its link to the well carries T = 2 w_min^3 / (12 mu ds) (the harmonic mean with the well's
  // 1 m), so at w_min = 1 um and 1e-3 Pa s its time constant A / T is 0.19 s, 190,000 steps:
  // 1 - e^{-5 dt / 0.19 s} = 2.7e-5 of the gap closed in 5 steps. The floor makes it at most
  // one step: backward Euler then closes at least half of the gap each step.
  const auto net = network({{0}, {1}}, {well_w, 0});
  auto run = [&](bool floor, double& p_well, double& p_closed, double& volume, double& content) {
    iksph::cubic_law_loading<double> l;
    l.source_particle = 0, l.balance_steps = 1, l.viscosity = viscosity;
    l.storage_lag_floor = floor;
    l.validate();
    double t = 0;
    std::size_t n = 0;
    l.update(n++, t, net);                      // the balance: drained at p = 0
    l.update(n++, t += dt, net);                // its end: the pump starts after it
    l.injection_rate = 1e-2 * 10e6 / K_f / dt;  // the well to about 10 MPa in one step
    l.update(n++, t += dt, net);
    const double m0 = total_content(l);
    l.injection_rate = 0;
    for (int k = 0; k < 5; ++k) l.update(n++, t += dt, net);
    p_well = l.pressure_at(0, 0), p_closed = l.pressure_at(1, 0);
    volume = l.network_volume(), content = total_content(l) - m0;
  };
  double pw0, pc0, v0, c0, pw1, pc1, v1, c1;
  run(false, pw0, pc0, v0, c0);
  run(true, pw1, pc1, v1, c1);
  INFO("after 5 steps: without the floor the closed node at "
       << pc0 / pw0 << " of the well (" << pw0 << " Pa), with it at " << pc1 / pw1 << " (" << pw1
       << " Pa)");
  REQUIRE(pw0 > 9e6);
  CHECK(pc0 / pw0 < 1e-3);  // 2.7e-5 (measured 3.2e-5)
  CHECK(pc1 / pw1 > 0.95);  // at least 1 - 2^-5 = 0.97 (measured 0.9986)
  CHECK(v1 == v0);          // the floor is the links' aperture, not the node's volume
  CHECK(std::abs(c0) < 1e-15);
  CHECK(std::abs(c1) < 1e-15);
}
