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
#include "iksph/hourglass/ganzenmueller.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"

namespace {

struct confined : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};
struct confined_hourglass : confined {
  using hourglass = iksph::ganzenmueller_hourglass<double>;
};

struct growth {
  std::size_t steps = 0;
  double t_lo = -1, t_hi = -1;  ///< first time KE / U exceeded 1e-16 and 1e-6, s
  double max_ratio = 0;         ///< max KE / U over the samples
  double rate = 0;              ///< amplitude growth rate ln(1e10) / (2 (t_hi - t_lo)), 1/s
  double drift = 0;             ///< max |E - E0| / E0 over the samples, E = KE + U
};

/// 20 x 20 particles, dx = 1 cm, h = 1.3 dx, 3 layers, sigma_x = -10 MPa, sigma_y = -15 MPa
/// (plane strain, sigma_zz = nu (sigma_x + sigma_y)), set at t = 0 (no ramp); runs up to
/// `max_steps` steps or until KE / U exceeds `stop`, sampling every 100 steps. `amplitude`
/// (m/s) adds the smooth velocity field of the free vibrating block
/// (stability_cases.hpp, make_free_block) as the initial perturbation.
template <class Config = confined>
growth run(iksph::layer_velocity velocity, std::size_t max_steps, double amplitude = 0,
           double stop = 1e-6) {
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
  const double pi = 3.14159265358979323846, side = 20 * dx;
  for (std::size_t i = 0; i < blk.particles.n_real; ++i) {
    const vec x = blk.particles.x[i];
    blk.particles.v[i] = amplitude * vec(std::sin(pi * x[1] / side) * std::cos(pi * x[0] / side),
                                         std::sin(2 * pi * x[0] / side));
  }
  typename iksph::stepper<Config>::policies pol{kernel, eos,
                                                iksph::jaumann_hypoelastic<2>(mat.shear_modulus()),
                                                iksph::kick_drift_kick<double>(0.3)};
  pol.boundary = layer;
  iksph::stepper<Config> s(std::move(blk.particles), pol);
  const double e0 = s.kinetic_energy() + s.elastic_energy();
  growth g;
  while (s.step_count() < max_steps) {
    s.run(100);
    const double ratio = s.kinetic_energy() / s.elastic_energy();
    REQUIRE(std::isfinite(ratio));
    g.max_ratio = std::max(g.max_ratio, ratio);
    g.drift = std::max(g.drift, std::abs(s.kinetic_energy() + s.elastic_energy() - e0) / e0);
    if (g.t_lo < 0 && ratio > 1e-16) g.t_lo = s.time();
    if (ratio > stop) {
      g.t_hi = s.time();
      break;
    }
  }
  g.steps = s.step_count();
  if (g.t_lo >= 0 && g.t_hi > g.t_lo) g.rate = std::log(1e10) / (2 * (g.t_hi - g.t_lo));
  return g;
}

void show(const char* name, const growth& g) {
  std::printf(
      "confined block, %-26s: %6zu steps, max KE/U %.3e, growth %.3g 1/s, energy drift %.2e\n",
      name, g.steps, g.max_ratio, g.rate, g.drift);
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

// A finite perturbation: the layer at rest is not enough. With the velocity field of the free
// vibrating block at 1e-3 m/s (KE/U 1.2e-7 at the start) the kinetic energy grows after about
// 1e4 steps, to KE/U 1e-2 by step 12200 (measured), fed by the work of the layer's stress: the
// near-zero-energy (hourglass) modes of the uncorrected SPH lattice are unstable under the
// compressive pre-stress (none at 1/1.5 MPa over 4e4 steps; it remains at C = 0.15, without
// the clean sweeps and with the layer's density frozen). Ganzenmueller's hourglass
// control (alpha = 1) removes it: KE/U stays at the perturbation's level (measured max 1.05e-7
// over 2e4 steps). Bounds: 1e-4 (1000 times the perturbation) against 1e-6 (10 times it).
TEST_CASE("confined block: a perturbed block at rest grows without hourglass control",
          "[stability][layer]") {
  const auto plain = run(iksph::layer_velocity::at_rest, 20000, 1e-3, 1e-2);
  show("at_rest, perturbed", plain);
  const auto controlled =
      run<confined_hourglass>(iksph::layer_velocity::at_rest, 20000, 1e-3, 1e-2);
  show("at_rest + hourglass, perturbed", controlled);
  CHECK(plain.max_ratio > 1e-4);
  CHECK(controlled.max_ratio < 1e-6);
}

// Issue #15's acceptance figures with the layer at rest and hourglass control, 1e5 undamped
// steps each (26 s): from round-off KE/U stays below 1e-8 (measured max 7.1e-19); with the 1e-3 m/s
// perturbation the total energy KE + U drifts by at most 0.5% (measured max 8.4e-5). The default
// layer with hourglass control still grows at 4.3e3 1/s.
TEST_CASE("confined block: layer at rest with hourglass control, 1e5 undamped steps",
          "[stability][layer][slow]") {
  const auto quiet = run<confined_hourglass>(iksph::layer_velocity::at_rest, 100000);
  show("at_rest + hourglass", quiet);
  CHECK(quiet.steps == 100000);
  CHECK(quiet.max_ratio < 1e-8);
  const auto perturbed =
      run<confined_hourglass>(iksph::layer_velocity::at_rest, 100000, 1e-3, 1e-2);
  show("at_rest + hourglass, perturbed", perturbed);
  CHECK(perturbed.steps == 100000);
  CHECK(perturbed.drift < 5e-3);
}
