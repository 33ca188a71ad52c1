// The balanced water force of moving ghosts (interaction/pair_rule.hpp, water_force::balanced):
// a solid at the uniform stress -p I around a slit of water at p is in equilibrium, particle by
// particle, wherever the kernel support is full (the lattice's own sum_j V_j grad W_ij = 0).
// The legacy force leaves the face rows a load of the order of p / (rho dx).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"

namespace {

constexpr double rock_E = 17e9, rock_nu = 0.14, rock_rho = 2600, dx = 0.01, p = 10e6;
constexpr int n = 32;  // particles a side

struct wet_moving : iksph::presets::elastic_solid<2> {
  using fluid_loading = iksph::two_phase_loading<double>;
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;
};

/// Largest |a| over the intact particles at least 3 dx inside the block (full kernel support),
/// in units of p / (rho dx), and over those of them within 2 dx of the slit.
struct imbalance {
  double interior = 0, faces = 0;
};

imbalance uniform_state(iksph::water_force force) {
  using vec = iksph::vector_t<double, 2>;
  using ten = iksph::tensor_t<double, 2>;
  using st = iksph::stepper<wet_moving>;
  const auto mat = iksph::elastic_material<>::from_young(rock_E, rock_nu, rock_rho);
  auto blk = iksph::scene::make_block<2>({vec::Zero(), vec::Constant(n * dx)}, dx, rock_rho);
  auto& ps = blk.particles;
  const double mid = (n / 2 + 0.5) * dx;  // a lattice row (sites at (k + 1/2) dx)
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const vec& x = ps.x[i];
    if (std::abs(x[1] - mid) < 0.5 * dx && x[0] > 8 * dx && x[0] < 24 * dx)  // 16 columns
      ps.state[i] = static_cast<std::uint8_t>(iksph::particle_state::water);
  }
  const typename wet_moving::eos eos(mat.bulk_modulus(), mat.density);
  iksph::scene::set_uniform_stress(ps, eos, ten(-p * ten::Identity()), -2 * rock_nu * p);
  typename st::policies pol{typename wet_moving::kernel(1.3 * dx), eos,
                            typename wet_moving::stress_model(mat.shear_modulus()),
                            typename wet_moving::integrator(0.2)};
  pol.pair_rule = iksph::extrapolated_pair_rule<double, true>(0.45, force);
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.initial_pressure = p;
  pol.fluid_loading.schedule.max_pressure = p;
  pol.fluid_loading.schedule.rate = 0;
  const st s(std::move(ps), pol);  // the constructor computes the accelerations
  const auto& q = s.particles();
  const double scale = p / (rock_rho * dx);
  imbalance r;
  for (std::size_t i = 0; i < q.n_real; ++i) {
    const vec& x = q.x[i];
    if (q.state[i] != static_cast<std::uint8_t>(iksph::particle_state::intact)) continue;
    if (std::min({x[0], x[1], n * dx - x[0], n * dx - x[1]}) < 3 * dx) continue;
    const double a = s.accelerations()[i].norm() / scale;
    r.interior = std::max(r.interior, a);
    if (std::abs(x[1] - mid) < 2.5 * dx) r.faces = std::max(r.faces, a);
  }
  return r;
}

}  // namespace

TEST_CASE("balanced water force: -p I around water at p is in equilibrium at every particle",
          "[pair_rule][balanced]") {
  const auto balanced = uniform_state(iksph::water_force::balanced);
  const auto legacy = uniform_state(iksph::water_force::legacy);
  std::printf(
      "uniform -p I beside a water slit at p: max |a| / (p / (rho dx)) inside the block: "
      "balanced %.3g (faces %.3g), legacy %.3g (faces %.3g)\n",
      balanced.interior, balanced.faces, legacy.interior, legacy.faces);
  // Measured: balanced 6.7e-15, legacy 0.45 (at the faces). Balanced: what is left is the
  // round-off of sums of O(1) terms in these units (the float kernel-gradient cache's mirror
  // pairs still cancel exactly); bound 1e-9. Legacy: the face rows carry
  // -p sum_intact V_j C_j grad W, O(1) in these units; bound 1e-2.
  CHECK(balanced.interior < 1e-9);
  CHECK(legacy.faces > 1e-2);
}
