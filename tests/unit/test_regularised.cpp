// regularised<Inner> (fracture/regularised.hpp): a criterion evaluated on the stress averaged over
// a material length l_c.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/material.hpp"
#include "iksph/base/principal.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/fracture/regularised.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/block.hpp"

namespace {

using ps_type = iksph::particle_set<2, double>;
using mc = iksph::mohr_coulomb<double>;
constexpr double dx = 0.01;

/// A 30 x 30 block of the paper's rock (dx = 1 cm), stress free.
ps_type block(int n = 30) {
  auto b = iksph::scene::make_block<2>({{0.0, 0.0}, {n * dx, n * dx}}, dx, 2600.0);
  return std::move(b.particles);
}

/// Sets particle i's total stress to sigma (in plane) and sigma_zz (p from the mean of the
/// three normal stresses, tau the rest).
void set_stress(ps_type& ps, std::size_t i, const iksph::tensor_t<double, 2>& sigma, double zz) {
  const double p = -(sigma(0, 0) + sigma(1, 1) + zz) / 3;
  ps.p[i] = p;
  ps.tau[i] = sigma + p * iksph::tensor_t<double, 2>::Identity();
  ps.tau_zz[i] = zz + p;
}

iksph::tensor_t<double, 2> tensor(double xx, double yy, double xy) {
  iksph::tensor_t<double, 2> t;
  t << xx, xy, xy, yy;
  return t;
}

/// The verdicts of criterion `f` for every intact real particle, as the stepper asks.
template <class F>
std::vector<iksph::failure_mode> verdicts(F& f, const ps_type& ps) {
  const iksph::neighbour_list nl;
  const iksph::criterion_view<2, double> v{ps, nl, 2.6 * dx, dx};
  f.prepare(v);
  std::vector<iksph::failure_mode> out(ps.n_real, iksph::failure_mode::none);
  for (std::size_t i = 0; i < ps.n_real; ++i)
    if (ps.state[i] == 0) out[i] = f.evaluate_particle(v, i);
  return out;
}

/// The local verdicts of `inner`, as core/tracker.hpp computes them.
template <class Inner>
std::vector<iksph::failure_mode> local(const Inner& inner, const ps_type& ps) {
  std::vector<iksph::failure_mode> out(ps.n_real, iksph::failure_mode::none);
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (ps.state[i] != 0) continue;
    const auto s = iksph::principal_stresses<double, 2>(ps.stress(i), ps.tau_zz[i] - ps.p[i]);
    out[i] = inner.evaluate(s[0], s[1], s[2]);
  }
  return out;
}

std::size_t count_failed(const std::vector<iksph::failure_mode>& v) {
  std::size_t n = 0;
  for (const auto m : v) n += m != iksph::failure_mode::none;
  return n;
}

/// A smooth random field: a sum of a few plane waves of wavelength >= 8 dx on top of
/// sigma_xx = 15 MPa, sigma_yy = -5 MPa; some particles pass the paper's strength.
void smooth_field(ps_type& ps, unsigned seed, double amplitude) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  struct wave {
    double kx, ky, phase, axx, ayy, axy;
  };
  std::vector<wave> waves;
  for (int k = 0; k < 4; ++k) {
    const double len = (8 + 20 * u(rng)) * dx, ang = 6.283185307179586 * u(rng);
    waves.push_back({6.283185307179586 / len * std::cos(ang),
                     6.283185307179586 / len * std::sin(ang), 6.283185307179586 * u(rng),
                     u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5});
  }
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    double xx = 15e6, yy = -5e6, xy = 0;
    for (const auto& w : waves) {
      const double s = std::sin(w.kx * ps.x[i][0] + w.ky * ps.x[i][1] + w.phase);
      xx += amplitude * w.axx * s, yy += amplitude * w.ayy * s, xy += amplitude * w.axy * s;
    }
    set_stress(ps, i, tensor(xx, yy, xy), 0.14 * (xx + yy));
  }
}

template <class Inner>
struct reg_config : iksph::presets::two_phase_iksph<2> {
  using fracture = Inner;
  using boundary = iksph::no_boundary;
};

