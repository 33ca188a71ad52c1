// The fracturing 2P-IKSPH scene shared by the restart tool and the checkpoint unit tests.
#pragma once

#include <utility>

#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/scene/fracture_network.hpp"

namespace iksph::testing {

using restart_method = presets::two_phase_iksph<2>;

/// A 0.4 m plate, 40 x 40 particles, a well with two hydraulic fractures, 10/5 MPa confining,
/// water pressure from 20 MPa at 5 kPa/step: particles fail and water floods from about step
/// 100 on, so every branch of the stepper (fracture, discrimination, water loading, viscosity,
/// stress layer) runs. Built the same way each time, as a restarted program would.
inline stepper<restart_method> make_restart_scene() {
  using vec = vector_t<double, 2>;
  const auto mat = elastic_material<>::from_young(17e9, 0.14, 2600);
  const double dx = 0.01;
  auto blk = scene::make_block<2>({vec(-0.2, -0.2), vec(0.2, 0.2)}, dx, mat.density);
  scene::fracture_network<> net;
  net.wells.push_back({vec(0, 0), 0.02});
  net.hydraulic.push_back({vec(0.02, 0), vec(0.06, 0)});
  net.hydraulic.push_back({vec(-0.02, 0), vec(-0.06, 0)});
  scene::mark_domain(blk.particles, net, 0.6 * dx, 0.25 * dx);
  tensor_t<double, 2> far;
  far << -10e6, 0, 0, -5e6;
  auto layer = scene::add_stress_layer(blk, scene::all_sides, 3, far);
  const restart_method::eos eos({mat.density, mat.bulk_modulus()});
  scene::set_uniform_stress(blk.particles, eos, far, -0.14 * 15e6);
  stepper<restart_method>::policies pol{restart_method::kernel(1.3 * dx), eos,
                                        restart_method::stress_model(mat.shear_modulus()),
                                        restart_method::integrator(0.3)};
  pol.boundary = layer;
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.initial_pressure = 20e6;
  pol.fluid_loading.schedule.rate = 5e3;
  return stepper<restart_method>(std::move(blk.particles), pol);
}

}  // namespace iksph::testing
