// Validation case: a P-wave pulse in a laterally constrained bar travels at c_p.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <vector>

#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/scene/block.hpp"

namespace iksph::cases {

struct wave_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;
  double dx = 0.005;        ///< spacing, m
  int length = 120;         ///< particles along x
  int width = 80;           ///< particles across (each lateral direction)
  int band = 10;            ///< half-width of the central band that is measured, in dx
  double pulse_width = 6;   ///< Gaussian sigma of the initial velocity pulse, in dx
  double amplitude = 0.01;  ///< peak velocity, m/s (strain ~ amplitude / c_p)
  double travel = 30;       ///< distance the pulse centroid is followed, in dx
  double h_over_dx = 1.3;
  double cfl = 0.3;
};

struct wave_result {
  double speed = 0, exact = 0, relative_error = 0;
  std::size_t particles = 0, steps = 0;
  double seconds = 0;
  std::vector<double> times, centroids;  ///< centroid of the right-going pulse, m, vs time, s
};

/// A block of length x width^(D-1) particles with every lateral velocity
/// component held at zero (uniaxial strain, so the P wave travels at
/// c_p = sqrt((K + 4G/3)/rho) in plane strain and 3D alike). An initial
/// plane Gaussian velocity pulse splits into two halves moving at -+c_p; the
/// energy centroid of the right-going half, over the central band of rows
/// that the free lateral surfaces cannot reach during the measurement
/// (their disturbance travels inward at c_s), is fitted by a line.
template <class Config>
wave_result run_wave(const wave_parameters& prm) {
  constexpr int D = Config::dimension;
  using st = stepper<Config>;
  using vec = vector_t<double, D>;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = prm.dx, h = prm.h_over_dx * dx;
  vec hi = vec::Constant(prm.width * dx);
  hi[0] = prm.length * dx;
  auto blk = scene::make_block<D>({vec::Zero(), hi}, dx, mat.density);
  const double x0 = hi[0] / 2, w = prm.pulse_width * dx, band = prm.band * dx;
  for (std::size_t i = 0; i < blk.particles.n_real; ++i) {
    const double u = (blk.particles.x[i][0] - x0) / w;
    blk.particles.v[i][0] = prm.amplitude * std::exp(-0.5 * u * u);
    blk.particles.fixed[i] = static_cast<std::uint8_t>(fix_all & ~fix_x);
  }
  typename st::policies pol{
      typename Config::kernel(h), typename Config::eos(mat.bulk_modulus(), mat.density),
      typename Config::stress_model(mat.shear_modulus()), typename Config::integrator(prm.cfl)};
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  wave_result res;
  res.exact = mat.p_wave_speed();
  res.particles = s.particles().n_real;
  const double t_end = prm.travel * dx / res.exact, t_start = 3 * w / res.exact;
  while (s.time() < t_start + t_end) {
    s.step();
    if (s.time() < t_start) continue;
    double m0 = 0, m1 = 0;
    const auto& ps = s.particles();
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      if (ps.x0[i][0] <= x0) continue;
      bool central = true;
      for (int d = 1; d < D; ++d) central = central && std::abs(ps.x0[i][d] - hi[d] / 2) < band;
      if (!central) continue;
      const double e = ps.v[i][0] * ps.v[i][0];
      m0 += e;
      m1 += e * ps.x0[i][0];
    }
    res.times.push_back(s.time());
    res.centroids.push_back(m1 / m0);
  }
  res.steps = s.step_count();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double n = double(res.times.size());
  double st_ = 0, sc = 0, stt = 0, stc = 0;
  for (std::size_t k = 0; k < res.times.size(); ++k) {
    st_ += res.times[k];
    sc += res.centroids[k];
    stt += res.times[k] * res.times[k];
    stc += res.times[k] * res.centroids[k];
  }
  res.speed = (n * stc - st_ * sc) / (n * stt - st_ * st_);
  res.relative_error = std::abs(res.speed - res.exact) / res.exact;
  return res;
}

}  // namespace iksph::cases
