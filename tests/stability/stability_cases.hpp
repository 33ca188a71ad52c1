// Runners of the stability stress tests (issue #6): a free vibrating block under a chosen time
// step, the colliding rubber rings of Gray, Monaghan & Swift (2001), and a plate held in
// uniform tension near its strength. Every run goes through iksph::guarded_run.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/drive/guard.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/scene/block.hpp"

namespace iksph::stability {

constexpr double pi = 3.14159265358979323846;

/// Where the runs write CSV for docs/stability.md (scripts/plot_stability.py): the folder in
/// IKSPH_STABILITY_CSV, or nothing when it is unset.
inline std::filesystem::path csv_dir() {
  const char* d = std::getenv("IKSPH_STABILITY_CSV");
  return d ? std::filesystem::path(d) : std::filesystem::path();
}

/// Outcome of a guarded run.
struct guarded_result {
  bool stopped = false;   ///< the guard stopped it
  std::string message;    ///< guard_error::what()
  std::string field;      ///< guard_error::field()
  std::size_t steps = 0;  ///< steps taken
  double max_dev = 0;     ///< max_t |E(t) - E(0)| / E(0), sampled every `sample` steps
  double drift = 0;       ///< |E(end) - E(0)| / E(0)
  double seconds = 0;
  std::vector<double> t, energy;  ///< samples of the total energy, J/m
};

/// Runs `n` steps of `s` in chunks of `sample`, under the guard (nothing written), sampling
/// the energy kinetic + elastic.
template <class Stepper>
guarded_result run_sampled(Stepper& s, std::size_t n, std::size_t sample,
                           guard_limits<double> lim = {}) {
  guarded_result r;
  const auto t0 = std::chrono::steady_clock::now();
  auto energy = [&] { return s.kinetic_energy() + s.elastic_energy(); };
  const double e0 = energy();
  r.t.push_back(s.time());
  r.energy.push_back(e0);
  try {
    while (s.step_count() < n) {
      const std::size_t k = std::min(sample, n - s.step_count());
      guarded_run(s, k, lim, [](const auto&, std::size_t, double) {});
      const double e = energy();
      r.t.push_back(s.time());
      r.energy.push_back(e);
      r.max_dev = std::max(r.max_dev, std::abs(e - e0) / e0);
    }
    r.drift = std::abs(energy() - e0) / e0;
  } catch (const guard_error& e) {
    r.stopped = true;
    r.message = e.what();
    r.field = e.field();
  }
  r.steps = s.step_count();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// ---- free vibrating block ---------------------------------------------------------------------

struct block_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;  ///< the paper's rock
  double side = 0.1;                                    ///< m
  int cells = 20;                                       ///< particles per side
  double amplitude = 0.05;                              ///< m/s (strain ~ 2e-5)
  double h_over_dx = 1.3;
  double cfl = 0.3;         ///< C of dt = C h / c_p
  bool fixed_step = false;  ///< true: dt = C h / c_p as stepper_options::fixed_dt (any C)
};

/// A free block (no boundary particles, no viscosity) with the smooth vibration field of
/// cases/conservation_case.hpp, no translation.
template <class Config>
stepper<Config> make_free_block(const block_parameters& prm) {
  using vec = vector_t<double, 2>;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = prm.side / prm.cells, h = prm.h_over_dx * dx;
  auto b = scene::make_block<2>({vec::Zero(), vec::Constant(prm.side)}, dx, mat.density);
  for (std::size_t i = 0; i < b.particles.n_real; ++i) {
    const vec x = b.particles.x[i];
    b.particles.v[i] =
        prm.amplitude * vec(std::sin(pi * x[1] / prm.side) * std::cos(pi * x[0] / prm.side),
                            std::sin(2 * pi * x[0] / prm.side));
  }
  stepper_options<double, 2> opt;
  if (prm.fixed_step) opt.fixed_dt = prm.cfl * h / mat.p_wave_speed();
  return stepper<Config>(
      std::move(b.particles),
      {typename Config::kernel(h), typename Config::eos(mat.bulk_modulus(), mat.density),
       typename Config::stress_model(mat.shear_modulus()),
       typename Config::integrator(prm.fixed_step ? 0.3 : prm.cfl)},
      opt);
}

// ---- colliding rubber rings -------------------------------------------------------------------

/// Gray, Monaghan & Swift, CMAME 190 (2001) 6641, Sect. 6.3: two rubber rings (inner radius
/// 3 cm, outer 4 cm; E = 1e7 Pa, nu = 0.3975, rho0 = 1200 kg/m^3) approach each other, each at
/// 0.059 c0 (c0 = sqrt(K/rho0)), collide, bounce and rebound.
struct rings_parameters {
  double young = 1e7, poisson = 0.3975, density = 1200;
  double inner = 0.03, outer = 0.04;  ///< m
  double gap = 0.002;                 ///< initial gap between the rings, m
  double dx = 0.001;                  ///< particle spacing, m (10 rings of particles)
  double h_over_dx = 1.3;
  double speed_factor = 0.059;  ///< approach speed of each ring / c0
  double cfl = 0.3;
  double t_end = 0.006;        ///< s (contact, maximum compression and rebound)
  std::size_t frames = 4;      ///< CSV snapshots (if IKSPH_STABILITY_CSV is set)
  std::string name = "rings";  ///< CSV file stem
};

struct rings_result {
  guarded_result run;
  std::size_t particles = 0;
  double max_energy_ratio = 0;  ///< max_t E(t) / E(0)
  double broken_fraction = 0;   ///< fraction of initial bonds (r < 1.5 dx) stretched > 2.5 dx
  double max_gap = 0;           ///< largest nearest-neighbour distance / dx at the end
  double min_separation = 0;    ///< smallest nearest-neighbour distance / dx at the end
  double approach_speed = 0;    ///< m/s
};

/// Fraction of initial bonds (pairs closer than 1.5 dx at t = 0) now longer than 2.5 dx, and
/// the largest and smallest nearest-neighbour distance, in dx.
template <class Particles>
void bond_measures(const Particles& ps, double dx, rings_result& r) {
  const std::size_t n = ps.n_real;
  std::size_t bonds = 0, broken = 0;
  r.max_gap = 0;
  r.min_separation = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    double nearest = 1e300;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double d = (ps.x[i] - ps.x[j]).norm();
      nearest = std::min(nearest, d);
      if (j > i && (ps.x0[i] - ps.x0[j]).norm() < 1.5 * dx) {
        ++bonds;
        if (d > 2.5 * dx) ++broken;
      }
    }
    r.max_gap = std::max(r.max_gap, nearest / dx);
    r.min_separation = std::min(r.min_separation, nearest / dx);
  }
  r.broken_fraction = bonds ? double(broken) / double(bonds) : 0;
}

