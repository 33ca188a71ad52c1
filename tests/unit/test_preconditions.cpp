// Preconditions of the library API (issue #6): bad elastic constants, smoothing lengths,
// empty or non-finite particle sets, particles and fractures outside the domain are refused up
// front with a std::invalid_argument naming the field (and its allowed range).
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/kernel/kernels.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/scene/fracture_network.hpp"

#include "support/throws.hpp"

namespace {

using iksph::testing::require_throws_naming;
using vec2 = iksph::vector_t<double, 2>;
using mat = iksph::elastic_material<double>;
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
const iksph::tensor_t<double, 2> zero_stress = iksph::tensor_t<double, 2>::Zero();

/// The message of the std::invalid_argument thrown by f ("" if none).
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

template <class K>
void check_kernel_h() {
  for (const double h : {0.0, -1e-3, qnan, inf})
    require_throws_naming([h] { (void)K(h); }, "smoothing length h");
  CHECK(message_of([] { (void)K(0.0); }).find("0 < h < inf") != std::string::npos);
  CHECK(K(1e-3).h() == 1e-3);
}

using solid = iksph::presets::elastic_solid<2>;
using st = iksph::stepper<solid>;

st::policies policies_for(double dx) {
  const auto m = mat::from_young(17e9, 0.14, 2600);
  return {iksph::cubic_spline<2>(1.3 * dx), iksph::linear_eos<>(m.bulk_modulus(), m.density),
          iksph::jaumann_hypoelastic<2>(m.shear_modulus()), iksph::kick_drift_kick<>(0.3)};
}

}  // namespace

TEST_CASE("elastic constants: E <= 0 and nu outside (-1, 0.5) are refused with the range",
          "[preconditions]") {
  for (const double e : {0.0, -1e9, qnan, inf})
    require_throws_naming([e] { (void)mat::from_young(e, 0.25, 2600); }, "'E'");
  CHECK(message_of([] { (void)mat::from_young(0, 0.25, 2600); }).find("> 0 Pa") !=
        std::string::npos);
  for (const double nu : {-1.0, -1.5, 0.5, 0.6, qnan})
    require_throws_naming([nu] { (void)mat::from_young(1e9, nu, 2600); }, "'nu'");
  CHECK(message_of([] { (void)mat::from_young(1e9, 0.5, 2600); }).find("(-1, 0.5)") !=
        std::string::npos);
  for (const double rho : {0.0, -1.0, qnan})
    require_throws_naming([rho] { (void)mat::from_young(1e9, 0.25, rho); }, "'rho0'");
  // The extremes just inside the open interval are accepted.
  CHECK(mat::from_young(1e9, 0.49, 2600).bulk_modulus() > 0);
  CHECK(mat::from_young(1e9, -0.99, 2600).bulk_modulus() > 0);
}

TEST_CASE("kernels: h <= 0 or not finite is refused by every kernel", "[preconditions]") {
  check_kernel_h<iksph::cubic_spline<2>>();
  check_kernel_h<iksph::cubic_spline<3>>();
  check_kernel_h<iksph::wendland_c2<2>>();
  check_kernel_h<iksph::wendland_c2<3>>();
  check_kernel_h<iksph::quintic_spline<2>>();
  check_kernel_h<iksph::quintic_spline<3>>();
}

TEST_CASE("empty particle sets are refused by validate, the stepper and the scene tools",
          "[preconditions]") {
  iksph::particle_set<2> empty;
  require_throws_naming([&] { empty.validate(); }, "n_real");
  CHECK(message_of([&] { empty.validate(); }).find("empty") != std::string::npos);
  require_throws_naming([&] { st s(empty, policies_for(0.01)); }, "n_real");
  iksph::scene::fracture_network<> net;
  net.hydraulic.push_back({vec2(0, 0), vec2(0.1, 0)});
  require_throws_naming([&] { iksph::scene::mark_domain(empty, net, 0.01, 0.005); }, "empty");
  iksph::scene::lattice_block<2> no_block;
  require_throws_naming(
      [&] {
        (void)iksph::scene::add_stress_layer(no_block, iksph::scene::all_sides, 3, zero_stress);
      },
      "no real particles");
}

TEST_CASE("non-finite particle fields are refused naming the field", "[preconditions]") {
  const auto good = iksph::scene::make_block<2>({{0, 0}, {0.1, 0.1}}, 0.02, 2600.0).particles;
  auto broken = [&](auto&& edit, const char* field) {
    auto ps = good;
    edit(ps);
    require_throws_naming([&] { ps.validate(); }, field);
    require_throws_naming([&] { st s(ps, policies_for(0.02)); }, field);
  };
  broken([](auto& ps) { ps.v[2].y() = qnan; }, "'v'");
  broken([](auto& ps) { ps.x0[1].x() = inf; }, "'x0'");
  broken([](auto& ps) { ps.p[0] = qnan; }, "'p'");
  broken([](auto& ps) { ps.tau[4](0, 1) = inf; }, "'tau'");
  broken([](auto& ps) { ps.tau_zz[4] = qnan; }, "'tau_zz'");
  broken([](auto& ps) { ps.e[3] = qnan; }, "'e'");
  broken([](auto& ps) { ps.mass[3] = inf; }, "'mass'");
  broken([](auto& ps) { ps.rho[3] = qnan; }, "'rho'");
  broken([](auto& ps) { ps.fixed[0] = 8; }, "'fixed'");
  CHECK(message_of([&] {
          auto ps = good;
          ps.rho[3] = -1;
          ps.validate();
        }).find("> 0 kg/m^3") != std::string::npos);
}