/// test_field_criterion's block: 16 x 16 at sigma_xx = 20 MPa, one particle at 30 MPa (above
/// the 25.5 MPa tensile strength); `steps` steps; returns the event log.
template <class Config>
auto run_hot_block(const typename Config::fracture& f, int steps) {
  using st = iksph::stepper<Config>;
  const auto mat = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
  auto b = iksph::scene::make_block<2>({{0.0, 0.0}, {16 * dx, 16 * dx}}, dx, mat.density);
  typename st::policies pol{
      typename Config::kernel(1.3 * dx), typename Config::eos({mat.density, mat.bulk_modulus()}),
      typename Config::stress_model(mat.shear_modulus()), typename Config::integrator()};
  pol.fracture = f;
  iksph::scene::set_uniform_stress(b.particles, pol.eos, tensor(20e6, 0, 0), 0.14 * 20e6);
  b.particles.tau[7 * 16 + 7](0, 0) += 10e6;
  st run(std::move(b.particles), pol);
  for (int k = 0; k < steps; ++k) run.step();
  return std::pair{run.events(), run.particles().stress(0)(0, 0)};
}

}  // namespace

TEST_CASE("regularised: l_c = 0 gives the inner criterion's verdicts", "[fracture][regularised]") {
  ps_type ps = block();
  smooth_field(ps, 7, 30e6);
  for (std::size_t i = 0; i < ps.n_real; i += 37) ps.state[i] = 1;  // some damaged
  const mc inner;
  iksph::regularised<mc> f(inner, 0.0);
  const auto reg = verdicts(f, ps), loc = local(inner, ps);
  std::printf("regularised l_c = 0: %zu of %zu fail, as locally %zu\n", count_failed(reg),
              ps.n_real, count_failed(loc));
  CHECK(count_failed(loc) > 10);
  CHECK(reg == loc);

  // Through the stepper: events identical (particle, step, kind) and the stress bit for bit.
  using local_cfg = reg_config<iksph::rankine<double>>;
  using reg_cfg = reg_config<iksph::regularised<iksph::rankine<double>>>;
  const auto [le, ls] = run_hot_block<local_cfg>(iksph::rankine<double>(), 20);
  const auto [re, rs] = run_hot_block<reg_cfg>(
      iksph::regularised<iksph::rankine<double>>(iksph::rankine<double>(), 0.0), 20);
  REQUIRE(le.size() >= 1);
  REQUIRE(le.size() == re.size());
  for (std::size_t k = 0; k < le.size(); ++k) {
    CHECK(le[k].particle == re[k].particle);
    CHECK(le[k].step == re[k].step);
    CHECK(le[k].kind == re[k].kind);
  }
  CHECK(ls == rs);
}

TEST_CASE("regularised: a uniform stress field gives the local verdict",
          "[fracture][regularised]") {
  const mc inner;
  // Below the envelope; in shear (20/-20 MPa: (s1 - s3)/2 = 20 >= c cos(phi) = 17.7 MPa); in
  // tension (s1 = 27 MPa >= sigma_t = 25.5 MPa).
  const std::array<iksph::tensor_t<double, 2>, 3> fields{
      tensor(10e6, -5e6, 2e6), tensor(20e6, -20e6, 0), tensor(27e6, 0, 0)};
  const std::array<iksph::failure_mode, 3> expected{
      iksph::failure_mode::none, iksph::failure_mode::shear, iksph::failure_mode::tensile};
  for (std::size_t k = 0; k < fields.size(); ++k) {
    ps_type ps = block();
    for (std::size_t i = 0; i < ps.n_real; ++i) set_stress(ps, i, fields[k], 0);
    for (const auto filter : {iksph::regularised_filter::convex, iksph::regularised_filter::off}) {
      iksph::regularised<mc> f(inner, 3 * dx, filter);
      const auto reg = verdicts(f, ps), loc = local(inner, ps);
      CHECK(loc[0] == expected[k]);
      CHECK(reg == loc);
    }
  }
}

