// Validation case: the clamped oscillating plate of Gray, Monaghan & Swift (2001).
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <vector>

#include "iksph/analytic/beam.hpp"
#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/scene/block.hpp"

namespace iksph::cases {

struct plate_parameters {
  double young = 2e6, poisson = 0.3975, density = 1000;  // Gray et al. 2001
  double length = 0.2;                                   ///< free length L, m
  double thickness = 0.02;                               ///< H, m
  double clamp = 0.05;                                   ///< clamped length behind x = 0, m
  int cells_across = 10;                                 ///< particles across H
  double vf = 0.01;  ///< initial amplitude factor V_f (<= 0.01: linear regime)
  double h_over_dx = 1.3;
  double cfl = 0.3;
  double periods = 1.25;  ///< simulated time in thin-plate periods
};

struct plate_result {
  double period = 0, exact = 0, relative_error = 0;
  double max_deflection = 0;  ///< largest tip deflection, m
  std::size_t particles = 0, steps = 0;
  double seconds = 0;
  std::vector<double> times, tip;  ///< mean vertical displacement of the tip particles, m
};

/// Plate [-clamp, L] x [-H/2, H/2]; particles with x < 0 are held fixed
/// (clamped); the free part starts with the first-mode velocity profile. The
/// period is twice the time between the first downward and the next upward
/// zero crossing of the mean tip deflection.
/// `configure(policies&)` may adjust the policies (e.g. hourglass control)
/// before the stepper is built.
template <class Config, class Configure = void (*)(typename stepper<Config>::policies&)>
plate_result run_plate(
    const plate_parameters& prm, Configure configure = [](typename stepper<Config>::policies&) {}) {
  using st = stepper<Config>;
  using vec = vector_t<double, 2>;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = prm.thickness / prm.cells_across, h = prm.h_over_dx * dx;
  auto blk = scene::make_block<2>(
      {vec(-prm.clamp, -prm.thickness / 2), vec(prm.length, prm.thickness / 2)}, dx, mat.density);
  auto& p = blk.particles;
  const double c0 = mat.bulk_sound_speed();
  std::vector<std::size_t> tip;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (p.x[i][0] < 0)
      p.fixed[i] = fix_all;
    else
      p.v[i][1] = analytic::plate_mode_velocity(p.x[i][0], prm.length, prm.vf, c0);
    if (p.x[i][0] > prm.length - dx) tip.push_back(i);
  }
  typename st::policies pol{
      typename Config::kernel(h), typename Config::eos(mat.bulk_modulus(), mat.density),
      typename Config::stress_model(mat.shear_modulus()), typename Config::integrator(prm.cfl)};
  configure(pol);
  plate_result res;
  res.exact = 2 * 3.14159265358979323846 /
              analytic::plate_omega(prm.young, prm.poisson, prm.density, prm.length, prm.thickness);
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  res.particles = s.particles().n_real;
  // Zero crossings of the tip deflection, linearly interpolated: down at
  // about T/2, up again at about T. Crossings are armed only after the
  // deflection passed 10% of its largest value, so jitter cannot fire them.
  double t_down = -1, t_up = -1, prev = 0, prev_t = 0;
  bool armed = false;
  while (s.time() < prm.periods * res.exact && t_up < 0) {
    s.step();
    double y = 0;
    for (std::size_t i : tip) y += s.particles().x[i][1] - s.particles().x0[i][1];
    y /= double(tip.size());
    res.times.push_back(s.time());
    res.tip.push_back(y);
    res.max_deflection = std::max(res.max_deflection, std::abs(y));
    if (std::abs(y) > 0.1 * res.max_deflection && res.max_deflection > 0) armed = true;
    const bool down = prev > 0 && y <= 0, up = prev < 0 && y >= 0;
    if (armed && ((down && t_down < 0) || (up && t_down > 0))) {
      const double tc = prev_t + (s.time() - prev_t) * prev / (prev - y);
      (down ? t_down : t_up) = tc;
      armed = false;
    }
    prev = y;
    prev_t = s.time();
  }
  res.steps = s.step_count();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.period = t_up > 0 ? 2 * (t_up - t_down) : 0;
  res.relative_error = std::abs(res.period - res.exact) / res.exact;
  return res;
}

}  // namespace iksph::cases