template <class Particles>
void write_positions(const std::filesystem::path& path, const Particles& ps, double rho0) {
  io::csv_table t({"x", "y", "vx", "vy", "rho_ratio", "sxx", "syy", "sxy"});
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const auto s = ps.stress(i);
    t.add_row({ps.x[i][0], ps.x[i][1], ps.v[i][0], ps.v[i][1], ps.rho[i] / rho0, s(0, 0), s(1, 1),
               s(0, 1)});
  }
  t.write(path);
}

/// Two rings of particles on concentric circles (spacing dx along and across), centred at
/// (-+(outer + gap/2), 0), moving towards each other. `configure(policies&)` sets the
/// artificial stress and viscosity.
template <class Config, class Configure>
rings_result run_rings(const rings_parameters& prm, Configure configure) {
  using st = stepper<Config>;
  using vec = vector_t<double, 2>;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = prm.dx, h = prm.h_over_dx * dx;
  const double c0 = mat.bulk_sound_speed(), u = prm.speed_factor * c0;
  particle_set<2> ps;
  for (const double side : {-1.0, 1.0}) {
    const vec centre(side * (prm.outer + prm.gap / 2), 0);
    for (double rad = prm.inner + dx / 2; rad < prm.outer; rad += dx) {
      const int n = static_cast<int>(std::round(2 * pi * rad / dx));
      for (int k = 0; k < n; ++k) {
        const double th = 2 * pi * k / n;
        ps.add(centre + rad * vec(std::cos(th), std::sin(th)), mat.density * dx * dx, mat.density);
        ps.v.back() = vec(-side * u, 0);
      }
    }
  }
  typename st::policies pol{
      typename Config::kernel(h), typename Config::eos(mat.bulk_modulus(), mat.density),
      typename Config::stress_model(mat.shear_modulus()), typename Config::integrator(prm.cfl)};
  configure(pol);
  st s(std::move(ps), pol);
  rings_result res;
  res.particles = s.particles().n_real;
  res.approach_speed = u;
  const auto dir = csv_dir();
  const double e0 = s.kinetic_energy() + s.elastic_energy();
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t frame = 0;
  auto snapshot = [&] {
    if (dir.empty()) return;
    write_positions(dir / (prm.name + "_" + std::to_string(frame) + ".csv"), s.particles(),
                    mat.density);
  };
  snapshot();
  guard_limits<double> lim;
  lim.max_density_ratio = 3;  // rubber at nu = 0.3975 compresses by far less; tearing shows as
                              // strain increments and low density
  lim.min_density_ratio = 0.3;
  try {
    guard_limits<double> l = lim;
    l.reference_dt = s.next_dt();
    while (s.time() < prm.t_end) {
      guarded_run(s, 50, l, [](const auto&, std::size_t, double) {});
      const double e = s.kinetic_energy() + s.elastic_energy();
      res.run.t.push_back(s.time());
      res.run.energy.push_back(e);
      res.max_energy_ratio = std::max(res.max_energy_ratio, e / e0);
      if (prm.frames > 1 && s.time() >= double(frame + 1) * prm.t_end / double(prm.frames - 1) &&
          frame + 1 < prm.frames) {
        ++frame;
        snapshot();
      }
    }
  } catch (const guard_error& e) {
    res.run.stopped = true;
    res.run.message = e.what();
    res.run.field = e.field();
  }
  res.run.steps = s.step_count();
  res.run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  bond_measures(s.particles(), dx, res);
  if (!dir.empty()) {
    write_positions(dir / (prm.name + "_final.csv"), s.particles(), mat.density);
    io::csv_table t({"t", "energy_ratio"});
    for (std::size_t k = 0; k < res.run.t.size(); ++k)
      t.add_row({res.run.t[k], res.run.energy[k] / e0});
    t.write(dir / (prm.name + "_energy.csv"));
  }
  return res;
}

}  // namespace iksph::stability

