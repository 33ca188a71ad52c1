// Validation case: energy and momentum of a freely vibrating elastic block.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>

#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/scene/block.hpp"

namespace iksph::cases {

struct conservation_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;
  double side = 0.1;        ///< block side, m
  int cells = 20;           ///< particles per side
  double amplitude = 0.05;  ///< vibration velocity amplitude, m/s (strain ~ 2e-5)
  double drift = 0.3;       ///< uniform translation velocity, m/s (tests momentum)
  double h_over_dx = 1.3;
  double cfl = 0.3;
  std::size_t steps = 10000;
};

struct conservation_result {
  double energy_drift = 0;    ///< |E(end) - E(0)| / E(0), E = kinetic + elastic
  double energy_max_dev = 0;  ///< max_t |E(t) - E(0)| / E(0)
  double momentum_error = 0;  ///< |P(end) - P(0)| / (sum m |v|(0))
  std::size_t particles = 0, steps = 0;
  double seconds = 0;
};

/// A free block (no boundary particles, no constraints, no viscosity) with a
/// smooth vibration field plus a translation, run for `steps` steps.
template <class Config>
conservation_result run_conservation(const conservation_parameters& prm) {
  constexpr int D = Config::dimension;
  using st = stepper<Config>;
  using vec = vector_t<double, D>;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = prm.side / prm.cells, h = prm.h_over_dx * dx, pi = 3.14159265358979323846;
  auto blk = scene::make_block<D>({vec::Zero(), vec::Constant(prm.side)}, dx, mat.density);
  auto& p = blk.particles;
  double ref = 0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    const vec& x = p.x[i];
    vec v = vec::Constant(prm.drift);
    v[0] += prm.amplitude * std::sin(pi * x[1] / prm.side) * std::cos(pi * x[0] / prm.side);
    v[1] += prm.amplitude * std::sin(2 * pi * x[0] / prm.side);
    p.v[i] = v;
    ref += p.mass[i] * v.norm();
  }
  typename st::policies pol{
      typename Config::kernel(h), typename Config::eos(mat.bulk_modulus(), mat.density),
      typename Config::stress_model(mat.shear_modulus()), typename Config::integrator(prm.cfl)};
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  conservation_result res;
  res.particles = s.particles().n_real;
  const vec p0 = s.momentum();
  // Energy of the vibration: the translation's kinetic energy is constant and left out.
  auto energy = [&] {
    const vec u = s.momentum() / (double(res.particles) * s.particles().mass[0]);
    double k = 0;
    for (std::size_t i = 0; i < s.particles().n_real; ++i)
      k += 0.5 * s.particles().mass[i] * (s.particles().v[i] - u).squaredNorm();
    return k + s.elastic_energy();
  };
  const double e0 = energy();
  for (std::size_t n = 0; n < prm.steps; ++n) {
    s.step();
    if (n % 50 == 0)
      res.energy_max_dev = std::max(res.energy_max_dev, std::abs(energy() - e0) / e0);
  }
  res.energy_drift = std::abs(energy() - e0) / e0;
  res.energy_max_dev = std::max(res.energy_max_dev, res.energy_drift);
  res.momentum_error = (s.momentum() - p0).norm() / ref;
  res.steps = s.step_count();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace iksph::cases
