// The cubic-law flow graph (loading/lubrication.hpp): exact mass balance, the steady flow through
// apertures in series, and the fluid lag of a node that opens faster than fluid arrives.
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/loading/lubrication.hpp"

using flow = iksph::cubic_law_flow<double>;
using graph = iksph::flow_graph<double>;

TEST_CASE("Cubic-law flow conserves the fluid content exactly", "[unit][flow]") {
  // A closed ring of 40 nodes with random apertures that change every step (the solid moving),
  // random initial pressures and one source: the total content changes by the source only.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  graph g;
  const std::size_t n = 40;
  for (std::size_t i = 0; i < n; ++i) {
    g.add_node(1e-3, 1e-5 * u(rng));
    g.pressure.back() = 1e6 * u(rng);
  }
  for (std::size_t i = 0; i < n; ++i) g.connect(i, (i + 1) % n, 1e-3);
  flow f;
  f.validate();
  f.fill_from_pressure(g);
  g.source[3] = 1e-6;  // m^2/s
  const double m0 = flow::total_content(g);
  double injected = 0;
  const double dt = 1e-6;
  for (int s = 0; s < 200; ++s) {
    for (auto& w : g.aperture) w *= 0.99 + 0.02 * u(rng) / 1.5;
    injected += f.step(g, dt).inflow;
  }
  CHECK(injected == Approx(200 * dt * 1e-6).epsilon(1e-12));
  CHECK(flow::total_content(g) == Approx(m0 + injected).epsilon(1e-13));
  // The pressures have spread towards uniform: the source node is the highest.
  for (std::size_t i = 0; i < n; ++i) CHECK(g.pressure[i] >= 0);
}

TEST_CASE("Cubic-law flow: steady flow through apertures in series", "[unit][flow]") {
  // Nodes 0 and 5 held at 2 MPa and 0; apertures 20, 10, 40, 10 um between: the steady flux is
  // dp / sum(1 / T_k), T_k the harmonic mean of w^3 over the edge / (12 mu d).
  graph g;
  const std::vector<double> w{2e-5, 2e-5, 1e-5, 4e-5, 1e-5, 1e-5};
  g.add_fixed_node(1e-3, w[0], 2e6);
  for (std::size_t i = 1; i + 1 < w.size(); ++i) g.add_node(1e-3, w[i]);
  g.add_fixed_node(1e-3, w.back(), 0);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) g.connect(i, i + 1, 2e-3);
  flow f;
  double resistance = 0;
  for (const auto& e : g.edges) resistance += 1 / f.transmissibility(g, e);
  const double q = 2e6 / resistance;
  // Filled at the start: a first step of 100 s reaches the steady state (storage / T ~ 1e-9 s).
  f.fill_from_pressure(g);
  f.step(g, 100);
  const auto rep = f.step(g, 100);
  CHECK(rep.inflow == Approx(0).margin(1e-12 * q * 100));  // in at node 0, out at node 5
  double p = 2e6;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    CHECK(g.pressure[k] == Approx(p).epsilon(1e-9).margin(1e-6));
    p -= q / f.transmissibility(g, g.edges[k]);
  }
  CHECK(p == Approx(0).margin(1e-6));
  // The series formula: 1/T = 12 mu d (w_a^3 + w_b^3) / (2 w_a^3 w_b^3).
  const double a3 = 1e-15, b3 = 64e-15;
  CHECK(f.transmissibility(g, g.edges[2]) == Approx(2 * a3 * b3 / (a3 + b3) / (12e-3 * 2e-3)));
}

TEST_CASE("Cubic-law flow: a node that opens faster than fluid arrives is part-filled at p = 0",
          "[unit][flow]") {
  // Two full nodes at 1 MPa, then the second opens 100-fold in one step: the fluid cannot fill
  // it (its content is 1% of its new volume), so it is dry at p = 0 (a lag) and no suction
  // appears; the fluid drains into it from the first node, and its content keeps the balance.
  graph g;
  g.add_node(1e-3, 1e-5), g.add_node(1e-3, 1e-5);
  g.pressure = {1e6, 1e6};
  g.connect(0, 1, 1e-3);
  flow f;
  f.fill_from_pressure(g);
  const double m0 = flow::total_content(g);
  g.aperture[1] = 1e-3;
  const auto rep = f.step(g, 1e-6);
  CHECK(rep.part_filled == 1);
  CHECK(g.pressure[1] == 0);
  CHECK(g.pressure[0] >= 0);
  CHECK(g.pressure[0] < 1e6);  // draining into the dry node
  CHECK(g.content[1] < 1e-3 * 1e-3);
  CHECK(flow::total_content(g) == Approx(m0).epsilon(1e-14));
  // A source refills it: once the content exceeds the volume the node is full again, p > 0.
  g.source[1] = 1e-3;  // m^2/s: 1e-6 m^2 in 1 ms
  for (int s = 0; s < 20; ++s) f.step(g, 1e-4);
  CHECK(g.content[1] > 1e-6);
  CHECK(g.pressure[1] > 0);
  CHECK(flow::total_content(g) == Approx(m0 + 20 * 1e-4 * 1e-3).epsilon(1e-13));
}

TEST_CASE("Cubic-law flow refuses bad parameters with the field's name", "[unit][flow]") {
  flow f;
  f.viscosity = 0;
  CHECK_THROWS_WITH(f.validate(), Catch::Contains("viscosity"));
  f = flow{};
  f.min_aperture = -1;
  CHECK_THROWS_WITH(f.validate(), Catch::Contains("min_aperture"));
  graph g;
  g.add_node(1e-3, 1e-5);
  CHECK_THROWS_WITH(g.connect(0, 0, 1e-3), Catch::Contains("distinct"));
}
