// Scene building and state checks: make_block, add_stress_layer, set_uniform_stress,
// particle_set::validate, and the elastic constants of elastic_material.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/eos/linear.hpp"
#include "iksph/eos/mie_grueneisen.hpp"
#include "iksph/scene/block.hpp"

#include "support/throws.hpp"

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

template <int D>
using vec = iksph::vector_t<double, D>;
template <int D>
using tens = iksph::tensor_t<double, D>;

using iksph::testing::require_throws_naming;

/// Index of the real particle nearest to x (brute force; first one on ties).
template <int D>
std::size_t nearest_real(const iksph::particle_set<D>& ps, const vec<D>& x) {
  std::size_t best = 0;
  double d2 = HUGE_VAL;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const double e = (ps.x[i] - x).squaredNorm();
    if (e < d2) {
      d2 = e;
      best = i;
    }
  }
  return best;
}

}  // namespace

// ---- make_block
// ----------------------------------------------------------------------------------

TEST_CASE("make_block: lattice counts, positions and masses", "[scene]") {
  const double rho0 = 2600.0;
  for (const int n : {1, 7, 20}) {
    const double dx = 0.05;
    const auto b =
        iksph::scene::make_block<2>({{-0.3, 0.1}, {-0.3 + n * dx, 0.1 + n * dx}}, dx, rho0);
    CHECK(b.particles.size() == static_cast<std::size_t>(n * n));
    CHECK(b.particles.n_real == static_cast<std::size_t>(n * n));
    CHECK(b.cells[0] == n);
    CHECK(b.cells[1] == n);
    b.particles.validate();
    for (std::size_t i = 0; i < b.particles.size(); ++i) {
      // rho0 dx^2 by std::pow: within 2 ulp.
      CHECK(std::abs(b.particles.mass[i] - rho0 * dx * dx) <= 2 * eps * rho0 * dx * dx);
      CHECK(b.particles.rho[i] == rho0);
      CHECK(b.particles.x0[i] == b.particles.x[i]);
    }
    // Sites at lo + (k + 1/2) dx, first axis fastest.
    CHECK(b.particles.x[0].isApprox(vec<2>(-0.3 + dx / 2, 0.1 + dx / 2), 1e-14));
    if (n > 1) CHECK(b.particles.x[1].isApprox(vec<2>(-0.3 + 1.5 * dx, 0.1 + dx / 2), 1e-14));
  }
  // 3D: a 4 x 5 x 6 box.
  const double dx = 0.1;
  const auto b3 = iksph::scene::make_block<3>({{0, 0, 0}, {0.4, 0.5, 0.6}}, dx, 1000.0);
  CHECK(b3.particles.size() == 4u * 5u * 6u);
  CHECK(b3.particles.mass[0] == Approx(1000.0 * dx * dx * dx).epsilon(4 * eps));
  CHECK(b3.particles.tau_zz.empty());  // no out-of-plane component in 3D
}

TEST_CASE("make_block: a hole removes exactly the sites with r < radius", "[scene]") {
  const double dx = 0.01;
  const iksph::scene::box<2> domain{{0.0, 0.0}, {0.5, 0.4}};
  // Radii and centres chosen so that no site lies within 1e-6 dx of a hole's rim, so rounding
  // cannot decide membership.
  const std::vector<iksph::scene::circular_hole<2>> holes{{{0.2, 0.2}, 0.0733},
                                                          {{0.41, 0.13}, 0.0291}};
  const auto b = iksph::scene::make_block<2>(domain, dx, 2600.0, holes);
  std::size_t inside = 0;
  double closest = HUGE_VAL;
  for (int i = 0; i < 50; ++i) {
    for (int j = 0; j < 40; ++j) {
      const vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      bool in = false;
      for (const auto& h : holes) {
        const double r = (x - h.centre).norm();
        closest = std::min(closest, std::abs(r - h.radius));
        in = in || r < h.radius;
      }
      inside += in ? 1 : 0;
    }
  }
  REQUIRE(closest > 1e-6 * dx);
  std::printf("make_block: 2000 sites, %zu inside the holes (brute force), %zu particles\n", inside,
              b.particles.size());
  CHECK(b.particles.size() == 2000 - inside);
  CHECK(inside > 150);  // pi (0.0733^2 + 0.0291^2) / dx^2 = 195.4 sites expected
  std::size_t marked = 0;
  for (const auto s : b.site) marked += s < 0 ? 1 : 0;
  CHECK(marked == inside);
  for (std::size_t i = 0; i < b.particles.size(); ++i)
    for (const auto& h : holes) CHECK((b.particles.x[i] - h.centre).norm() >= h.radius);
}

