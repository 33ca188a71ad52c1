// Policies written outside the library (examples/user_policies/) plug into a configuration
// without editing a library header: a fluid-loading model and a pair term.
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/interaction/pair_rule.hpp"

#include "user_policies/setup.hpp"

namespace {
using decline = user::distance_decline_loading<2>;

/// The paper's uniform pressure with the same schedule, for comparison.
struct uniform : decline {
  template <class Vector>
  [[nodiscard]] double pressure_at(std::size_t, const Vector&) const {
    return pressure();
  }
};
/// The wet plate with the moving-ghost rule and shielding (presets::hydrofrac's pair rule): the
/// intact pairs across the slit are cut by its water particles and carry their pressure.
template <class Loading>
struct wet_plate_cut : user::wet_plate<Loading> {
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;
};
}  // namespace

TEST_CASE(
    "user fluid loading: with shielding, the pairs cut by the slit carry the local pressure of "
    "the water particle that cuts them",
    "[user_policies]") {
  // As below, with every intact pair across the slit cut (three-point shielding) and loaded by
  // the moving-ghost rule's ghost force at the pressure of its cutter, the water particle nearest
  // the pair's midpoint (a midpoint between two water particles takes one of them: up to half a
  // spacing off, p / p_well 1 / 60 off). Measured: within 0.001 of p / p_well on the face, and
  // 1.003 of it at the far end. Loaded at the well's pressure instead (before the cutters),
  // 0.089 off, and the far end 1.335 times its share.
  const auto plate = user::make_slit_plate();
  auto pol = user::rock_policies<wet_plate_cut<decline>>();
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.initial_pressure = 1e6;
  pol.fluid_loading.well = plate.well;
  pol.fluid_loading.reach = 30 * user::dx;
  auto upol = user::rock_policies<wet_plate_cut<uniform>>();
  upol.fluid_loading.schedule = pol.fluid_loading.schedule;
  const iksph::stepper<wet_plate_cut<decline>> s(plate.particles, pol);
  const iksph::stepper<wet_plate_cut<uniform>> u(plate.particles, upol);
  double worst = 0, far = 0;
  for (std::size_t k = 3; k + 3 < plate.face.size(); ++k) {
    const std::size_t i = plate.face[k];
    const iksph::vector_t<double, 2> below(s.particles().x[i][0], plate.well[1]);
    const double ratio = s.policy().fluid_loading.pressure_at(i, below) / 1e6;
    const double a = s.accelerations()[i][1], a_uniform = u.accelerations()[i][1];
    REQUIRE(a_uniform > 0);
    worst = std::max(worst, std::abs(a / a_uniform - ratio));
    far = a / a_uniform / ratio;
  }
  std::printf(
      "shielded slit: |a / a_uniform - p / p_well| <= %.3f on the face; at its far end a / "
      "a_uniform = %.3f p / p_well\n",
      worst, far);
  CHECK(worst < 0.02);
  CHECK(far == Approx(1).margin(0.1));
}

TEST_CASE("user fluid loading: the face load follows the pressure falling from the well",
          "[user_policies]") {
  // At t = 0 the plate is stress free, so a face particle's acceleration is the sum of the water
  // neighbours' ghost forces, each linear in its own pressure. The neighbours of a face particle
  // lie symmetrically in x about it, so for a pressure linear in x the sum is the uniform
  // pressure's times p(x_i) / p_well: exactly, up to round-off, away from the slit's ends.
  const auto plate = user::make_slit_plate();
  auto pol = user::rock_policies<user::wet_plate<decline>>();
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.initial_pressure = 1e6;
  pol.fluid_loading.well = plate.well;
  pol.fluid_loading.reach = 30 * user::dx;
  auto upol = user::rock_policies<user::wet_plate<uniform>>();
  upol.fluid_loading.schedule = pol.fluid_loading.schedule;
  const iksph::stepper<user::wet_plate<decline>> s(plate.particles, pol);
  const iksph::stepper<user::wet_plate<uniform>> u(plate.particles, upol);
  REQUIRE(s.water_pressure() == 1e6);
  REQUIRE(plate.face.size() == 26);  // x = 5.5 .. 30.5 dx
  double worst = 0;
  for (std::size_t k = 3; k + 3 < plate.face.size(); ++k) {  // 2h = 2.6 dx from either end
    const std::size_t i = plate.face[k];
    // p along the slit (the water row), below face particle i
    const iksph::vector_t<double, 2> below(s.particles().x[i][0], plate.well[1]);
    const double ratio = s.policy().fluid_loading.pressure_at(i, below) / 1e6;
    const double a = s.accelerations()[i][1], a_uniform = u.accelerations()[i][1];
    REQUIRE(a_uniform > 0);  // water below pushes the face up
    worst = std::max(worst, std::abs(a / a_uniform - ratio));
  }
  std::printf("distance_decline_loading: |a / a_uniform - p / p_well| <= %.2e on the face\n",
              worst);
  CHECK(worst < 1e-12);
  // The model's validate() is called by the stepper.
  pol.fluid_loading.reach = 0;
  CHECK_THROWS_WITH((iksph::stepper<user::wet_plate<decline>>(plate.particles, pol)),
                    Catch::Contains("'reach' must be > 0"));
}

TEST_CASE("user pair term: a Laplacian viscosity conserves momentum and damps vibration",
          "[user_policies]") {
  using plain_cfg = iksph::presets::elastic_solid<2>;
  auto vpol = user::rock_policies<user::viscous_block>();
  std::get<0>(vpol.pair_terms).mu = 2e4;
  iksph::stepper<plain_cfg> plain(user::make_vibrating_block(), user::rock_policies<plain_cfg>());
  iksph::stepper<user::viscous_block> damped(user::make_vibrating_block(), vpol);
  const double e0 = plain.kinetic_energy() + plain.elastic_energy();
  const auto p0 = damped.momentum();
  double p_scale = 0;
  for (std::size_t i = 0; i < damped.particles().n_real; ++i)
    p_scale += damped.particles().mass[i] * damped.particles().v[i].norm();
  plain.run(400);
  damped.run(400);
  const double e_plain = (plain.kinetic_energy() + plain.elastic_energy()) / e0;
  const double e_damped = (damped.kinetic_energy() + damped.elastic_energy()) / e0;
  const double dp = (damped.momentum() - p0).norm() / p_scale;
  std::printf(
      "laplacian_viscosity: mechanical energy after 400 steps %.4f (without it %.4f); momentum "
      "change %.1e of sum m|v|\n",
      e_damped, e_plain, dp);
  CHECK(std::abs(e_plain - 1) < 2e-3);  // the plain solid conserves energy (docs: 8e-4 drift)
  CHECK(e_damped < 0.9);                // the term dissipates
  CHECK(dp < 1e-12);                    // antisymmetric pair force: momentum to round-off
  // A rigid translation is not damped: the relative velocities are zero.
  auto moving = user::make_vibrating_block();
  for (auto& v : moving.v) v = iksph::vector_t<double, 2>(1.5, -0.5);
  const iksph::stepper<user::viscous_block> rigid(moving, vpol);
  double a_max = 0;
  for (const auto& a : rigid.accelerations()) a_max = std::max(a_max, a.norm());
  CHECK(a_max == 0);
}