namespace iksph::stability {

// ---- perturbed-lattice patch test -------------------------------------------------------------

/// Initial relaxation of an irregular particle set: shifts the real particles of `b` along
/// -h^2 sum_j V_j grad W_ij (the zeroth-order inconsistency of the SPH gradient, which a
/// uniform stress turns into a net force), with the unperturbed lattice sites outside the block
/// (where the stress layer will be) as fixed neighbours. Returns max_i h |sum_j V_j grad W_ij|
/// after the last of `iterations` sweeps (about 1e-3 on the perfect lattice at h = 1.3 dx,
/// where it is 0 by symmetry in the interior).
template <class Kernel, class Block>
double relax_lattice(Block& b, const Kernel& w, int iterations, double alpha = 0.1) {
  using vec = vector_t<double, 2>;
  const double dx = b.dx, h = w.h(), vol = dx * dx;
  const int layers = static_cast<int>(std::ceil(w.support() / dx));
  std::vector<vec> fixed;
  for (std::int64_t i = -layers; i < b.cells[0] + layers; ++i)
    for (std::int64_t j = -layers; j < b.cells[1] + layers; ++j)
      if (i < 0 || j < 0 || i >= b.cells[0] || j >= b.cells[1]) fixed.push_back(b.position({i, j}));
  auto& ps = b.particles;
  const std::size_t n = ps.n_real;
  std::vector<vec> g(n);
  double worst = 0;
  for (int it = 0; it < iterations; ++it) {
    worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      vec s = vec::Zero();
      auto add = [&](const vec& xj) {
        const vec d = ps.x[i] - xj;
        const double r = d.norm();
        if (r < w.support() && r > 0) s += vol * w.gradient_over_r(r) * d;
      };
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) add(ps.x[j]);
      for (const vec& xf : fixed) add(xf);
      g[i] = s;
      worst = std::max(worst, h * s.norm());
    }
    for (std::size_t i = 0; i < n; ++i) ps.x[i] -= alpha * h * h * g[i];
  }
  ps.x0 = ps.x;
  return worst;
}

struct patch_result {
  double max_error = 0, mean_error = 0, residual = 0, max_shift = 0;
  std::size_t steps = 0, interior = 0;
  double seconds = 0;
};

