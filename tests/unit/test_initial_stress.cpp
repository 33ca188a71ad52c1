// Initial stress fields: scene::kirsch_field (the static field around a dry hole) through
// scene::set_stress_field, against its closed-form properties and, in a stepper, against the
// uniform start that releases the far-field stress at the wall in one step.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"

#include "support/throws.hpp"

namespace {

using vec = iksph::vector_t<double, 2>;
using tens = iksph::tensor_t<double, 2>;

/// Far field of the paper's A1 case: sigma_x = 10, sigma_y = 20 MPa compression.
tens a1_far() {
  tens far;
  far << -10e6, 0, 0, -20e6;
  return far;
}

struct confined_solid : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};

}  // namespace

TEST_CASE("kirsch_field: traction-free wall, far field at infinity, in equilibrium",
          "[scene][initial_stress]") {
  const double a = 0.02, nu = 0.14;
  const vec c(0.1, -0.05);
  const iksph::scene::kirsch_field<> k{c, a, a1_far(), nu};
  const double scale = 20e6;
  // The wall: sigma n = 0 (radial and shear components of the closed form vanish at r = a).
  for (int q = 0; q < 16; ++q) {
    const double th = 2 * std::numbers::pi * q / 16;
    const vec n(std::cos(th), std::sin(th));
    const auto [s, szz] = k(c + a * (1 + 1e-12) * n);
    CHECK((s * n).norm() <= 1e-9 * scale);
    CHECK(std::abs(szz - nu * s.trace()) <= 1e-9 * scale);
  }
  // Hoop stress at the wall: 3 sigma_y - sigma_x = 50 MPa (compression) at theta = 0, and
  // 3 sigma_x - sigma_y = 10 MPa at theta = 90 deg.
  CHECK(k(c + vec(a, 0)).first(1, 1) == Approx(-50e6).epsilon(1e-12));
  CHECK(k(c + vec(0, a)).first(0, 0) == Approx(-10e6).epsilon(1e-12));
  // Far away the field tends to the far field as (a/r)^2: at r = 100 a, within 3 (a/r)^2 |far|.
  for (const double th : {0.3, 1.2, 2.5}) {
    const auto [s, szz] = k(c + 100 * a * vec(std::cos(th), std::sin(th)));
    CHECK((s - a1_far()).norm() <= 3e-4 * scale);
  }
  // Equilibrium, div sigma = 0: central differences (step 1e-5 a; truncation ~1e-10 scale / a).
  const double d = 1e-5 * a;
  double worst = 0;
  for (const double r : {1.1 * a, 1.5 * a, 3 * a})
    for (const double th : {0.1, 0.9, 2.0, 4.0}) {
      const vec x = c + r * vec(std::cos(th), std::sin(th));
      const tens dsx = (k(x + vec(d, 0)).first - k(x - vec(d, 0)).first) / (2 * d);
      const tens dsy = (k(x + vec(0, d)).first - k(x - vec(0, d)).first) / (2 * d);
      const vec div(dsx(0, 0) + dsy(0, 1), dsx(1, 0) + dsy(1, 1));
      worst = std::max(worst, div.norm() * a / scale);
    }
  std::printf("kirsch_field: max |div sigma| a / |far| = %.2e\n", worst);
  CHECK(worst <= 1e-6);
  // A wall pressure p_w loads the wall: sigma n = -p_w n.
  const iksph::scene::kirsch_field<> kp{c, a, a1_far(), nu, 5e6};
  for (const double th : {0.0, 0.7, 2.2}) {
    const vec n(std::cos(th), std::sin(th));
    CHECK((kp(c + a * (1 + 1e-12) * n).first * n + 5e6 * n).norm() <= 1e-9 * scale);
  }
  // Inside the hole: the far field.
  CHECK((k(c).first - a1_far()).norm() == 0.0);
  tens shear = a1_far();
  shear(0, 1) = shear(1, 0) = 1e6;
  iksph::testing::require_throws_naming(
      [&] {
        (void)iksph::scene::kirsch_field<>{c, a, shear, nu}(c);
      },
      "'far'");
  iksph::testing::require_throws_naming(
      [&] {
        (void)iksph::scene::kirsch_field<>{c, 0.0, a1_far(), nu}(c);
      },
      "'radius'");
}

TEST_CASE(
    "kirsch_field start: a holed plate under the A1 stresses stays quiet, the uniform start "
    "does not",
    "[scene][initial_stress][stepper]") {
  // A uniform initial stress around a hole is released at the wall in one step; the unloading
  // wave is what broke the paper's A1 well during the balance (docs/paper-reproduction.md).
  // Started from the Kirsch field, only the SPH error of the wall field is released: at
  // a/dx = 8 on the square lattice that is up to half the hoop stress at the staircase's
  // corners but small elsewhere (docs/validation.md), so the kinetic energy, quadratic in the
  // released stress, must stay below a tenth of the uniform start's (released stress below a
  // third). Measured: 0.04.
  const auto mat = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
  const double a = 0.02, dx = a / 8, h = 1.3 * dx, b = 0.1;
  const auto run = [&](bool kirsch) {
    auto blk = iksph::scene::make_block<2>({{-b, -b}, {b, b}}, dx, mat.density,
                                           {iksph::scene::circular_hole<2>{vec(0, 0), a}});
    const confined_solid::kernel kernel(h);
    const int layers = static_cast<int>(std::ceil(kernel.support() / dx));
    auto layer = iksph::scene::add_stress_layer(blk, iksph::scene::all_sides, layers, a1_far());
    const confined_solid::eos eos(mat.bulk_modulus(), mat.density);
    const iksph::scene::kirsch_field<> field{vec(0, 0), a, a1_far(), mat.poisson};
    // The layer holds the Kirsch field itself (as in the Kirsch validation case), so that the
    // finite plate has the infinite plate's equilibrium in both runs.
    for (std::size_t q = blk.particles.n_real; q < blk.particles.size(); ++q)
      layer.sigma_particle.push_back(field(blk.particles.x[q]).first);
    if (kirsch)
      iksph::scene::set_stress_field(blk.particles, eos, field);
    else
      iksph::scene::set_uniform_stress(blk.particles, eos, a1_far(),
                                       mat.poisson * a1_far().trace());
    iksph::stepper<confined_solid>::policies pol{kernel, eos,
                                                 confined_solid::stress_model(mat.shear_modulus())};
    pol.boundary = layer;
    iksph::stepper<confined_solid> s(std::move(blk.particles), pol);
    double ke = 0;
    for (int k = 0; k < 300; ++k) {
      s.step();
      ke = std::max(ke, s.kinetic_energy());
    }
    return ke;
  };
  const double ke_uniform = run(false), ke_kirsch = run(true);
  std::printf(
      "holed plate, A1 stresses, 300 undamped steps: max kinetic energy %.3e J/m "
      "(uniform start), %.3e J/m (Kirsch start), ratio %.3g\n",
      ke_uniform, ke_kirsch, ke_kirsch / ke_uniform);
  REQUIRE(ke_uniform > 0);
  CHECK(ke_kirsch < 0.1 * ke_uniform);
}
