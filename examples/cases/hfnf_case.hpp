// The paper's HF-NF model (Sect. 6.2, METHOD.md's table): a well, two hydraulic and two natural
// fractures.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <vector>

#include "iksph/analysis/characteristic_loads.hpp"
#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/scene/hfnf_model.hpp"

namespace iksph::cases {

struct hfnf_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;  ///< the paper's rock (rho assumed)
  double cohesion = 25e6, friction_deg = 45, tensile = 25.5e6;
  int cells = 100;                   ///< particles per side of the 1 m x 1 m plate
  double sx = 10e6, sy = 10e6;       ///< confining stresses, Pa, compression positive
  double theta_deg = 50;             ///< NF inclination to the x axis
  double rate = 200;                 ///< Pa/step
  double initial_pressure = 0;       ///< water pressure at the end of the balance, Pa
  std::size_t balance_steps = 3000;  ///< in-situ stress balance (paper: 3000)
  bool initial_stress = true;        ///< start from the in-situ stress (balance nearly free)
  double well_radius = 0.02, hf_tip = 0.12, nf_length = 0.2, nf_centre = 0.25;
  double search_radius_dx = 0.6;  ///< domain-search radius d / dx
  double cfl = 0.3;
  std::size_t max_steps = 400000;
  std::size_t stop_after_nf_steps = 200;  ///< keep running this long after NF initiation
};

template <class Scalar = double>
struct hfnf_result {
  interaction_report<Scalar> report;
  std::size_t particles = 0, steps = 0, events = 0;
  double seconds = 0;
};

/// Builds the HF-NF plate, runs it through `Config` (e.g.
/// presets::two_phase_iksph<2>) until NF initiation (plus a margin) or
/// max_steps, and reads the characteristic loads off the event log.
/// `configure(policies&)` may adjust the policies before the run.
template <class Config, class Configure = void (*)(typename stepper<Config>::policies&)>
hfnf_result<> run_hfnf(
    const hfnf_parameters& prm, Configure configure = [](typename stepper<Config>::policies&) {},
    std::vector<typename stepper<Config>::event_type>* log = nullptr) {
  using st = stepper<Config>;
  const double pi = 3.14159265358979323846;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = 1.0 / prm.cells, h = 1.3 * dx;
  const auto kernel = typename Config::kernel(h);
  const typename Config::eos eos({mat.density, mat.bulk_modulus()});
  scene::hfnf_model<> m;  // the paper's 1 m x 1 m plate
  m.dx = dx;
  m.density = mat.density;
  m.network = scene::paper_fracture_network(prm.well_radius, prm.hf_tip, prm.nf_length,
                                            prm.nf_centre, prm.theta_deg);
  m.search_radius_dx = prm.search_radius_dx;
  m.sigma_x = prm.sx;
  m.sigma_y = prm.sy;
  m.ramp_steps = prm.initial_stress ? 0 : prm.balance_steps / 2;
  m.support = kernel.support();
  m.initial =
      prm.initial_stress ? scene::hfnf_initial_stress::uniform : scene::hfnf_initial_stress::none;
  m.poisson = prm.poisson;
  auto model = scene::build_hfnf(m, eos);
  const auto& net = model.network;
  const auto& marks = model.marks;
  const auto& x0 = model.x0;
  typename st::policies pol{kernel, eos, typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(prm.cfl)};
  pol.boundary = model.boundary;
  pol.fracture = typename Config::fracture(prm.cohesion, prm.friction_deg * pi / 180, prm.tensile);
  pol.fluid_loading.schedule.balance_steps = prm.balance_steps;
  pol.fluid_loading.schedule.rate = prm.rate;
  pol.fluid_loading.schedule.initial_pressure = prm.initial_pressure;
  configure(pol);
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(model.particles), pol);
  hfnf_result<> res;
  res.particles = s.particles().n_real;
  std::size_t stop_at = prm.max_steps;
  while (s.step_count() < stop_at) {
    s.run(50);
    if (stop_at == prm.max_steps) {
      const auto rep = analyse_interaction(s.events(), marks, net, x0, dx);
      if (rep.nf_initiation) stop_at = s.step_count() + prm.stop_after_nf_steps;
    }
  }
  res.report = analyse_interaction(s.events(), marks, net, x0, dx);
  res.steps = s.step_count();
  res.events = s.events().size();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) *log = s.events();
  return res;
}

}  // namespace iksph::cases