/// cases::run_patch (examples/cases/patch_case.hpp) on a lattice perturbed by `perturbation`
/// dx, optionally relaxed first (`relax_iterations` > 0), run under the guard until settled
/// (kinetic below 1e-7 of the elastic energy) but at least `min_steps` steps, at most 20000.
template <class Config>
patch_result run_perturbed_patch(double perturbation, int relax_iterations, int cells = 16,
                                 std::size_t min_steps = 200) {
  using st = stepper<Config>;
  using vec = vector_t<double, 2>;
  const auto mat = elastic_material<>::from_young(17e9, 0.14, 2600);
  const double side = 0.2, dx = side / cells, h = 1.3 * dx;
  auto blk = scene::make_block<2>({vec::Zero(), vec::Constant(side)}, dx, mat.density);
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> u(-perturbation * dx, perturbation * dx);
  for (std::size_t i = 0; i < blk.particles.n_real; ++i)
    for (int d = 0; d < 2; ++d) blk.particles.x[i][d] += u(gen);
  const std::vector<vec> lattice = [&] {
    std::vector<vec> x;
    std::array<std::int64_t, 2> k{};
    for (k[1] = 0; k[1] < blk.cells[1]; ++k[1])
      for (k[0] = 0; k[0] < blk.cells[0]; ++k[0]) x.push_back(blk.position(k));
    return x;
  }();
  blk.particles.x0 = blk.particles.x;
  const auto kernel = typename Config::kernel(h);
  patch_result res;
  if (relax_iterations > 0) res.residual = relax_lattice(blk, kernel, relax_iterations);
  for (std::size_t i = 0; i < blk.particles.n_real; ++i)
    res.max_shift = std::max(res.max_shift, (blk.particles.x[i] - lattice[i]).norm() / dx);
  tensor_t<double, 2> far;
  far << -10e6, 0, 0, -5e6;
  const int layers = static_cast<int>(std::ceil(kernel.support() / dx));
  auto layer = scene::add_stress_layer(blk, scene::all_sides, layers, far, 200);
  typename st::policies pol{kernel, typename Config::eos(mat.bulk_modulus(), mat.density),
                            typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(0.3)};
  pol.boundary = layer;
  pol.integrator.set_damping(2 * pi * mat.s_wave_speed() / side);
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  while (s.step_count() < 20000) {
    guarded_run(s, 100, {}, [](const auto&, std::size_t, double) {});
    if (s.step_count() > min_steps && s.kinetic_energy() < 1e-7 * s.elastic_energy()) break;
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.steps = s.step_count();
  const auto& ps = s.particles();
  const double margin = side / 4;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (!(ps.x0[i].minCoeff() > margin && ps.x0[i].maxCoeff() < side - margin)) continue;
    const double e = (ps.stress(i) - far).cwiseAbs().maxCoeff() / 10e6;
    res.max_error = std::max(res.max_error, e);
    res.mean_error += e;
    ++res.interior;
  }
  res.mean_error /= double(std::max<std::size_t>(res.interior, 1));
  return res;
}

}  // namespace iksph::stability

namespace iksph::stability {

// ---- plate in uniform tension -----------------------------------------------------------------

struct tension_result {
  std::size_t steps = 0, failures = 0, tensile = 0, particles = 0, first_step = 0;
  bool stopped = false;
  std::string message;
  double seconds = 0;
};

/// A 16 x 16 plate of the paper's rock in uniaxial tension sigma_xx = `load` (Pa, tension
/// positive), started in that state (plane strain: sigma_zz = nu sigma_xx) and held by a
/// stress layer, with the dynamic-relaxation damping of the patch test (the undamped stress
/// layer is not energy conserving, docs/status.md); `Config::fracture` decides failure.
template <class Config>
tension_result run_tension_plate(double load, double strength, std::size_t steps) {
  using st = stepper<Config>;
  using vec = vector_t<double, 2>;
  const auto mat = elastic_material<>::from_young(17e9, 0.14, 2600);
  const double side = 0.2, dx = side / 16, h = 1.3 * dx;
  auto blk = scene::make_block<2>({vec::Zero(), vec::Constant(side)}, dx, mat.density);
  tensor_t<double, 2> far;
  far << load, 0, 0, 0;
  const auto kernel = typename Config::kernel(h);
  auto layer = scene::add_stress_layer(blk, scene::all_sides,
                                       static_cast<int>(std::ceil(kernel.support() / dx)), far);
  const typename Config::eos eos(mat.bulk_modulus(), mat.density);
  scene::set_uniform_stress(blk.particles, eos, far, mat.poisson * load);
  typename st::policies pol{kernel, eos, typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(0.3)};
  pol.boundary = layer;
  pol.fracture = typename Config::fracture(strength);
  pol.integrator.set_damping(2 * pi * mat.s_wave_speed() / side);
  tension_result res;
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  res.particles = s.particles().n_real;
  try {
    guarded_run(s, steps, {}, [](const auto&, std::size_t, double) {});
  } catch (const guard_error& e) {
    res.stopped = true;
    res.message = e.what();
  }
  res.steps = s.step_count();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& e : s.events()) {
    if (e.kind != event_kind::tensile_failure && e.kind != event_kind::shear_failure) continue;
    if (res.failures == 0) res.first_step = e.step;
    ++res.failures;
    if (e.kind == event_kind::tensile_failure) ++res.tensile;
  }
  return res;
}

}  // namespace iksph::stability
