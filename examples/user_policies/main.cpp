// Two policies written outside the library, used without editing any library header:
//  1. user::distance_decline_loading (the fluid-loading slot): water pressure falling linearly
//     with the distance from the well, on a plate with a water-filled slit;
//  2. user::laplacian_viscosity (a pair term, Config::pair_terms): a physical viscosity between
//     neighbours, on a vibrating block.
// Usage: user_policies   (prints what each does; no arguments)
#include <cstdio>

#include "user_policies/setup.hpp"

int main() {
  using namespace user;
  // 1. The load on the slit's upper face follows the local pressure.
  using decline = distance_decline_loading<2>;
  auto plate = make_slit_plate();
  auto pol = rock_policies<wet_plate<decline>>();
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.initial_pressure = 1e6;  // Pa at the well
  pol.fluid_loading.well = plate.well;
  pol.fluid_loading.reach = 30 * dx;
  iksph::stepper<wet_plate<decline>> s(plate.particles, pol);
  std::printf("distance_decline_loading: p = %.2f MPa at the well, 0 at %.2f m from it\n",
              s.water_pressure() / 1e6, pol.fluid_loading.reach);
  std::printf("  x - x_well (m)   p(x) (MPa)   face acceleration a_y (m/s^2)\n");
  for (std::size_t k = 0; k < plate.face.size(); k += 4) {
    const std::size_t i = plate.face[k];
    const iksph::vector_t<double, 2> below(s.particles().x[i][0], plate.well[1]);  // on the slit
    std::printf("  %14.3f   %10.3f   %12.4g\n", below[0] - plate.well[0],
                s.policy().fluid_loading.pressure_at(i, below) / 1e6, s.accelerations()[i][1]);
  }
  s.run(200);
  std::printf("  after 200 steps (%.3g s): the face above the well moved %.3g m, at 20 dx %.3g m\n",
              s.time(), s.particles().x[plate.face[0]][1] - s.particles().x0[plate.face[0]][1],
              s.particles().x[plate.face[20]][1] - s.particles().x0[plate.face[20]][1]);

  // 2. The user's viscosity damps the vibration; the plain solid keeps vibrating.
  iksph::stepper<iksph::presets::elastic_solid<2>> plain(
      make_vibrating_block(), rock_policies<iksph::presets::elastic_solid<2>>());
  auto vpol = rock_policies<viscous_block>();
  std::get<0>(vpol.pair_terms).mu = 2e4;  // Pa s
  iksph::stepper<viscous_block> damped(make_vibrating_block(), vpol);
  const double k0 = plain.kinetic_energy() + plain.elastic_energy();
  plain.run(400);
  damped.run(400);
  std::printf(
      "laplacian_viscosity (mu = %.0f Pa s): after 400 steps the mechanical energy is %.3f of "
      "the initial without it and %.3f with it\n",
      std::get<0>(vpol.pair_terms).mu, (plain.kinetic_energy() + plain.elastic_energy()) / k0,
      (damped.kinetic_energy() + damped.elastic_energy()) / k0);
  return 0;
}
