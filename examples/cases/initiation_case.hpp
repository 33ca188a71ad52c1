// Fracture initiation under refinement (issue #15 item 4): the first failure of a pressurised
// slit (a water-filled notch in a plate) or the HF initiation of the paper's HF-NF model, with a
// local or a regularised criterion (fracture/regularised.hpp), stopped at the first initiation.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <ctime>
#include <optional>

#include "iksph/analysis/characteristic_loads.hpp"
#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/fracture/regularised.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/hfnf_model.hpp"

namespace iksph::cases {

/// The 2P-IKSPH preset with the criterion `Inner` wrapped by regularised<> (l_c at run time).
template <class Inner>
struct regularised_iksph : presets::two_phase_iksph<2> {
  using fracture = regularised<Inner>;
};

enum class initiation_geometry {
  hfnf,  ///< the paper's HF-NF model (Sect. 6.2, case B2): a well, two HFs, two NFs
  slit,  ///< a square plate with one water-filled slit along x through its centre, no well
};

struct initiation_parameters {
  initiation_geometry geometry = initiation_geometry::hfnf;
  int cells = 100;        ///< particles along x
  double length = 0;      ///< l_c, m (0: the local criterion)
  bool rankine = false;   ///< Rankine (sigma_t) instead of Mohr-Coulomb (c, phi, sigma_t)
  bool prefilter = true;  ///< regularised_filter::convex (false: off)
  double young = 17e9, poisson = 0.14, density = 2600;  ///< the paper's rock
  double cohesion = 25e6, friction_deg = 45, tensile = 25.5e6;
  double sx = 10e6, sy = 10e6;     ///< confining stresses, Pa, compression positive
  double half_width = 0.5;         ///< the plate is [-w, w]^2, m
  double slit_half_length = 0.02;  ///< slit: from (-a, 0) to (a, 0), m
  /// Loading rate, Pa/step at `reference_cells`; at `cells` it is scaled by reference/cells
  /// (the CFL step scales with dx: the same rate in Pa/s).
  double rate = 200;
  int reference_cells = 300;
  std::size_t balance_steps = 3000;  ///< at reference_cells (scaled like the steps)
  /// Ramp at `fast_factor` times the rate up to `fast_to` Pa, hold `hold_steps` (at
  /// reference_cells, scaled), then the rate from there (0: no fast ramp).
  double fast_to = 0, fast_factor = 10;
  std::size_t hold_steps = 3000;
  double cfl = 0.3;
  std::size_t max_steps = 2000000;  ///< at `cells` (not scaled)
  std::size_t progress_every = 0;   ///< print step and pressure to stderr this often (0: never)
};

struct initiation_result {
  std::optional<characteristic_load<double>> initiation;  ///< HF initiation (hfnf) or first failure
  std::optional<characteristic_load<double>> first_failure;  ///< first failure event anywhere
  std::size_t particles = 0, steps = 0;
  double wall_seconds = 0, cpu_seconds = 0;
};

/// Runs the case with `Inner` (mohr_coulomb<> or rankine<>) until its initiation.
template <class Inner>
initiation_result run_initiation_with(const initiation_parameters& prm) {
  using config = regularised_iksph<Inner>;
  using st = stepper<config>;
  const double pi = 3.14159265358979323846;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = 2 * prm.half_width / prm.cells, h = 1.3 * dx;
  const double scale = double(prm.cells) / prm.reference_cells;
  const auto scaled = [&](std::size_t n) {
    return static_cast<std::size_t>(std::llround(double(n) * scale));
  };
  const auto kernel = typename config::kernel(h);
  const typename config::eos eos({mat.density, mat.bulk_modulus()});
  scene::hfnf_model<> m;
  m.plate = {{-prm.half_width, -prm.half_width}, {prm.half_width, prm.half_width}};
  m.dx = dx;
  m.density = mat.density;
  if (prm.geometry == initiation_geometry::hfnf) {
    m.network = scene::paper_fracture_network<double>();
  } else {
    const double a = prm.slit_half_length;
    m.network.hydraulic.push_back({vector_t<double, 2>(-a, 0), vector_t<double, 2>(a, 0)});
  }
  m.sigma_x = prm.sx;
  m.sigma_y = prm.sy;
  m.support = kernel.support();
  m.poisson = prm.poisson;
  auto model = scene::build_hfnf(m, eos);
  typename st::policies pol{kernel, eos, typename config::stress_model(mat.shear_modulus()),
                            typename config::integrator(prm.cfl)};
  pol.boundary = model.boundary;
  Inner inner = [&] {
    if constexpr (std::is_same_v<Inner, rankine<>>)
      return Inner(prm.tensile);
    else
      return Inner(prm.cohesion, prm.friction_deg * pi / 180, prm.tensile);
  }();
  pol.fracture = regularised<Inner>(
      inner, prm.length, prm.prefilter ? regularised_filter::convex : regularised_filter::off);
  const double rate = prm.rate / scale;
  auto& sch = pol.fluid_loading.schedule;
  sch.balance_steps = scaled(prm.balance_steps);
  const bool fast = prm.fast_to > 0;
  sch.rate = fast ? rate * prm.fast_factor : rate;
  if (fast) sch.max_pressure = prm.fast_to;
  const std::size_t slow_from =
      fast ? sch.balance_steps +
                 static_cast<std::size_t>(std::ceil(prm.fast_to / (rate * prm.fast_factor))) +
                 scaled(prm.hold_steps)
           : 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  st s(std::move(model.particles), pol);
  initiation_result res;
  res.particles = s.particles().n_real;
  bool slow = !fast;
  std::size_t seen = 0;
  while (s.step_count() < prm.max_steps) {
    if (!slow && s.step_count() >= slow_from) {
      auto& live = s.policy().fluid_loading.schedule;  // continue from fast_to at the rate
      live.balance_steps = s.step_count();
      live.initial_pressure = prm.fast_to;
      live.rate = rate;
      live.max_pressure = 1e12;
      slow = true;
    }
    s.step();
    if (prm.progress_every && s.step_count() % prm.progress_every == 0)
      std::fprintf(stderr, "step %zu, p %.4f MPa, %zu events\n", s.step_count(),
                   s.water_pressure() / 1e6, s.events().size());
    const auto& ev = s.events();
    if (ev.size() == seen) continue;
    for (std::size_t k = seen; k < ev.size() && !res.first_failure; ++k)
      if (ev[k].kind != event_kind::wetted)
        res.first_failure = characteristic_load<double>{ev[k].pressure, ev[k].step};
    seen = ev.size();
    if (prm.geometry == initiation_geometry::slit) {
      res.initiation = res.first_failure;
    } else {
      res.initiation =
          analyse_interaction(ev, model.marks, model.network, model.x0, dx).hf_initiation;
    }
    if (res.initiation) break;
  }
  res.steps = s.step_count();
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return res;
}

/// run_initiation_with<rankine<>> or <mohr_coulomb<>> as `prm.rankine` says.
inline initiation_result run_initiation(const initiation_parameters& prm) {
  return prm.rankine ? run_initiation_with<rankine<>>(prm)
                     : run_initiation_with<mohr_coulomb<>>(prm);
}

}  // namespace iksph::cases
