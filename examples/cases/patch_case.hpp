// Validation case: a block under prescribed confining stress settles to the uniform state (patch
// test).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <random>

#include "iksph/base/material.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/scene/block.hpp"

namespace iksph::cases {

struct patch_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;
  double side = 0.2;  ///< block side, m
  int cells = 32;     ///< particles per side
  double sx = 10e6, sy = 5e6,
         sz = 7.5e6;  ///< confining stresses, Pa, compression positive (sz: 3D only)
  double h_over_dx = 1.3;
  double cfl = 0.3;
  double perturbation = 0;       ///< random lattice perturbation, fraction of dx
  std::size_t ramp_steps = 200;  ///< confining stress ramp
  std::size_t max_steps = 20000;
  double settle_tolerance = 1e-7;  ///< stop when kinetic energy / elastic energy < tol
};

struct patch_result {
  double max_error =
      0;  ///< max over interior particles and components of |sigma - sigma_far| / max|sigma_far|
  double mean_error = 0;  ///< mean of the same
  std::size_t particles = 0, interior = 0, steps = 0;
  double seconds = 0;
};

/// Builds a block at rest and stress free, ramps the confining stress of a
/// stress layer on all sides, relaxes with dynamic relaxation and measures
/// the deviation from the uniform far-field state in the interior (farther
/// than side/4 from every side). `Config::boundary` must be stress_layer.
template <class Config>
patch_result run_patch(const patch_parameters& prm) {
  constexpr int D = Config::dimension;
  using st = stepper<Config>;
  using vec = vector_t<double, D>;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = prm.side / prm.cells, h = prm.h_over_dx * dx;
  auto blk = scene::make_block<D>({vec::Zero(), vec::Constant(prm.side)}, dx, mat.density);
  if (prm.perturbation > 0) {
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-prm.perturbation * dx, prm.perturbation * dx);
    for (std::size_t i = 0; i < blk.particles.n_real; ++i)
      for (int d = 0; d < D; ++d) blk.particles.x[i][d] += u(gen);
    blk.particles.x0 = blk.particles.x;
  }
  tensor_t<double, D> far = tensor_t<double, D>::Zero();
  far(0, 0) = -prm.sx;
  far(1, 1) = -prm.sy;
  if constexpr (D == 3) far(2, 2) = -prm.sz;
  const auto kernel = typename Config::kernel(h);
  const int layers = static_cast<int>(std::ceil(kernel.support() / dx));
  auto layer = scene::add_stress_layer(blk, scene::all_sides, layers, far, prm.ramp_steps);
  typename st::policies pol{kernel, typename Config::eos(mat.bulk_modulus(), mat.density),
                            typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(prm.cfl)};
  pol.boundary = layer;
  pol.integrator.set_damping(2 * 3.14159265358979 * mat.s_wave_speed() / prm.side);
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  while (s.step_count() < prm.max_steps) {
    s.run(100);
    if (s.step_count() > prm.ramp_steps &&
        s.kinetic_energy() < prm.settle_tolerance * s.elastic_energy())
      break;
  }
  patch_result res;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.steps = s.step_count();
  const auto& ps = s.particles();
  res.particles = ps.n_real;
  const double scale = far.cwiseAbs().maxCoeff(), margin = prm.side / 4;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    bool inside = true;
    for (int d = 0; d < D; ++d)
      inside = inside && ps.x0[i][d] > margin && ps.x0[i][d] < prm.side - margin;
    if (!inside) continue;
    const double e = (ps.stress(i) - far).cwiseAbs().maxCoeff() / scale;
    res.max_error = std::max(res.max_error, e);
    res.mean_error += e;
    ++res.interior;
  }
  res.mean_error /= double(std::max<std::size_t>(res.interior, 1));
  return res;
}

}  // namespace iksph::cases