TEST_CASE("make_block: bad input throws std::invalid_argument naming the field", "[scene]") {
  using iksph::scene::make_block;
  const iksph::scene::box<2> unit{{0, 0}, {1, 1}};
  require_throws_naming([&] { make_block<2>(unit, 0.0, 1000.0); }, "'dx'");
  require_throws_naming([&] { make_block<2>(unit, -0.1, 1000.0); }, "'dx'");
  require_throws_naming([&] { make_block<2>(unit, std::nan(""), 1000.0); }, "'dx'");
  require_throws_naming([&] { make_block<2>(unit, 0.1, 0.0); }, "'rho0'");
  // 1 / 0.3 = 3.33 dx: not a whole number.
  require_throws_naming([&] { make_block<2>(unit, 0.3, 1000.0); }, "'dx'");
  require_throws_naming([&] { make_block<2>({{0, 0}, {1, 0.35}}, 0.1, 1000.0); }, "'domain'");
  require_throws_naming([&] { make_block<2>({{0, 0}, {0, 1}}, 0.1, 1000.0); }, "'domain'");
  // Holes: outside, crossing a side, or with a bad radius.
  require_throws_naming([&] { make_block<2>(unit, 0.1, 1000.0, {{{1.5, 0.5}, 0.1}}); }, "hole");
  require_throws_naming([&] { make_block<2>(unit, 0.1, 1000.0, {{{0.95, 0.5}, 0.1}}); }, "hole");
  require_throws_naming([&] { make_block<2>(unit, 0.1, 1000.0, {{{0.5, 0.5}, 0.0}}); }, "'radius'");
}

// ---- add_stress_layer
// ----------------------------------------------------------------------------

