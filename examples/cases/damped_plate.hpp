// The set-up shared by the pumped-crack cases (injection_case.hpp, kgd_case.hpp): a lattice plate
// of rock under a far field held by a stress layer, quasi-static through damping at the plate's
// lowest mode.
#pragma once

#include <type_traits>

#include "iksph/base/material.hpp"
#include "iksph/base/types.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/scene/block.hpp"

namespace iksph::cases {

/// The rock's equation of state for Config: a linear EOS (bulk modulus, density) or one built
/// from parameters {density, bulk modulus} (Mie-Grueneisen).
template <class Config>
typename Config::eos rock_eos(const elastic_material<>& mat) {
  using eos_type = typename Config::eos;
  if constexpr (std::is_constructible_v<eos_type, double, double>)
    return eos_type(mat.bulk_modulus(), mat.density);
  else
    return eos_type(typename eos_type::parameters{mat.density, mat.bulk_modulus()});
}

/// Sets the block's particles to the far field `far` (sigma_zz = sigma_zz0, plane strain) and
/// returns Config's policies for them: `kernel`, the rock's EOS and shear modulus, the integrator
/// at `cfl` damped at 2 pi c_s / (2 half_width) (the plate's lowest mode), `layer` as boundary.
template <class Config, class Block, class Layer>
typename stepper<Config>::policies damped_plate_policies(
    Block& blk, const typename Config::kernel& kernel, const elastic_material<>& mat,
    const Layer& layer, const tensor_t<double, 2>& far, double sigma_zz0, double cfl,
    double half_width) {
  const auto eos = rock_eos<Config>(mat);
  scene::set_uniform_stress(blk.particles, eos, far, sigma_zz0);
  typename stepper<Config>::policies pol{kernel, eos,
                                         typename Config::stress_model(mat.shear_modulus()),
                                         typename Config::integrator(cfl)};
  pol.boundary = layer;
  pol.integrator.set_damping(2 * 3.14159265358979323846 * mat.s_wave_speed() / (2 * half_width));
  return pol;
}

}  // namespace iksph::cases
