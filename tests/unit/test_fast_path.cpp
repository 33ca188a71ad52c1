// The clean-row sweeps (core/pair_sweeps.hpp) against the general row loop (core/passes.hpp):
// `stepper_options::clean_sweeps = false` sends every row through the general loop, which folds
// over the momentum form, the pair terms and the failed-neighbour rule. For every configuration
// that has a fast path, both runs must agree to round-off.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/eos/mie_grueneisen.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/viscosity/monaghan.hpp"

namespace {

constexpr double rock_E = 17e9, rock_nu = 0.14, rock_rho = 2600, dx = 0.01;

struct plain2 : iksph::presets::elastic_solid<2> {};
struct plain3 : iksph::presets::elastic_solid<3> {};
struct viscous2 : iksph::presets::elastic_solid<2> {  // the viscous sweep and the heating
  using eos = iksph::mie_grueneisen<double>;
  using viscosity = iksph::monaghan_viscosity<double>;
};
struct corrected2 : iksph::presets::elastic_solid<2> {  // the moment sums of the sweep
  using correction = iksph::randles_libersky<2>;
};
/// Water in a slit loads its faces: clean rows and rows with failed neighbours side by side.
template <class Rule>
struct wet2 : viscous2 {
  using fluid_loading = iksph::two_phase_loading<double>;
  using pair_rule = Rule;
};

template <class Config>
typename iksph::stepper<Config>::policies policies_for() {
  using st = iksph::stepper<Config>;
  const auto mat = iksph::elastic_material<>::from_young(rock_E, rock_nu, rock_rho);
  typename Config::eos eos = [&] {
    if constexpr (Config::eos::uses_energy)
      return typename Config::eos({mat.density, mat.bulk_modulus()});
    else
      return typename Config::eos(mat.bulk_modulus(), mat.density);
  }();
  typename st::policies pol{typename Config::kernel(1.3 * dx), eos,
                            typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(0.25)};
  if constexpr (Config::fluid_loading::enabled) {
    pol.fluid_loading.schedule.balance_steps = 0;
    pol.fluid_loading.schedule.initial_pressure = 2e6;
    pol.fluid_loading.schedule.rate = 2e4;  // Pa per step
  }
  return pol;
}

/// A free block, 16 particles a side, with a smooth initial velocity field (and, for the wet
/// configurations, a water-filled slit along its middle row).
template <class Config>
typename iksph::stepper<Config>::particles_type make_particles() {
  constexpr int D = Config::dimension;
  using vec = iksph::vector_t<double, D>;
  const double side = 16 * dx;
  auto blk = iksph::scene::make_block<D>({vec::Zero(), vec::Constant(side)}, dx, rock_rho);
  auto& ps = blk.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const vec& x = ps.x[i];
    vec v = vec::Zero();
    v[0] = 0.5 * std::sin(7 * x[1] / side + 1) + 0.2 * std::cos(5 * x[0] / side);
    v[1] = 0.4 * std::cos(3 * x[0] / side) - 0.3 * std::sin(11 * x[1] / side);
    ps.v[i] = v;
    if constexpr (Config::fluid_loading::enabled) {
      const bool slit = std::abs(x[1] - 0.5 * side) < 0.5 * dx && x[0] > 4 * dx && x[0] < 12 * dx;
      if (slit) ps.state[i] = static_cast<std::uint8_t>(iksph::particle_state::water);
    }
  }
  return std::move(ps);
}

template <class V>
double max_diff(const V& a, const V& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}
template <class V>
double max_norm(const V& a) {
  double m = 0;
  for (const auto& x : a) m = std::max(m, x.norm());
  return m;
}

template <class Config>
void compare_paths(const std::string& name, int steps) {
  using st = iksph::stepper<Config>;
  typename st::options_type general;
  general.clean_sweeps = false;
  st fast(make_particles<Config>(), policies_for<Config>());
  st slow(make_particles<Config>(), policies_for<Config>(), general);
  fast.run(static_cast<std::size_t>(steps));
  slow.run(static_cast<std::size_t>(steps));
  const auto& p = fast.particles();
  const auto& q = slow.particles();
  const double dxr = max_diff(p.x, q.x) / dx;
  const double dvr = max_diff(p.v, q.v) / max_norm(p.v);
  const double dtau = max_diff(p.tau, q.tau) / max_norm(p.tau);
  const double da =
      max_diff(fast.accelerations(), slow.accelerations()) / max_norm(fast.accelerations());
  std::printf(
      "fast path %-22s: %zu particles, %d steps; relative differences fast/general: a %.1e, "
      "x/dx %.1e, v %.1e, tau %.1e; events %zu / %zu\n",
      name.c_str(), p.n_real, steps, da, dxr, dvr, dtau, fast.events().size(),
      slow.events().size());
  // Round-off only: the same sums in another association order (a wrong fast path is O(1) off).
  // Measured (session 7): at most a 1.7e-13, x/dx 2.8e-15, v 7.7e-14, tau 1.8e-13; the bounds
  // leave a factor of about 50 for other compilers' association and contraction choices.
  CHECK(da < 1e-11);
  CHECK(dxr < 1e-13);
  CHECK(dvr < 5e-12);
  CHECK(dtau < 1e-11);
  CHECK(fast.events().size() == slow.events().size());
  CHECK(fast.time() == Approx(slow.time()).epsilon(1e-12));
}

}  // namespace

TEST_CASE("fast path: clean sweeps agree with the general loop (elastic, 2D and 3D)",
          "[fast_path]") {
  compare_paths<plain2>("elastic 2D", 200);
  compare_paths<plain3>("elastic 3D", 50);
}

TEST_CASE("fast path: clean sweeps agree with the general loop (viscosity, energy, correction)",
          "[fast_path]") {
  compare_paths<viscous2>("viscosity + energy", 200);
  compare_paths<corrected2>("gradient correction", 200);
}

TEST_CASE("fast path: clean sweeps agree with the general loop beside failed neighbours",
          "[fast_path]") {
  compare_paths<wet2<iksph::paper_pair_rule<double>>>("water slit, paper rule", 200);
  compare_paths<wet2<iksph::extrapolated_pair_rule<double, true>>>("water slit, moving ghosts",
                                                                   200);
}