TEST_CASE("add_stress_layer: counts, partners on the nearest side, stress held", "[scene]") {
  using iksph::scene::side;
  const int n = 10, layers = 3;
  const double dx = 0.02;
  const iksph::scene::box<2> domain{{0, 0}, {n * dx, n * dx}};
  tens<2> sigma;
  sigma << -10e6, 1e6, 1e6, -20e6;

  struct expect {
    unsigned sides;
    std::size_t count;
  };
  for (const auto& [sides, count] :
       {expect{iksph::scene::all_sides, (n + 6) * (n + 6) - n * n},
        expect{side::x_lo | side::x_hi, 2 * 3 * n}, expect{side::x_lo, 3 * n},
        expect{side::y_lo | side::x_hi, 2 * 3 * n + 3 * 3}}) {
    auto b = iksph::scene::make_block<2>(domain, dx, 2600.0);
    const auto layer = iksph::scene::add_stress_layer<2>(b, sides, layers, sigma, 10);
    const auto& ps = b.particles;
    INFO("sides mask " << sides);
    CHECK(ps.n_real == static_cast<std::size_t>(n * n));
    CHECK(ps.boundary_count() == count);
    REQUIRE(layer.partner.size() == count);
    CHECK(layer.sigma_far == sigma);
    CHECK(layer.ramp_steps == 10u);
    ps.validate();
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t g = ps.n_real + k;
      const vec<2>& xg = ps.x[g];
      // Outside the box, within `layers` dx of it, on a chosen side.
      const bool out_x = xg.x() < 0 || xg.x() > n * dx, out_y = xg.y() < 0 || xg.y() > n * dx;
      CHECK((out_x || out_y));
      if (xg.x() < 0) CHECK((sides & side::x_lo));
      if (xg.x() > n * dx) CHECK((sides & side::x_hi));
      if (xg.y() < 0) CHECK((sides & side::y_lo));
      if (xg.y() > n * dx) CHECK((sides & side::y_hi));
      CHECK(xg.x() > -layers * dx);
      CHECK(xg.y() < (n + layers) * dx);
      // The partner is the nearest real particle (brute force), i.e. the one on the nearest side.
      CHECK(layer.partner[k] == nearest_real<2>(ps, xg));
      CHECK(ps.mass[g] == ps.mass[0]);
      CHECK(ps.rho[g] == ps.rho[layer.partner[k]]);
    }
    // After apply(), each boundary particle carries the ramped far-field stress.
    auto ps2 = ps;
    const std::vector<tens<2>> zero_l(ps2.n_real, tens<2>::Zero());
    layer.apply(ps2, zero_l, 0.0, 5);  // step 5 of a 10-step ramp: half
    for (std::size_t g = ps2.n_real; g < ps2.size(); ++g) {
      CHECK((ps2.stress(g) - 0.5 * sigma).norm() <= 4 * eps * sigma.norm());
      CHECK(ps2.v[g].norm() == 0.0);
    }
    layer.apply(ps2, zero_l, 0.0, 10);
    CHECK((ps2.stress(ps2.n_real) - sigma).norm() <= 4 * eps * sigma.norm());
  }
  // 3D, all sides.
  auto b3 = iksph::scene::make_block<3>({{0, 0, 0}, {0.1, 0.1, 0.1}}, 0.02, 1000.0);
  iksph::scene::add_stress_layer<3>(b3, iksph::scene::all_sides, 2, tens<3>::Zero().eval());
  CHECK(b3.particles.boundary_count() == 9u * 9 * 9 - 5 * 5 * 5);
}

TEST_CASE("add_stress_layer: bad input throws", "[scene]") {
  auto b = iksph::scene::make_block<2>({{0, 0}, {0.2, 0.2}}, 0.02, 2600.0);
  tens<2> asym;
  asym << 0, 1, 2, 0;
  require_throws_naming(
      [&] { iksph::scene::add_stress_layer<2>(b, 3u, 0, tens<2>::Zero().eval()); }, "'layers'");
  require_throws_naming([&] { iksph::scene::add_stress_layer<2>(b, 3u, 3, asym); }, "'sigma_far'");
  // A hole whose removed sites reach the first row next to x_lo.
  auto holed =
      iksph::scene::make_block<2>({{0, 0}, {0.2, 0.2}}, 0.02, 2600.0, {{{0.035, 0.1}, 0.03}});
  REQUIRE(holed.site[static_cast<std::size_t>(holed.site_index({0, 5}))] < 0);
  require_throws_naming(
      [&] {
        iksph::scene::add_stress_layer<2>(holed, iksph::scene::x_lo, 3, tens<2>::Zero().eval());
      },
      "hole");
}

// ---- set_uniform_stress
// --------------------------------------------------------------------------

