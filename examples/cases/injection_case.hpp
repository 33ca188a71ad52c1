// Volume-controlled injection into a static crack (issue #17 item 1): the pressurised-crack
// geometry of crack_case.hpp (a one-particle-wide water band |x| < a in a plate held at the
// exact field), filled by a pump instead of a prescribed pressure. The network's opening is
// measured from the contact model's face partners (core/network_volume.hpp), the pressure comes
// from the fluid mass balance (loading/volume_control.hpp), and both are compared with Sneddon:
// the crack's volume at net pressure dp is C dp, C = 2 pi (1 - nu^2) a^2 / E (plane strain).
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "iksph/analytic/crack.hpp"
#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/loading/volume_control.hpp"
#include "iksph/scene/block.hpp"

#include "crack_case.hpp"
#include "damped_plate.hpp"

namespace iksph::cases {

/// The pump of the injection case: it injects `volume` (m^2) at a constant rate over
/// `ramp_time` (s), then stops; the run ends `hold_time` (s) later, damped (quasi-static).
struct injection_parameters {
  crack_parameters crack;  ///< geometry, rock, resolution; `pressure` is the target net pressure
  double initial_volume_fraction = 0.01;  ///< the notch's volume, as a fraction of C dp
  double bulk_modulus = 2.2e9;            ///< K_f, Pa
  double ramp_periods = 20;  ///< injection time in units of the plate's lowest period 2b / c_s
  double hold_periods = 10;  ///< after the injection
  /// With cubic-law flow (a Config whose fluid_loading is cubic_law_loading, fed at the crack's
  /// centre; no notch volume): the fluid's viscosity (Pa s) and residual aperture (m).
  double viscosity = 1e-3, min_aperture = 1e-8;
};

struct injection_sample {
  double t, pressure, injected, network, fluid, opening;
};

struct injection_result {
  double dx = 0;
  std::size_t particles = 0, steps = 0, segments = 0, failures = 0;
  double compliance = 0;         ///< C = 2 pi (1 - nu^2) a^2 / E, m^2/Pa (Sneddon)
  double injected = 0;           ///< V_inj, m^2
  double initial_volume = 0;     ///< V_0, m^2
  double expected_pressure = 0;  ///< p from V_0 + V_inj = (V_0 + C p) exp(p / K_f), Pa
  double pressure = 0;           ///< the run's final p, Pa
  double opening = 0;            ///< the measured crack opening volume at the end, m^2
  double sneddon_opening = 0;    ///< C p at the run's final p, m^2
  /// Volume control: max |V_fluid - V_network| / V_inj over the samples; with flow the content
  /// balance |V_inj - content gained| / V_inj at the end.
  double balance_error = 0;
  double effective_bulk_modulus = 0;  ///< the model's K at the end (at most K_f), Pa
  double seconds = 0;
  std::vector<injection_sample> history;
  /// The crack particles' (x, pressure) when the pump stops (uniform under instant flow).
  std::vector<std::pair<double, double>> ramp_profile;
};

/// The fluid's volume a model reports: volume control's fluid volume; with flow, the network's
/// volume (every node full) less the dry part, from the content gained.
template <class L>
double fluid_of(const L& l) {
  if constexpr (requires { l.fluid_volume(); })
    return l.fluid_volume();
  else
    return l.network_volume();
}

/// Runs the crack of `prm.crack` under volume control: `Config` is a contact configuration
/// (e.g. presets::hydrofrac<2> with fracture = no_fracture) whose fluid_loading is
/// volume_controlled_loading<double>. The pump injects C dp (1 + ...) so that Sneddon's crack
/// would sit at the net pressure prm.crack.pressure; the plate's layer carries the Westergaard
/// field of that pressure (exact at the expected end state).
///
/// `after_step(s)`, when given, is called after every step (a test may checkpoint or restore).
template <class Config>
injection_result run_injected_crack(const injection_parameters& prm,
                                    const std::function<void(stepper<Config>&)>& after_step = {}) {
  static_assert(Config::dimension == 2, "run_injected_crack: Config::dimension must be 2");
  using st = stepper<Config>;
  using vec = vector_t<double, 2>;
  using ten = tensor_t<double, 2>;
  const crack_parameters& cp = prm.crack;
  cp.validate();
  const auto mat = elastic_material<>::from_young(cp.young, cp.poisson, cp.density);
  const double a = cp.half_length, b = cp.half_width, nu = cp.poisson;
  const double dx = a / cp.cells_per_half_length, h = cp.h_over_dx * dx;
  const double dp = cp.pressure - cp.sy;
  auto blk = scene::make_block<2>({vec(-b, -b - dx / 2), vec(b, b + dx / 2)}, dx, mat.density);
  const std::int64_t row0 = blk.cells[1] / 2;
  std::vector<std::size_t> crack;  // the water band's particles, by x
  std::size_t centre =
      static_cast<std::size_t>(blk.site[static_cast<std::size_t>(blk.site_index({0, row0}))]);
  for (std::int64_t kx = 0; kx < blk.cells[0]; ++kx) {
    const auto i =
        static_cast<std::size_t>(blk.site[static_cast<std::size_t>(blk.site_index({kx, row0}))]);
    if (std::abs(blk.particles.x[i][0]) < a)
      blk.particles.state[i] = static_cast<std::uint8_t>(particle_state::water), crack.push_back(i);
    if (std::abs(blk.particles.x[i][0]) < std::abs(blk.particles.x[centre][0])) centre = i;
  }
  ten far;
  far << -cp.sx, 0, 0, -cp.sy;
  const auto kernel = typename Config::kernel(h);
  const int layers = static_cast<int>(std::ceil(kernel.support() / dx));
  auto layer = scene::add_stress_layer(blk, scene::all_sides, layers, far);
  for (std::size_t k = 0; k < blk.particles.boundary_count(); ++k) {
    const vec& xg = blk.particles.x[blk.particles.n_real + k];
    const auto w = analytic::westergaard(dp, a, nu, xg[0], xg[1]);
    ten s;
    s << w.xx, w.xy, w.xy, w.yy;
    layer.sigma_particle.push_back(ten(s + far));
  }
  auto pol =
      damped_plate_policies<Config>(blk, kernel, mat, layer, far, -nu * (cp.sx + cp.sy), cp.cfl, b);
  for (std::size_t i = 0; i < blk.particles.n_real; ++i)
    if (blk.particles.state[i] != static_cast<std::uint8_t>(particle_state::intact))
      pol.contact.set_crack_plane(blk.particles.n_real, i, vec(0, 1));

  injection_result res;
  res.dx = dx;
  res.compliance = 2 * 3.14159265358979323846 * (1 - nu * nu) * a * a / cp.young;
  res.initial_volume = prm.initial_volume_fraction * res.compliance * dp;
  // V_0 + V_inj = (V_0 + C dp) exp(dp / K_f): the volume that puts Sneddon's crack at dp.
  res.injected = (res.initial_volume + res.compliance * dp) * std::exp(dp / prm.bulk_modulus) -
                 res.initial_volume;
  const double period = 2 * b / mat.s_wave_speed();
  const double ramp = prm.ramp_periods * period, end = ramp + prm.hold_periods * period;
  auto& fl = pol.fluid_loading;
  fl.balance_steps = 0;
  fl.bulk_modulus = prm.bulk_modulus;
  fl.injection_rate = res.injected / ramp;
  if constexpr (requires { fl.source_particle; }) {
    // Cubic-law flow (loading/cubic_law_loading.hpp): the pump feeds the crack's centre.
    fl.source_particle = static_cast<std::int64_t>(centre);
    fl.viscosity = prm.viscosity;
    fl.min_aperture = prm.min_aperture;
  } else {
    fl.initial_volume = res.initial_volume;
  }
  fl.validate();

  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  res.particles = s.particles().n_real;
  std::size_t next_sample = 0;
  while (s.time() < end) {
    if (s.time() >= ramp && s.policy().fluid_loading.injection_rate != 0) {
      // The pump stops: the volume injected so far is what the end state must hold.
      s.policy().fluid_loading.injection_rate = 0;
      for (const std::size_t i : crack)
        res.ramp_profile.emplace_back(s.particles().x[i][0],
                                      s.policy().fluid_loading.pressure_at(i, s.particles().x[i]));
    }
    s.step();
    if (after_step) after_step(s);
    if (s.step_count() >= next_sample) {
      const auto& l = s.policy().fluid_loading;
      res.history.push_back({s.time(), l.pressure(), l.injected_volume(), l.network_volume(),
                             fluid_of(l), l.network().opening});
      next_sample += 200;
    }
  }
  const auto& l = s.policy().fluid_loading;
  res.steps = s.step_count();
  res.failures = s.events().size();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.pressure = l.pressure();
  if constexpr (requires { l.min_bulk_modulus(); }) {
    res.effective_bulk_modulus = l.min_bulk_modulus();
    res.balance_error = l.mass_balance_error();
  } else {
    res.effective_bulk_modulus = l.effective_bulk_modulus();
  }
  res.injected = l.injected_volume();
  res.opening = l.network().opening;
  res.segments = l.network().segments;
  res.sneddon_opening = res.compliance * (res.pressure - cp.sy);
  // The expected pressure for the injected volume (Newton on (V_0 + C p) e^{p/K} = V_0 + V_inj).
  double p = dp;
  for (int it = 0; it < 50; ++it) {
    const double e = std::exp(p / prm.bulk_modulus);
    const double f =
        (res.initial_volume + res.compliance * p) * e - res.initial_volume - res.injected;
    const double df =
        res.compliance * e + (res.initial_volume + res.compliance * p) * e / prm.bulk_modulus;
    p -= f / df;
  }
  res.expected_pressure = p + cp.sy;
  // Volume control: the network is full or dry at p = 0, so the fluid must fill it exactly while
  // p > 0. (With flow, part of the network may be dry at any time: the lag; the balance is the
  // flow's content, set above.)
  if constexpr (!requires { l.min_bulk_modulus(); })
    for (const auto& h : res.history)
      if (h.injected > 0)
        res.balance_error =
            std::max(res.balance_error, std::abs(h.fluid - h.network) / res.injected);
  return res;
}

}  // namespace iksph::cases
