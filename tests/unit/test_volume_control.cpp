// volume_controlled_loading (loading/volume_control.hpp) on its own: the balance, the pump,
// the pressure from the mass balance, the dry network, the bound on the fluid stiffness.
#include <cmath>

#include <catch2/catch.hpp>

#include "iksph/loading/volume_control.hpp"

using iksph::fluid_network;
using iksph::volume_controlled_loading;

namespace {
fluid_network<double> cavity(double v) {
  fluid_network<double> n;
  n.cavity = v;
  return n;
}
}  // namespace

TEST_CASE("volume control: drained during the balance, then p = K ln(M / V)", "[loading][volume]") {
  volume_controlled_loading<> l;
  l.balance_steps = 10;
  l.injection_rate = 1e-4;  // m^2/s
  l.bulk_modulus = 1e6;
  l.validate();
  l.update(0, 0.0, cavity(1e-3));
  CHECK(l.pressure() == 0);
  l.update(5, 0.5, cavity(2e-3));  // the network changes during the balance: still drained
  CHECK(l.pressure() == 0);
  l.update(10, 1.0, cavity(2e-3));  // the pump starts: M = V at p = 0
  CHECK(l.pressure() == 0);
  CHECK(l.initial_fluid() == 2e-3);
  l.update(11, 2.0, cavity(2e-3));  // 1e-4 m^2 pumped into a rigid network
  CHECK(l.injected_volume() == Approx(1e-4));
  CHECK(l.pressure() == Approx(1e6 * std::log(2.1e-3 / 2e-3)).epsilon(1e-12));
  l.update(12, 3.0, cavity(2.1e-3));  // the network grew by what was pumped in since
  CHECK(l.pressure() == Approx(1e6 * std::log(2.2e-3 / 2.1e-3)).epsilon(1e-12));
  CHECK(l.fluid_volume() == l.network_volume());
}

TEST_CASE("volume control: a network larger than its fluid is dry at p = 0", "[loading][volume]") {
  volume_controlled_loading<> l;
  l.balance_steps = 0;
  l.injection_rate = 0;
  l.bulk_modulus = 1e6;
  l.update(0, 0.0, cavity(1e-3));
  l.update(1, 1e-3, cavity(1.5e-3));  // the crack opened; no fluid pumped
  CHECK(l.pressure() == 0);
  CHECK(l.fluid_volume() == Approx(1e-3));  // the fluid, not the network
  l.injection_rate = 1.0;                   // Q may change between steps
  l.update(2, 2e-3, cavity(1.5e-3));        // 1e-3 more: M = 2e-3 > V, full again
  CHECK(l.pressure() == Approx(1e6 * std::log(2e-3 / 1.5e-3)).epsilon(1e-12));
}

TEST_CASE("volume control: the fluid stiffness is bounded by the explicit step",
          "[loading][volume]") {
  volume_controlled_loading<> l;
  l.balance_steps = 0;
  l.bulk_modulus = 2.2e9;
  l.injection_rate = 1e-6;
  fluid_network<double> n = cavity(1e-6);
  n.faces = 20;
  n.face_area = 0.2;    // m
  n.face_inertia = 26;  // rho dx, kg/m^2
  l.update(0, 0.0, n);
  l.update(1, 1e-6, n);
  const double bound = l.stiffness_safety * 26 * 1e-6 / (20 * 0.01 * 1e-12);
  CHECK(l.effective_bulk_modulus() == Approx(std::min(2.2e9, bound)));
  CHECK(l.effective_bulk_modulus() < 2.2e9);
}

TEST_CASE("volume control: bad parameters name the field", "[loading][volume]") {
  volume_controlled_loading<> l;
  l.bulk_modulus = 0;
  CHECK_THROWS_WITH(l.validate(), Catch::Contains("'bulk_modulus' must be finite and > 0 Pa"));
  l.bulk_modulus = 1e9;
  l.injection_rate = -1;
  CHECK_THROWS_WITH(l.validate(), Catch::Contains("'injection_rate'"));
}