TEST_CASE("set_uniform_stress: stress and sigma_zz as requested, density from the EOS", "[scene]") {
  const auto mat = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
  const double k = mat.bulk_modulus(), rho0 = mat.density;
  tens<2> comp, tens_state;
  comp << -10e6, 2e6, 2e6, -20e6;      // confining stress (compression)
  tens_state << 5e6, -1e6, -1e6, 2e6;  // tension
  const iksph::linear_eos<double> lin(k, rho0);
  const iksph::mie_grueneisen<double> mg(
      {.rho0 = rho0, .a0 = k, .b0 = 3 * k, .c0 = 5 * k, .gamma = 1.2});

  auto check = [&](const auto& eos, const tens<2>& sigma, double szz, const char* name) {
    auto b = iksph::scene::make_block<2>({{0, 0}, {0.1, 0.1}}, 0.02, rho0);
    iksph::scene::set_uniform_stress(b.particles, eos, sigma, szz);
    const auto& ps = b.particles;
    const double p = -(sigma.trace() + szz) / 3;
    double worst_p = 0;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      // stress = tau - p I = (sigma + p I) - p I: rounding of |sigma| + |p|, far inside 1e-9.
      CHECK((ps.stress(i) - sigma).norm() <= 1e-9 * sigma.norm());
      CHECK(std::abs(ps.stress_zz(i) - szz) <= 1e-9 * sigma.norm());
      // tau is a 3D deviator.
      CHECK(std::abs(ps.tau[i].trace() + ps.tau_zz[i]) <= 1e-9 * sigma.norm());
      CHECK(ps.e[i] == 0.0);
      // The density is the EOS inverse of p: Newton converged to 1e-9 relative of p (the
      // pressure's own rounding is eps K / |p| ~ 1e-13 here).
      const double pe = eos.pressure(ps.rho[i], 0.0);
      worst_p = std::max(worst_p, std::abs(pe - p) / std::abs(p));
      CHECK(std::abs(pe - p) <= 1e-9 * std::abs(p));
    }
    std::printf(
        "set_uniform_stress %s: p = %.4e Pa, rho/rho0 - 1 = %.4e, |p_eos(rho) - p|/|p| = "
        "%.2e\n",
        name, p, ps.rho[0] / rho0 - 1, worst_p);
    return ps.rho[0];
  };
  const double szz_c = 0.14 * (comp.trace()), szz_t = 0.14 * tens_state.trace();
  const double rho_lin_c = check(lin, comp, szz_c, "linear, compression");
  check(lin, tens_state, szz_t, "linear, tension");
  const double rho_mg_c = check(mg, comp, szz_c, "Mie-Grueneisen, compression");
  const double rho_mg_t = check(mg, tens_state, szz_t, "Mie-Grueneisen, tension");
  // The stiffer cubic Hugoniot needs less compression for the same pressure ...
  CHECK(rho_mg_c < rho_lin_c);
  CHECK(rho_mg_c > rho0);
  // ... while in tension eta < 0 and only a0 eta (with the Gamma factor) acts.
  CHECK(rho_mg_t < rho0);
  // A strongly compressed state where b0, c0 dominate: eta ~ 0.3, the Newton inverse must still
  // converge to 1e-9.
  check(mg, (-5e9 * tens<2>::Identity()).eval(), -5e9, "Mie-Grueneisen, eta ~ 0.3");
}

// ---- particle_set::validate
// ----------------------------------------------------------------------

TEST_CASE("particle_set::validate names the inconsistent field", "[scene]") {
  auto good = iksph::scene::make_block<2>({{0, 0}, {0.1, 0.1}}, 0.02, 2600.0).particles;
  good.validate();
  {
    auto ps = good;
    ps.mass[3] = 0;
    require_throws_naming([&] { ps.validate(); }, "'mass'");
    ps.mass[3] = -1;
    require_throws_naming([&] { ps.validate(); }, "'mass'");
  }
  {
    auto ps = good;
    ps.n_real = 0;
    require_throws_naming([&] { ps.validate(); }, "n_real");
  }
  {
    auto ps = good;
    ps.rho.pop_back();
    require_throws_naming([&] { ps.validate(); }, "'rho'");
  }
  {
    auto ps = good;
    ps.tau_zz.push_back(0);
    require_throws_naming([&] { ps.validate(); }, "'tau_zz'");
  }
  {
    auto ps = good;
    ps.rho[0] = 0;
    require_throws_naming([&] { ps.validate(); }, "'rho'");
  }
  {
    auto ps = good;
    ps.x[1].x() = std::nan("");
    require_throws_naming([&] { ps.validate(); }, "'x'");
  }
  {
    iksph::particle_set<2> ps;
    require_throws_naming([&] { ps.validate(); }, "n_real");
    ps.add({0.0, 0.0}, 1.0, 1000.0, /*boundary=*/true);
    CHECK_THROWS_AS(ps.add({1.0, 0.0}, 1.0, 1000.0), std::logic_error);  // real after boundary
  }
}

