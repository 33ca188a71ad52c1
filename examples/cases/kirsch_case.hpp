// Validation case: a traction-free circular hole under biaxial far-field stress (Kirsch).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "iksph/analytic/kirsch.hpp"
#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/scene/block.hpp"

#include "breakdown_case.hpp"
#include "relax.hpp"

namespace iksph::cases {

/// Parameters of the Kirsch case. Far-field stresses are compression positive
/// magnitudes (as in the geomechanics literature); the code is tension positive.
struct kirsch_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;  // the paper's rock
  double radius = 0.05;                                 ///< hole radius a, m
  double half_width = 0.4;       ///< plate half width b (square plate 2b x 2b), m
  double sxx = 10e6, syy = 5e6;  ///< far field, Pa, compression positive
  double wall_pressure = 0;      ///< hole pressure p_w, Pa (needs water_filled)
  /// Fill the hole with water particles at p_w (the 2P-IKSPH load, paper
  /// Eq. 6-9) instead of leaving it empty; Config needs a fluid_loading with
  /// a `schedule` (two_phase_loading).
  bool water_filled = false;
  /// Particle layout: the square lattice with the hole carved out (a staircase wall: first order
  /// in dx), or concentric rings (a smooth, body-fitted wall; the plate is then the disc of
  /// radius half_width, its boundary rings carrying the Kirsch field; breakdown_case.hpp's
  /// build_rings). With rings the hole's particles are water at p_w (set water_filled: with the
  /// moving-ghost rule a hole filled with stress-free ghosts at p_w = 0 is a free wall) or absent.
  breakdown_layout layout = breakdown_layout::lattice;
  /// Start from the Kirsch field itself (scene::kirsch_field) instead of the uniform far field:
  /// the plate is then at the continuum's equilibrium from the start, and relaxation finds the
  /// SPH's own equilibrium near it. Needed with a confining layer at rest
  /// (layer_velocity::at_rest): from the uniform start the hole's release would have to move the
  /// clamped sides (an O(a^2 / b^2) error: 4.4% at b = 5a, a/dx = 8, on rings).
  bool kirsch_start = false;
  int cells_per_radius = 8;  ///< a / dx
  double h_over_dx = 1.3;    ///< smoothing length / spacing
  double cfl = 0.3;
  double settle_tolerance = 1e-4;  ///< stop when the largest stress change per check < tol * |sxx|
  std::size_t max_steps = 20000;
  std::size_t check_every = 100;
};

/// One particle of the radial profile: radius, angle, SPH and closed-form stresses (compression +).
struct kirsch_sample {
  double r, theta, srr, stt, srr_exact, stt_exact;
};

struct kirsch_result {
  double dx = 0;
  double error_l2 = 0;  ///< relative L2 of (s_rr, s_tt) over a + 2dx <= r <= 4a
  double error_rr = 0, error_tt = 0;
  double error_fixed = 0;  ///< relative L2 of (s_rr, s_tt) over the fixed annulus 1.5a <= r <= 4a
  std::size_t particles = 0, steps = 0;
  double seconds = 0;
  std::vector<kirsch_sample> samples;  ///< every particle in the annulus
  /// The first row: every particle with a <= r < a + dx (the wall row; on rings r = a + dx/2).
  std::vector<kirsch_sample> first_row;
  /// Largest |s_tt - exact| / |exact| over the first row (the hoop stress where fracture starts).
  double first_row_tt_max = 0;
  double first_row_tt_l2 = 0;  ///< relative L2 of s_tt over the first row
};

