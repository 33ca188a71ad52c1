// The small scenes of examples/user_policies and tests/unit/test_user_policies.cpp: a free plate
// with a water-filled slit that starts at a "well", and a vibrating free block.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"

#include "user_policies/distance_decline_loading.hpp"
#include "user_policies/laplacian_viscosity.hpp"

namespace user {

inline constexpr double rock_E = 17e9, rock_nu = 0.14, rock_rho = 2600, dx = 0.01;

/// An elastic plate whose water particles carry a pressure model `Loading`.
template <class Loading>
struct wet_plate : iksph::presets::elastic_solid<2> {
  using fluid_loading = Loading;
};

/// The elastic solid with the user's viscosity as an extra pair term.
struct viscous_block : iksph::presets::elastic_solid<2> {
  using pair_terms = std::tuple<laplacian_viscosity<double>>;
};

template <class Config>
typename iksph::stepper<Config>::policies rock_policies() {
  const auto mat = iksph::elastic_material<>::from_young(rock_E, rock_nu, rock_rho);
  return {typename Config::kernel(1.3 * dx), typename Config::eos(mat.bulk_modulus(), mat.density),
          typename Config::stress_model(mat.shear_modulus()), typename Config::integrator(0.25)};
}

/// A 40 x 21 plate; its middle row holds water from x = 5 dx (the well) to x = 30 dx.
struct slit_plate {
  iksph::particle_set<2> particles;
  std::vector<std::size_t> face;  ///< the particles of the row above the slit, in x order
  iksph::vector_t<double, 2> well;
};

inline slit_plate make_slit_plate() {
  using vec = iksph::vector_t<double, 2>;
  auto blk = iksph::scene::make_block<2>({vec::Zero(), vec(40 * dx, 21 * dx)}, dx, rock_rho);
  slit_plate out{std::move(blk.particles), {}, vec(5.5 * dx, 10.5 * dx)};
  auto& ps = out.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const vec& x = ps.x[i];
    const bool in_slit = std::abs(x[0] - 18 * dx) < 12.6 * dx;  // x in (5.5, 30.5) dx
    if (in_slit && std::abs(x[1] - out.well[1]) < 0.5 * dx)
      ps.state[i] = static_cast<std::uint8_t>(iksph::particle_state::water);
    if (in_slit && std::abs(x[1] - out.well[1] - dx) < 0.5 * dx) out.face.push_back(i);
  }
  return out;
}

/// A free 20 x 20 block in a smooth shear vibration (no net momentum).
inline iksph::particle_set<2> make_vibrating_block() {
  using vec = iksph::vector_t<double, 2>;
  const double side = 20 * dx, pi = 3.14159265358979323846;
  auto blk = iksph::scene::make_block<2>({vec::Zero(), vec(side, side)}, dx, rock_rho);
  auto ps = std::move(blk.particles);
  for (std::size_t i = 0; i < ps.size(); ++i)
    ps.v[i] = vec(0.5 * std::cos(pi * ps.x[i][1] / side), 0.3 * std::cos(pi * ps.x[i][0] / side));
  return ps;
}

}  // namespace user