// ---- elastic_material
// ----------------------------------------------------------------------------

TEST_CASE("elastic_material: the paper's rock and the checks", "[scene][material]") {
  const auto rock = iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
  const double k = rock.bulk_modulus(), g = rock.shear_modulus(), ep = rock.plane_strain_modulus();
  std::printf(
      "rock E = 17 GPa, nu = 0.14, rho = 2600: K = %.4f GPa, G = %.4f GPa, E' = %.4f GPa, "
      "c_p = %.2f m/s, c_s = %.2f m/s, c0 = %.2f m/s\n",
      k / 1e9, g / 1e9, ep / 1e9, rock.p_wave_speed(), rock.s_wave_speed(),
      rock.bulk_sound_speed());
  // Closed forms, same operations: a few ulp.
  CHECK(k == Approx(17e9 / (3 * 0.72)).epsilon(1e-14));
  CHECK(g == Approx(17e9 / 2.28).epsilon(1e-14));
  CHECK(ep == Approx(17e9 / (1 - 0.0196)).epsilon(1e-14));
  // ../shared/VALIDATION.md quotes 4 significant figures: K = 7.870, G = 7.456, E' = 17.34 GPa.
  CHECK(std::abs(k - 7.870e9) < 0.0005e9);
  CHECK(std::abs(g - 7.456e9) < 0.0005e9);
  CHECK(std::abs(ep - 17.34e9) < 0.005e9);
  // ... and c_p = 2617, c_s = 1693 m/s, quoted to the metre: within 1 m/s.
  CHECK(std::abs(rock.p_wave_speed() - 2617.0) < 1.0);
  CHECK(std::abs(rock.s_wave_speed() - 1693.0) < 1.0);
  // Consistency of the isotropic relations: E = 9 K G / (3K + G), nu = (3K - 2G) / (2(3K + G)).
  CHECK(9 * k * g / (3 * k + g) == Approx(17e9).epsilon(1e-14));
  CHECK((3 * k - 2 * g) / (2 * (3 * k + g)) == Approx(0.14).epsilon(1e-13));

  using em = iksph::elastic_material<double>;
  require_throws_naming([] { em::from_young(0.0, 0.2, 1000.0); }, "'E'");
  require_throws_naming([] { em::from_young(-1e9, 0.2, 1000.0); }, "'E'");
  require_throws_naming([] { em::from_young(HUGE_VAL, 0.2, 1000.0); }, "'E'");
  require_throws_naming([] { em::from_young(1e9, 0.5, 1000.0); }, "'nu'");
  require_throws_naming([] { em::from_young(1e9, -1.0, 1000.0); }, "'nu'");
  require_throws_naming([] { em::from_young(1e9, 0.7, 1000.0); }, "'nu'");
  require_throws_naming([] { em::from_young(1e9, std::nan(""), 1000.0); }, "'nu'");
  require_throws_naming([] { em::from_young(1e9, 0.2, 0.0); }, "'rho0'");
  require_throws_naming([] { em::from_young(1e9, 0.2, -5.0); }, "'rho0'");
  // The limits just inside the admissible range are accepted.
  CHECK_NOTHROW(em::from_young(1e9, 0.4999, 1000.0));
  CHECK_NOTHROW(em::from_young(1e9, -0.9999, 1000.0));
}