TEST_CASE("stepper options out of range are refused", "[preconditions]") {
  const auto ps = iksph::scene::make_block<2>({{0, 0}, {0.1, 0.1}}, 0.02, 2600.0).particles;
  iksph::stepper_options<double, 2> opt;
  opt.fixed_dt = -1;
  require_throws_naming([&] { st s(ps, policies_for(0.02), opt); }, "'fixed_dt'");
  opt = {};
  opt.skin_factor = qnan;
  require_throws_naming([&] { st s(ps, policies_for(0.02), opt); }, "'skin_factor'");
  require_throws_naming([] { iksph::kick_drift_kick<>(0.0); }, "'cfl'");
  require_throws_naming([] { iksph::kick_drift_kick<>(1.5); }, "'cfl'");
}

TEST_CASE("particles outside the domain are refused by the scene tools", "[preconditions]") {
  using iksph::scene::make_block;
  const iksph::scene::box<2> unit{{0, 0}, {1, 1}};
  // A hole that is not strictly inside the box, or with a non-finite centre.
  require_throws_naming([&] { make_block<2>(unit, 0.1, 1000.0, {{{1.5, 0.5}, 0.1}}); }, "hole");
  require_throws_naming(
      [&] {
        make_block<2>(unit, 0.1, 1000.0, {{{qnan, 0.5}, 0.1}});
      },
      "'centre'");
  // A stress layer around a block whose particles were moved out of its box.
  auto b = make_block<2>(unit, 0.1, 1000.0);
  b.particles.x[0].x() = -0.01;
  require_throws_naming(
      [&] { (void)iksph::scene::add_stress_layer(b, iksph::scene::all_sides, 3, zero_stress); },
      "'domain'");
  CHECK(b.particles.boundary_count() == 0);
  // A perturbation below dx/2 keeps the lattice inside: accepted.
  auto ok = make_block<2>(unit, 0.1, 1000.0);
  ok.particles.x[0] += vec2(-0.04, 0.04);
  CHECK_NOTHROW(iksph::scene::add_stress_layer(ok, iksph::scene::all_sides, 3, zero_stress));
  // Called twice: refused.
  require_throws_naming(
      [&] { (void)iksph::scene::add_stress_layer(ok, iksph::scene::all_sides, 3, zero_stress); },
      "boundary particles");
}

TEST_CASE("fractures and wells outside the domain, or in a hole, are refused", "[preconditions]") {
  using net_t = iksph::scene::fracture_network<double>;
  auto b = iksph::scene::make_block<2>({vec2(0, 0), vec2(1, 1)}, 0.02, 2600.0,
                                       {{{0.5, 0.5}, 0.2}});  // a hole of radius 0.2 m
  const auto before = b.particles.state;
  const double d = 0.012, sp = 0.005;
  {
    net_t n;  // crosses the right side of the block
    n.natural.push_back({vec2(0.8, 0.8), vec2(1.2, 0.8)});
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "natural");
  }
  {
    net_t n;  // wholly outside
    n.hydraulic.push_back({vec2(2, 2), vec2(3, 2)});
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "hydraulic");
  }
  {
    net_t n;  // inside the bounding box but within the hole: marks nothing
    n.hydraulic.push_back({vec2(0.45, 0.5), vec2(0.55, 0.5)});
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); },
                          "marks no particle");
  }
  {
    net_t n;  // a well inside the hole
    n.wells.push_back({vec2(0.5, 0.5), 0.05});
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); },
                          "marks no particle");
  }
  for (const double r : {0.0, -0.1, qnan, inf}) {
    net_t n;
    n.wells.push_back({vec2(0.2, 0.2), r});
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "'radius'");
  }
  {
    net_t n;
    n.wells.push_back({vec2(qnan, 0.2), 0.05});
    require_throws_naming([&] { iksph::scene::mark_domain(b.particles, n, d, sp); }, "'centre'");
  }
  CHECK(b.particles.state == before);  // nothing was marked by the calls that threw
  {
    net_t n;  // the same segment outside the hole is fine
    n.hydraulic.push_back({vec2(0.1, 0.1), vec2(0.2, 0.1)});
    CHECK_NOTHROW(iksph::scene::mark_domain(b.particles, n, d, sp));
  }
}
