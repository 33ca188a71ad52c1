// Run-time guard (iksph/drive/guard.hpp): non-finite fields, density ratio, strain increment
// and a collapsing time step are reported with step, particle, field and value; guarded_run
// writes the last good state and throws iksph::guard_error.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/drive/guard.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"

#include "support/throws.hpp"

namespace {

using iksph::testing::require_throws_naming;
using solid = iksph::presets::elastic_solid<2>;
using st = iksph::stepper<solid>;
using vec2 = iksph::vector_t<double, 2>;
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();

const auto rock = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
constexpr double dx = 0.01;

/// A free 10 x 10 block of the paper's rock, h = 1.3 dx, CFL 0.3 (or a fixed step),
/// vibrating with a smooth velocity field of amplitude `amp` m/s.
st make_block(double fixed_dt = 0, double amp = 0.05) {
  auto b = iksph::scene::make_block<2>({vec2(0, 0), vec2(10 * dx, 10 * dx)}, dx, rock.density);
  for (std::size_t i = 0; i < b.particles.n_real; ++i) {
    const vec2 x = b.particles.x[i];
    b.particles.v[i] = amp * vec2(std::sin(31.4 * x.y()), std::sin(31.4 * x.x()));
  }
  iksph::stepper_options<double, 2> opt;
  opt.fixed_dt = fixed_dt;
  return st(
      std::move(b.particles),
      {iksph::cubic_spline<2>(1.3 * dx), iksph::linear_eos<>(rock.bulk_modulus(), rock.density),
       iksph::jaumann_hypoelastic<2>(rock.shear_modulus()), iksph::kick_drift_kick<>(0.3)},
      opt);
}

}  // namespace

TEST_CASE("guard: a sound state passes; each kind of violation names particle, field, value",
          "[guard]") {
  st s = make_block();
  s.run(20);
  CHECK_FALSE(iksph::check(s).has_value());

  SECTION("non-finite velocity") {
    s.set_velocity(17, vec2(0.0, qnan));
    const auto v = iksph::check(s);
    REQUIRE(v);
    CHECK(v->particle == 17);
    CHECK(v->field == "v[1]");
    CHECK(std::isnan(v->value));
    CHECK(v->step == 20);
    const std::string m = v->message();
    INFO(m);
    CHECK(m.find("step 20, particle 17, field 'v[1]' = nan (must be finite)") != std::string::npos);
  }
  SECTION("strain increment |L| dt above the limit") {
    iksph::guard_limits<> lim;
    lim.max_strain_increment = 1e-12;  // far below the vibration's ~1e-7 per step
    const auto v = iksph::check(s, lim);
    REQUIRE(v);
    CHECK(v->field == "|L| dt");
    CHECK(v->value > 1e-12);
    CHECK(v->value < 1e-4);
    CHECK(v->limit.find("max_strain_increment") != std::string::npos);
  }
  SECTION("collapsing time step names the particle that sets it") {
    iksph::guard_limits<> lim;
    lim.reference_dt = s.next_dt();
    CHECK_FALSE(iksph::check(s, lim).has_value());
    s.set_velocity(42, vec2(1e8, 0));  // |v| = 4e4 c_p: dt falls to 2.6e-5 of its value
    const auto v = iksph::check(s, lim, 1e-12);
    REQUIRE(v);
    CHECK(v->field == "dt");
    CHECK(v->particle == 42);
    CHECK(v->value < 1e-3 * lim.reference_dt);
  }
}

TEST_CASE("guard: density ratio outside the documented range", "[guard]") {
  auto b = iksph::scene::make_block<2>({vec2(0, 0), vec2(10 * dx, 10 * dx)}, dx, rock.density);
  b.particles.rho[33] = 2.5 * rock.density;  // valid input, but outside [0.5, 2] rho0
  st s(std::move(b.particles),
       {iksph::cubic_spline<2>(1.3 * dx), iksph::linear_eos<>(rock.bulk_modulus(), rock.density),
        iksph::jaumann_hypoelastic<2>(rock.shear_modulus()), iksph::kick_drift_kick<>(0.3)});
  const auto v = iksph::check(s);
  REQUIRE(v);
  CHECK(v->particle == 33);
  CHECK(v->field == "rho/rho0");
  CHECK(v->value == Approx(2.5));
  CHECK(v->limit.find("[0.5, 2]") != std::string::npos);
  iksph::guard_limits<> wide;
  wide.max_density_ratio = 3;
  CHECK_FALSE(iksph::check(s, wide).has_value());
}

