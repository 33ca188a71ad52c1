// The undamped stress layer (issue #15 item 1, docs/status.md open problem 1): a block of the
// paper's rock held by a stress layer at its in-situ stress, started in equilibrium, no damping,
// no viscosity. Measures the growth of the spurious mode from round-off for each
// layer_velocity and shows where it comes from (docs/stability.md, "The undamped stress layer").
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <utility>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"

namespace {

struct confined : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};

struct growth {
  std::size_t steps = 0;
  double t_lo = -1, t_hi = -1;  ///< first time KE / U exceeded 1e-16 and 1e-6, s
  double max_ratio = 0;         ///< max KE / U over the samples
  double rate = 0;              ///< amplitude growth rate ln(1e10) / (2 (t_hi - t_lo)), 1/s
};

/// 20 x 20 particles, dx = 1 cm, h = 1.3 dx, 3 layers, sigma_x = -10 MPa, sigma_y = -15 MPa
/// (plane strain, sigma_zz = nu (sigma_x + sigma_y)), set at t = 0 (no ramp); runs up to
/// `max_steps` steps or until KE / U exceeds 1e-6, sampling every 100 steps.
growth run(iksph::layer_velocity velocity, std::size_t max_steps) {
  using vec = iksph::vector_t<double, 2>;
  const auto mat = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
  const double dx = 0.01, h = 1.3 * dx;
  auto blk = iksph::scene::make_block<2>({vec::Zero(), vec::Constant(20 * dx)}, dx, mat.density);
  iksph::tensor_t<double, 2> far;
  far << -10e6, 0, 0, -15e6;
  const iksph::cubic_spline<2> kernel(h);
  auto layer = iksph::scene::add_stress_layer(
      blk, iksph::scene::all_sides, iksph::scene::boundary_layers(kernel.support(), dx), far);
  layer.velocity = velocity;
  const iksph::linear_eos<double> eos(mat.bulk_modulus(), mat.density);
  iksph::scene::set_uniform_stress(blk.particles, eos, far, mat.poisson * far.trace());
  iksph::stepper<confined>::policies pol{kernel, eos,
                                         iksph::jaumann_hypoelastic<2>(mat.shear_modulus()),
                                         iksph::kick_drift_kick<double>(0.3)};
  pol.boundary = layer;
  iksph::stepper<confined> s(std::move(blk.particles), pol);
  growth g;
  while (s.step_count() < max_steps) {
    s.run(100);
    const double ratio = s.kinetic_energy() / s.elastic_energy();
    REQUIRE(std::isfinite(ratio));
    g.max_ratio = std::max(g.max_ratio, ratio);
    if (g.t_lo < 0 && ratio > 1e-16) g.t_lo = s.time();
    if (ratio > 1e-6) {
      g.t_hi = s.time();
      break;
    }
  }
  g.steps = s.step_count();
  if (g.t_lo >= 0 && g.t_hi > g.t_lo) g.rate = std::log(1e10) / (2 * (g.t_hi - g.t_lo));
  return g;
}

void show(const char* name, const growth& g) {
  std::printf("confined block, layer velocity %-12s: %6zu steps, max KE/U %.3e, growth %.3g 1/s\n",
              name, g.steps, g.max_ratio, g.rate);
}

}  // namespace

// Switching one thing at a time (docs/stability.md has the full table): the growth follows the
// velocity the layer's particles carry into their real neighbours' velocity gradients. With the
// extrapolation v_g = v_q + L_q (x_g - x_q) measured 5.2e3 1/s (KE/U from round-off to 1e-6 in
// 2700 steps); with v_g = v_q 1.0e3 1/s (9100 steps); with v_g = 0 no growth from round-off
// (KE/U 3.8e-14 after 2e4 steps). Bounds: half and twice the measured rates, and 1e-10 for the
// layer at rest (about 3000 times its measured value, 1e4 times below where the others stop).
TEST_CASE("confined block: the stress layer's growing mode comes from the boundary velocity",
          "[stability][layer]") {
  const auto extrapolated = run(iksph::layer_velocity::extrapolated, 20000);
  show("extrapolated", extrapolated);
  const auto partner = run(iksph::layer_velocity::partner, 40000);
  show("partner", partner);
  const auto at_rest = run(iksph::layer_velocity::at_rest, 20000);
  show("at_rest", at_rest);
  CHECK(extrapolated.t_hi > 0);
  CHECK(extrapolated.rate > 2.6e3);
  CHECK(extrapolated.rate < 1.0e4);
  CHECK(partner.t_hi > 0);
  CHECK(partner.rate > 5e2);
  CHECK(partner.rate < 2e3);
  CHECK(partner.rate < extrapolated.rate / 2);
  CHECK(at_rest.max_ratio < 1e-10);
}

// Issue #15's acceptance figure for the round-off case: 1e5 undamped steps (0.149 s, about 1900
// P-wave transits of the block) with the kinetic energy below 1e-8 of the stored strain energy.
// Measured with the layer at rest: 1.9e-13 (9 s). The default layer exceeds 1e-6 within 2700 steps.
TEST_CASE("confined block: a layer at rest holds the in-situ state for 1e5 undamped steps",
          "[stability][layer]") {
  const auto g = run(iksph::layer_velocity::at_rest, 100000);
  show("at_rest", g);
  CHECK(g.steps == 100000);
  CHECK(g.max_ratio < 1e-8);
}