/// Builds the plate (initialised to the far-field stress, held by a
/// confining layer on all sides), relaxes it with dynamic relaxation until the
/// stresses stop changing, and compares with the Kirsch closed form.
/// `Config` must use iksph::stress_layer<2> as its boundary.
template <class Config>
kirsch_result run_kirsch(const kirsch_parameters& prm) {
  using st = stepper<Config>;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double a = prm.radius, b = prm.half_width, dx = a / prm.cells_per_radius;
  const double h = prm.h_over_dx * dx;
  tensor_t<double, 2> far;
  far << -prm.sxx, 0, 0, -prm.syy;
  const auto kernel = typename Config::kernel(h);
  const int layers = scene::boundary_layers(kernel.support(), dx);
  scene::lattice_block<2> blk;
  stress_layer<2, double> layer;
  if (prm.layout == breakdown_layout::rings) {
    auto built = detail::build_rings(a, b, dx, mat.density, layers);
    if (!prm.water_filled) {
      // Drop the hole's water particles. They lie between the solid rings and the boundary
      // rings, and the boundary partners are on the outermost solid ring: indices unchanged.
      auto& q = built.particles;
      particle_set<2, double> solid;
      for (std::size_t i = 0; i < q.size(); ++i)
        if (q.state[i] != static_cast<std::uint8_t>(particle_state::water))
          solid.add(q.x[i], q.mass[i], q.rho[i], i >= q.n_real);
      built.particles = std::move(solid);
    }
    blk.particles = std::move(built.particles);
    layer = std::move(built.layer);
    layer.sigma_far = far;
  } else {
    std::vector<scene::circular_hole<2>> holes;
    if (!prm.water_filled) holes.push_back({vector_t<double, 2>(0, 0), a});
    blk = scene::make_block<2>({{-b, -b}, {b, b}}, dx, mat.density, holes);
    if (prm.water_filled)
      for (std::size_t i = 0; i < blk.particles.n_real; ++i)
        if (blk.particles.x[i].norm() < a)
          blk.particles.state[i] = static_cast<std::uint8_t>(particle_state::water);
    layer = scene::add_stress_layer(blk, scene::all_sides, layers, far);
  }
  // The sides carry the Kirsch stress itself, so the finite plate has the
  // infinite plate's solution and only the SPH error is measured.
  const scene::kirsch_field<> field{vector_t<double, 2>(0, 0), a, far, prm.poisson,
                                    prm.wall_pressure};
  for (std::size_t k = 0; k < blk.particles.boundary_count(); ++k)
    layer.sigma_particle.push_back(field(blk.particles.x[blk.particles.n_real + k]).first);
  const typename Config::eos eos(mat.bulk_modulus(), mat.density);
  if (prm.kirsch_start)
    scene::set_stress_field(blk.particles, eos, field);
  else
    scene::set_uniform_stress(blk.particles, eos, far, -prm.poisson * (prm.sxx + prm.syy));

  typename st::policies pol{kernel, eos, typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(prm.cfl)};
  pol.boundary = layer;
  if constexpr (requires { pol.fluid_loading.schedule; }) {
    pol.fluid_loading.schedule.balance_steps = 0;
    pol.fluid_loading.schedule.rate = 0;
    pol.fluid_loading.schedule.initial_pressure = prm.wall_pressure;
  }
  // Dynamic relaxation: damping near critical for the lowest mode of the plate.
  pol.integrator.set_damping(2 * 3.14159265358979 * mat.s_wave_speed() / (2 * b));
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);

  kirsch_result res;
  res.dx = dx;
  res.particles = s.particles().n_real;
  relax_until_settled(s, prm.check_every, prm.max_steps, prm.settle_tolerance * prm.sxx);
  res.steps = s.step_count();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  double num = 0, den = 0, nrr = 0, drr = 0, ntt = 0, dtt = 0, nfix = 0, dfix = 0, nfirst = 0,
         dfirst = 0;
  const auto& ps = s.particles();
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const double x = ps.x0[i][0], y = ps.x0[i][1], r = std::hypot(x, y);
    const bool first = r >= a && r < a + dx;
    if (ps.state[i] != static_cast<std::uint8_t>(particle_state::intact)) continue;
    if (!first && (r < a + 2 * dx || r > 4 * a)) continue;
    const double th = std::atan2(y, x), c = std::cos(th), sn = std::sin(th);
    const tensor_t<double, 2> sg = -ps.stress(i);  // compression positive
    const double srr = c * c * sg(0, 0) + 2 * c * sn * sg(0, 1) + sn * sn * sg(1, 1);
    const double stt = sn * sn * sg(0, 0) - 2 * c * sn * sg(0, 1) + c * c * sg(1, 1);
    const auto ex = analytic::kirsch(a, prm.wall_pressure, prm.sxx, prm.syy, r, th);
    if (first) {
      res.first_row.push_back({r, th, srr, stt, ex.rr, ex.tt});
      res.first_row_tt_max = std::max(res.first_row_tt_max, std::abs(stt / ex.tt - 1));
      nfirst += (stt - ex.tt) * (stt - ex.tt);
      dfirst += ex.tt * ex.tt;
      continue;
    }
    res.samples.push_back({r, th, srr, stt, ex.rr, ex.tt});
    if (r >= 1.5 * a) {
      nfix += (srr - ex.rr) * (srr - ex.rr) + (stt - ex.tt) * (stt - ex.tt);
      dfix += ex.rr * ex.rr + ex.tt * ex.tt;
    }
    nrr += (srr - ex.rr) * (srr - ex.rr);
    drr += ex.rr * ex.rr;
    ntt += (stt - ex.tt) * (stt - ex.tt);
    dtt += ex.tt * ex.tt;
  }
  num = nrr + ntt;
  den = drr + dtt;
  res.error_l2 = std::sqrt(num / den);
  res.error_rr = std::sqrt(nrr / drr);
  res.error_tt = std::sqrt(ntt / dtt);
  res.error_fixed = std::sqrt(nfix / dfix);
  res.first_row_tt_l2 = dfirst > 0 ? std::sqrt(nfirst / dfirst) : 0;
  return res;
}

}  // namespace iksph::cases