TEST_CASE("guarded_run stops an unstable run before NaN and writes the last good state",
          "[guard]") {
  // Fixed step 3 h / c_p: three times the CFL number at which kick-drift-kick is unstable
  // (docs/stability.md), so the vibration grows by orders of magnitude per step.
  const double h = 1.3 * dx;
  st s = make_block(3 * h / rock.p_wave_speed());
  const std::size_t n = s.particles().size();
  std::size_t written_step = 0, written_rows = 0;
  bool finite = true;
  auto writer = [&](const iksph::particle_set<2>& ps, std::size_t step, double) {
    written_step = step;
    written_rows = ps.size();
    for (std::size_t i = 0; i < ps.size(); ++i)
      finite = finite && ps.x[i].allFinite() && ps.v[i].allFinite() && std::isfinite(ps.rho[i]);
  };
  iksph::guard_limits<> lim;
  lim.check_every = 1;
  try {
    iksph::guarded_run(s, 10000, lim, writer);
    FAIL("the unstable run was not stopped");
  } catch (const iksph::guard_error& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("step " + std::to_string(e.step())) != std::string::npos);
    CHECK(m.find("particle " + std::to_string(e.particle())) != std::string::npos);
    CHECK(m.find("field '" + e.field() + "'") != std::string::npos);
    // Caught by a range guard, not by a NaN.
    CHECK(e.field().find('[') == std::string::npos);
    CHECK(std::isfinite(e.value()));
    CHECK(e.step() < 200);
    CHECK(e.last_good_step() + 1 == e.step());
    CHECK(written_step == e.last_good_step());
    CHECK(written_rows == n);
    CHECK(finite);
  }
}

TEST_CASE("guarded_run: a stable run passes; the default writer writes an atomic CSV", "[guard]") {
  st s = make_block();
  CHECK(iksph::guarded_run(s, 200) == 200);
  CHECK(s.step_count() == 200);

  const auto path = std::filesystem::temp_directory_path() / "iksph_test_guard_last_good.csv";
  std::filesystem::remove(path);
  st bad = make_block(3 * 1.3 * dx / rock.p_wave_speed());
  try {
    iksph::guarded_run(bad, 10000, {}, iksph::csv_state_writer{path});
    FAIL("the unstable run was not stopped");
  } catch (const iksph::guard_error& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find(path.string()) != std::string::npos);
    CHECK(e.last_good_step() % 10 == 0);  // check_every = 10
  }
  std::ifstream in(path);
  REQUIRE(in);
  std::string header, line;
  std::getline(in, header);
  CHECK(header == "index,real,state,x,y,vx,vy,rho,p,e,tau_xx,tau_xy,tau_yx,tau_yy,tau_zz");
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  CHECK(rows == 100);
  CHECK_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  std::filesystem::remove(path);
}

TEST_CASE("guard_limits: bad limits are refused naming the field and its range", "[guard]") {
  auto with = [](auto edit) {
    iksph::guard_limits<> l;
    edit(l);
    return l;
  };
  require_throws_naming([&] { with([](auto& l) { l.min_density_ratio = 1; }).validate(); },
                        "'min_density_ratio' must lie in (0, 1)");
  require_throws_naming([&] { with([](auto& l) { l.max_density_ratio = 0.9; }).validate(); },
                        "'max_density_ratio'");
  require_throws_naming([&] { with([](auto& l) { l.max_strain_increment = 0; }).validate(); },
                        "'max_strain_increment'");
  require_throws_naming([&] { with([](auto& l) { l.min_dt_ratio = 2; }).validate(); },
                        "'min_dt_ratio' must lie in (0, 1]");
  require_throws_naming([&] { with([](auto& l) { l.reference_dt = -1; }).validate(); },
                        "'reference_dt'");
  require_throws_naming([&] { with([](auto& l) { l.check_every = 0; }).validate(); },
                        "'check_every'");
  st s = make_block();
  require_throws_naming(
      [&] { iksph::guarded_run(s, 10, with([](auto& l) { l.check_every = 0; })); },
      "'check_every'");
}
