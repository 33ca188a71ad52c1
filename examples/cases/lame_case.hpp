// Validation case: a disc with a water-filled, pressurised hole and a free rim (exact Lame
// solution).
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "iksph/analytic/kirsch.hpp"
#include "iksph/base/material.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/stepper.hpp"

#include "breakdown_case.hpp"
#include "relax.hpp"

namespace iksph::cases {

/// Parameters of the Lame case (SI units).
struct lame_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;  // the paper's rock
  double radius = 0.05;                                 ///< hole radius a, m
  double outer_radius = 0.25;                           ///< disc radius b, m (free rim)
  double pressure = 20e6;  ///< water pressure p in the hole, Pa (compression positive)
  int cells_per_radius = 8;
  /// Concentric rings of spacing dx (a smooth wall, as cases::detail::build_rings) instead of
  /// the square lattice, whose staircase wall concentrates the hoop stress at its corners.
  bool rings = true;
  double h_over_dx = 1.3;
  double cfl = 0.2;
  double settle_tolerance = 1e-4;  ///< stop when the largest stress change per check < tol * p
  std::size_t max_steps = 20000;
  std::size_t check_every = 100;
};

/// One particle of the radial profile: radius, SPH and closed-form stresses (tension positive), Pa.
struct lame_sample {
  double r, srr, stt, srr_exact, stt_exact;
};

struct lame_result {
  double dx = 0;
  double error_l2 = 0;  ///< relative L2 of (s_rr, s_tt) over a + 2dx <= r <= b - 2dx
  double error_rr = 0, error_tt = 0;
  std::size_t particles = 0, steps = 0;
  double seconds = 0;
  std::vector<lame_sample> samples;  ///< every solid particle, r >= a
};

/// A disc of radius b, particles on concentric rings (or a square lattice) of spacing
/// dx = a / cells_per_radius; the particles with r < a are water particles at pressure p (the
/// 2P-IKSPH load, paper Eq. 6-9), the rim r = b is free. Relaxed with damping until the stresses
/// stop changing, then compared with the exact plane-strain Lame solution s_rr = k (1 - b^2/r^2),
/// s_tt = k (1 + b^2/r^2), k = p a^2 / (b^2 - a^2). `Config` needs the two_phase_loading fluid
/// policy and no boundary.
template <class Config>
lame_result run_lame(const lame_parameters& prm) {
  using st = stepper<Config>;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double a = prm.radius, b = prm.outer_radius, dx = a / prm.cells_per_radius;
  particle_set<2> ps;
  if (prm.rings) {
    ps = detail::build_rings(a, b, dx, mat.density, 0).particles;
  } else {
    const auto n = static_cast<int>(std::ceil(b / dx));
    const double mass = mat.density * dx * dx;
    for (int iy = -n; iy < n; ++iy)
      for (int ix = -n; ix < n; ++ix) {
        const vector_t<double, 2> x((ix + 0.5) * dx, (iy + 0.5) * dx);
        const double r = x.norm();
        if (r >= b) continue;
        ps.add(x, mass, mat.density);
        if (r < a) ps.state.back() = static_cast<std::uint8_t>(particle_state::water);
      }
  }
  const typename Config::eos eos(mat.bulk_modulus(), mat.density);
  typename st::policies pol{typename Config::kernel(prm.h_over_dx * dx), eos,
                            typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(prm.cfl)};
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.rate = 0;
  pol.fluid_loading.schedule.initial_pressure = prm.pressure;
  // Dynamic relaxation: damping near critical for the lowest mode of the disc.
  pol.integrator.set_damping(2 * 3.14159265358979 * mat.s_wave_speed() / (2 * b));
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(ps), pol);

  lame_result res;
  res.dx = dx;
  res.particles = s.particles().n_real;
  relax_until_settled(s, prm.check_every, prm.max_steps, prm.settle_tolerance * prm.pressure);
  res.steps = s.step_count();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  double nrr = 0, drr = 0, ntt = 0, dtt = 0;
  const auto& out = s.particles();
  for (std::size_t i = 0; i < out.n_real; ++i) {
    const double x = out.x0[i][0], y = out.x0[i][1], r = std::hypot(x, y);
    if (r < a) continue;
    const double c = x / r, sn = y / r;
    const tensor_t<double, 2> sg = out.stress(i);  // tension positive
    const double srr = c * c * sg(0, 0) + 2 * c * sn * sg(0, 1) + sn * sn * sg(1, 1);
    const double stt = sn * sn * sg(0, 0) - 2 * c * sn * sg(0, 1) + c * c * sg(1, 1);
    const auto ex = analytic::lame_disc(a, b, prm.pressure, r);  // tension positive, s_rr(a) = -p
    res.samples.push_back({r, srr, stt, ex.rr, ex.tt});
    if (r < a + 2 * dx || r > b - 2 * dx) continue;
    nrr += (srr - ex.rr) * (srr - ex.rr);
    drr += ex.rr * ex.rr;
    ntt += (stt - ex.tt) * (stt - ex.tt);
    dtt += ex.tt * ex.tt;
  }
  res.error_l2 = std::sqrt((nrr + ntt) / (drr + dtt));
  res.error_rr = std::sqrt(nrr / drr);
  res.error_tt = std::sqrt(ntt / dtt);
  return res;
}

}  // namespace iksph::cases