TEST_CASE("regularised: one overstressed particle in a calm field fails only locally",
          "[fracture][regularised]") {
  ps_type ps = block();
  const mc inner;
  for (std::size_t i = 0; i < ps.n_real; ++i) set_stress(ps, i, tensor(10e6, 0, 0), 1.4e6);
  const std::size_t hot = 15 * 30 + 15;
  set_stress(ps, hot, tensor(40e6, 0, 0), 5.6e6);  // s1 = 40 MPa > sigma_t: tensile locally
  iksph::regularised<mc> loc0(inner, 0.0), reg(inner, 3 * dx);
  const auto lv = verdicts(loc0, ps), rv = verdicts(reg, ps);
  const auto s = reg.averaged_principal(ps, hot);
  std::printf("one hot particle: local %zu failed, l_c = 3 dx %zu failed; averaged s1 %.3f MPa\n",
              count_failed(lv), count_failed(rv), s[0] / 1e6);
  CHECK(count_failed(lv) == 1);
  CHECK(lv[hot] == iksph::failure_mode::tensile);
  CHECK(count_failed(rv) == 0);
  // The bell weight over pi (3 dx)^2: about 28 neighbours, the particle's own weight 1 of a sum
  // of about 9.5: s1 = 10 + 30 / 9.5 ~ 13 MPa.
  CHECK(s[0] > 10e6);
  CHECK(s[0] < 15e6);
  // Damaged neighbours carry no weight: with all but the hot particle's ring-1 neighbours
  // damaged, the average is over the material left (the hot particle and its 8 neighbours).
  for (std::size_t i = 0; i < ps.n_real; ++i)
    if ((ps.x[i] - ps.x[hot]).norm() > 1.5 * dx) ps.state[i] = 1;
  iksph::regularised<mc> reg2(inner, 3 * dx, iksph::regularised_filter::off);
  (void)verdicts(reg2, ps);
  const auto s2 = reg2.averaged_principal(ps, hot);
  std::printf("one hot particle with 8 intact neighbours: averaged s1 %.3f MPa\n", s2[0] / 1e6);
  CHECK(s2[0] > s[0]);
}

TEST_CASE("regularised: the convex pre-filter does not change the verdicts",
          "[fracture][regularised]") {
  const mc mohr;
  const iksph::rankine<double> rank;
  std::size_t total = 0, compared = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    ps_type ps = block(40);
    smooth_field(ps, seed, 30e6);
    for (std::size_t i = 0; i < ps.n_real; i += 53) ps.state[i] = 2;  // some water
    for (const double lc : {1.5 * dx, 3 * dx, 7 * dx}) {
      iksph::regularised<mc> on(mohr, lc), off(mohr, lc, iksph::regularised_filter::off);
      const auto a = verdicts(on, ps), b = verdicts(off, ps);
      CHECK(a == b);
      iksph::regularised<iksph::rankine<double>> ron(rank, lc),
          roff(rank, lc, iksph::regularised_filter::off);
      CHECK(verdicts(ron, ps) == verdicts(roff, ps));
      total += count_failed(b);
      compared += ps.n_real;
    }
  }
  std::printf("pre-filter: %zu failures among %zu verdicts, identical with and without\n", total,
              compared);
  CHECK(total > 100);
}

TEST_CASE("regularised: a bad l_c throws naming the field and its range",
          "[fracture][regularised]") {
  for (const double bad :
       {-0.01, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      iksph::regularised<mc> f(mc{}, bad);
      FAIL("no throw for " << bad);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      CHECK(what.find("'length'") != std::string::npos);
      CHECK(what.find(">= 0 m") != std::string::npos);
    }
  }
  CHECK_NOTHROW(iksph::regularised<mc>(mc{}, 0.0));
}

TEST_CASE("regularised: 3D, a hot particle in a calm block fails only locally",
          "[fracture][regularised]") {
  auto b = iksph::scene::make_block<3>({{0.0, 0.0, 0.0}, {8 * dx, 8 * dx, 8 * dx}}, dx, 2600.0);
  auto& ps = b.particles;
  const std::size_t hot = (4 * 8 + 4) * 8 + 4;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    ps.p[i] = -10e6 / 3;  // sigma = diag(10, 0, 0) MPa
    ps.tau[i] = iksph::tensor_t<double, 3>::Zero();
    ps.tau[i](0, 0) = 10e6 * 2 / 3;
    ps.tau[i](1, 1) = ps.tau[i](2, 2) = -10e6 / 3;
  }
  ps.tau[hot](0, 0) += 30e6;  // s1 = 40 MPa
  const iksph::rankine<double> inner;
  iksph::regularised<iksph::rankine<double>> loc0(inner, 0.0), reg(inner, 3 * dx);
  const iksph::neighbour_list nl;
  const iksph::criterion_view<3, double> v{ps, nl, 2.6 * dx, dx};
  loc0.prepare(v);
  reg.prepare(v);
  std::size_t nl0 = 0, nr = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    nl0 += loc0.evaluate_particle(v, i) != iksph::failure_mode::none;
    nr += reg.evaluate_particle(v, i) != iksph::failure_mode::none;
  }
  const auto s = reg.averaged_principal(ps, hot);
  std::printf("3D hot particle: local %zu failed, l_c = 3 dx %zu; averaged s1 %.3f MPa\n", nl0, nr,
              s[0] / 1e6);
  CHECK(nl0 == 1);
  CHECK(nr == 0);
  CHECK(s[0] > 10e6);
  CHECK(s[0] < 12e6);
}
