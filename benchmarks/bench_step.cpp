// ctest-filter: /1e4(/|$)
// Speed of one stepper step (2D, 3D; all optional physics off or on), of a hand-written raw loop
// of the same elastic physics, and of the cell-list search. How to run: benchmarks/README.md.
// GCC 12 at -O3 flags Eigen's 3x3 JacobiSVD inside randles_libersky<3>::correction_matrix as
// -Wmaybe-uninitialized: Eigen returns early, singular values unset, for a non-finite matrix,
// and randles_libersky rules that case out with m.allFinite() first. A false positive that
// -Werror (the ci preset) would turn into an error.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#if defined(_OPENMP)
#include <omp.h>
#endif

#include "iksph/base/material.hpp"
#include "iksph/base/openmp.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/eos/mie_grueneisen.hpp"
#include "iksph/hourglass/ganzenmueller.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/search/cell_list.hpp"
#include "iksph/stabilisation/gray_monaghan_swift.hpp"
#include "iksph/viscosity/monaghan.hpp"

#include "bench_common.hpp"

namespace {

// ---- The case: the paper's rock on a square (cubic) lattice ------------------------------------

const iksph::elastic_material<double> rock =
    iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);
constexpr double lattice_dx = 0.01;    // m
constexpr double h_over_dx = 1.3;      // h = 1.3 dx
constexpr double velocity_amp = 0.1;   // m/s, each component uniform in [-amp, amp]
constexpr std::uint64_t seed = 12345;  // fixed: every run steps the same state

/// All optional physics off.
template <int Dim>
using elastic_off = iksph::presets::elastic_solid<Dim>;

/// Everything the core offers today: viscosity, artificial stress, gradient correction,
/// hourglass control and the Mie-Grueneisen EOS (so the energy equation is on).
template <int Dim>
struct elastic_full : iksph::presets::elastic_solid<Dim> {
  using eos = iksph::mie_grueneisen<double>;
  using viscosity = iksph::monaghan_viscosity<double>;
  using artificial_stress = iksph::gray_monaghan_swift<Dim>;
  using correction = iksph::randles_libersky<Dim>;
  using hourglass = iksph::ganzenmueller_hourglass<double>;
};

template <class Config>
typename iksph::stepper<Config>::policies policies_of(double h) {
  typename iksph::stepper<Config>::policies pol{
      .kernel = typename Config::kernel(h),
      .eos =
          [] {
            if constexpr (Config::eos::uses_energy)
              // Hugoniot coefficients of the order of a rock's (as in tests/unit/test_eos.cpp).
              return iksph::mie_grueneisen<double>({.rho0 = rock.density,
                                                    .a0 = rock.bulk_modulus(),
                                                    .b0 = 1.7e10,
                                                    .c0 = 9.0e9,
                                                    .gamma = 1.5});
            else
              return typename Config::eos(rock.bulk_modulus(), rock.density);
          }(),
      .stress = typename Config::stress_model(rock.shear_modulus()),
  };
  return pol;  // the other slots keep their documented defaults
}

/// A `cells`^Dim lattice block of the rock with a random velocity field (fixed seed).
template <int Dim>
iksph::particle_set<Dim> rock_block(std::int64_t cells) {
  iksph::scene::box<Dim> domain;
  domain.lo.setZero();
  domain.hi.setConstant(static_cast<double>(cells) * lattice_dx);
  auto block = iksph::scene::make_block<Dim>(domain, lattice_dx, rock.density);
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-velocity_amp, velocity_amp);
  for (auto& v : block.particles.v)
    for (int d = 0; d < Dim; ++d) v[d] = u(gen);
  return std::move(block.particles);
}

using bench::thread_count;

/// Mean number of list entries per particle whose distance is inside `support` (the pairs
/// that interact; the list also holds the skin).
template <class Vector>
double interacting_per_particle(std::span<const Vector> x, const iksph::neighbour_list& nl,
                                double support) {
  std::size_t in = 0;
  for (std::size_t i = 0; i < nl.size(); ++i)
    for (const iksph::index_type j : nl(static_cast<iksph::index_type>(i)))
      in += (x[i] - x[j]).squaredNorm() < support * support;
  return static_cast<double>(in) / static_cast<double>(nl.size());
}

/// The counters and the label shared by the step benchmarks.
void report(benchmark::State& state, int dim, std::size_t particles, std::size_t pairs,
            double in_support) {
  const double n = static_cast<double>(particles);
  bench::step_counters(state, particles, pairs);
  char label[160];
  std::snprintf(label, sizeof label, "%dD N=%zu h/dx=%.1f nbr/p=%.1f (%.1f in 2h) threads=%d", dim,
                particles, h_over_dx, static_cast<double>(pairs) / n, in_support, thread_count());
  state.SetLabel(label);
}

template <class Stepper>
bool state_is_finite(const Stepper& s) {
  const auto& ps = s.particles();
  for (std::size_t i = 0; i < ps.n_real; ++i)
    if (!ps.x[i].allFinite() || !ps.v[i].allFinite() || !ps.tau[i].allFinite() ||
        !std::isfinite(ps.p[i]))
      return false;
  return true;
}

// ---- 1, 2: one full stepper step
// -----------------------------------------------------------------

template <class Config>
void bm_step(benchmark::State& state, std::int64_t cells) {
  constexpr int dim = Config::dimension;
  const double h = h_over_dx * lattice_dx;
  iksph::stepper<Config> s(rock_block<dim>(cells), policies_of<Config>(h));
  s.step();  // a non-zero stress field before timing
  for (auto _ : state) benchmark::DoNotOptimize(s.step());
  if (!state_is_finite(s)) {
    state.SkipWithError("the state became non-finite");
    return;
  }
  const auto& x = s.particles().x;
  report(state, dim, s.particles().n_real, s.neighbours().pair_count(),
         interacting_per_particle<typename iksph::stepper<Config>::vector_type>(
             x, s.neighbours(), s.policy().kernel.support()));
}

// ---- 3: the raw loop of elastic_off in 2D ------------------------------------------------------

/// elastic_off<2> written by hand: plain arrays of doubles, symmetric stress stored as three
/// components (+ zz), a CSR list built once (rebuilt on the same skin rule as the stepper),
/// the same kick-drift-kick step, CFL time step, cubic spline, Jaumann rate and linear EOS.
struct raw_elastic_2d {
  std::size_t n = 0;
  std::vector<double> x, y, vx, vy, ax, ay, m, rho, vol, p, txx, txy, tyy, tzz;
  std::vector<double> sxx, sxy, syy;       // sigma / rho^2
  std::vector<double> lxx, lxy, lyx, lyy;  // velocity gradient
  std::vector<double> xb, yb;              // positions at the last list build
  iksph::cell_list<2> search;
  iksph::neighbour_list nl;
  double h, inv_h, support2, grad_c, k, k_over_rho0, g, c, cfl = 0.25, radius, skin_half2;
  std::size_t rebuilds = 0;

  explicit raw_elastic_2d(const iksph::particle_set<2>& ps)
      : n(ps.n_real),
        h(h_over_dx * lattice_dx),
        inv_h(1 / h),
        support2(4 * h * h),
        grad_c(10 / (7 * std::numbers::pi * h * h) / (h * h)),
        k(rock.bulk_modulus()),
        k_over_rho0(rock.bulk_modulus() / rock.density),
        g(rock.shear_modulus()),
        c(rock.p_wave_speed()),
        radius(2.3 * h),
        skin_half2(0.3 * h * 0.3 * h / 4) {
    for (auto* a : {&x,   &y,   &vx,  &vy,  &ax,  &ay,  &m,   &rho, &vol, &p,  &txx, &txy,
                    &tyy, &tzz, &sxx, &sxy, &syy, &lxx, &lxy, &lyx, &lyy, &xb, &yb})
      a->assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = ps.x[i][0];
      y[i] = ps.x[i][1];
      vx[i] = ps.v[i][0];
      vy[i] = ps.v[i][1];
      m[i] = ps.mass[i];
      rho[i] = ps.rho[i];
      vol[i] = m[i] / rho[i];
    }
    rebuild();
    forces();
  }

  void rebuild() {
    std::vector<iksph::vector_t<double, 2>> pos(n);
    for (std::size_t i = 0; i < n; ++i) pos[i] = {x[i], y[i]};
    search.build(std::span<const iksph::vector_t<double, 2>>(pos), n, radius, nl);
    xb = x;
    yb = y;
    ++rebuilds;
  }

  /// (1/r) dW/dr of the cubic spline (iksph/kernel/cubic_spline.hpp), r < 2h, rounded to float
  /// as the stepper's kernel-gradient cache stores it (core/pair_sweeps.hpp): the same numbers.
  [[nodiscard]] double gw_over_r(double r) const {
    const double q = r * inv_h;
    if (q < 1) return static_cast<float>(grad_c * (-3 + 2.25 * q));
    const double t = 2 - q;
    return static_cast<float>(grad_c * -0.75 * t * t / q);
  }

  void forces() {
    const auto ni = static_cast<std::ptrdiff_t>(n);
    const iksph::index_type* off = nl.offsets.data();
    const iksph::index_type* idx = nl.indices.data();
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < ni; ++i) {
      const double xi = x[i], yi = y[i], si_xx = sxx[i], si_xy = sxy[i], si_yy = syy[i];
      double axi = 0, ayi = 0;
      for (iksph::index_type q = off[i]; q < off[i + 1]; ++q) {
        const std::size_t j = idx[q];
        const double dx = xi - x[j], dy = yi - y[j], r2 = dx * dx + dy * dy;
        if (r2 >= support2) continue;
        const double f = m[j] * gw_over_r(std::sqrt(r2));
        const double gx = f * dx, gy = f * dy;
        const double txx_ = si_xx + sxx[j], txy_ = si_xy + sxy[j], tyy_ = si_yy + syy[j];
        axi += txx_ * gx + txy_ * gy;
        ayi += txy_ * gx + tyy_ * gy;
      }
      ax[i] = axi;
      ay[i] = ayi;
    }
  }

  double step() {
    double v2 = 0, a2 = 0;
    const auto ni = static_cast<std::ptrdiff_t>(n);
    IKSPH_OMP(parallel for schedule(static) reduction(max : v2, a2))
    for (std::ptrdiff_t i = 0; i < ni; ++i) {
      v2 = std::max(v2, vx[i] * vx[i] + vy[i] * vy[i]);
      a2 = std::max(a2, ax[i] * ax[i] + ay[i] * ay[i]);
    }
    double dt = cfl * h / (c + std::sqrt(v2));
    if (a2 > 0) dt = std::min(dt, cfl * std::sqrt(h / std::sqrt(a2)));
    const double half = dt / 2;

    // kick, drift, largest displacement since the last build
    double d2 = 0;
    IKSPH_OMP(parallel for schedule(static) reduction(max : d2))
    for (std::ptrdiff_t i = 0; i < ni; ++i) {
      vx[i] += half * ax[i];
      vy[i] += half * ay[i];
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      const double ex = x[i] - xb[i], ey = y[i] - yb[i];
      d2 = std::max(d2, ex * ex + ey * ey);
    }
    if (d2 > skin_half2) rebuild();

    // velocity gradient L = sum_j V_j (v_j - v_i) (x) grad W
    const iksph::index_type* off = nl.offsets.data();
    const iksph::index_type* idx = nl.indices.data();
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < ni; ++i) {
      const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i];
      double a_xx = 0, a_xy = 0, a_yx = 0, a_yy = 0;
      for (iksph::index_type q = off[i]; q < off[i + 1]; ++q) {
        const std::size_t j = idx[q];
        const double dx = xi - x[j], dy = yi - y[j], r2 = dx * dx + dy * dy;
        if (r2 >= support2) continue;
        const double f = vol[j] * gw_over_r(std::sqrt(r2));
        const double gx = f * dx, gy = f * dy, dvx = vx[j] - vxi, dvy = vy[j] - vyi;
        a_xx += dvx * gx;
        a_xy += dvx * gy;
        a_yx += dvy * gx;
        a_yy += dvy * gy;
      }
      lxx[i] = a_xx;
      lxy[i] = a_xy;
      lyx[i] = a_yx;
      lyy[i] = a_yy;
    }

    // continuity, Jaumann stress rate, linear EOS, then V and sigma / rho^2
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < ni; ++i) {
      const double div = lxx[i] + lyy[i], third = div / 3;
      const double dxy = 0.5 * (lxy[i] + lyx[i]), wxy = 0.5 * (lxy[i] - lyx[i]);
      const double t_xx = txx[i], t_xy = txy[i], t_yy = tyy[i];
      txx[i] = t_xx + dt * (2 * g * (lxx[i] - third) + 2 * wxy * t_xy);
      txy[i] = t_xy + dt * (2 * g * dxy + wxy * (t_yy - t_xx));
      tyy[i] = t_yy + dt * (2 * g * (lyy[i] - third) - 2 * wxy * t_xy);
      tzz[i] += dt * (-2 * g * third);
      const double r = rho[i] * (1 - dt * div);
      rho[i] = r;
      p[i] = k_over_rho0 * r - k;
      vol[i] = m[i] / r;
      const double inv_r2 = 1 / (r * r);
      sxx[i] = (txx[i] - p[i]) * inv_r2;
      sxy[i] = txy[i] * inv_r2;
      syy[i] = (tyy[i] - p[i]) * inv_r2;
    }

    forces();
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t i = 0; i < ni; ++i) {
      vx[i] += half * ax[i];
      vy[i] += half * ay[i];
    }
    return dt;
  }
};

/// Largest |v_raw - v_stepper| / amp and |x_raw - x_stepper| / dx after `steps` steps of both.
std::pair<double, double> raw_vs_stepper(const iksph::particle_set<2>& ps, int steps) {
  raw_elastic_2d raw(ps);
  iksph::stepper<elastic_off<2>> s(ps, policies_of<elastic_off<2>>(h_over_dx * lattice_dx));
  for (int k = 0; k < steps; ++k) {
    raw.step();
    s.step();
  }
  double ev = 0, ex = 0;
  for (std::size_t i = 0; i < raw.n; ++i) {
    const auto& xs = s.particles().x[i];
    const auto& vs = s.particles().v[i];
    ev = std::max({ev, std::abs(raw.vx[i] - vs[0]), std::abs(raw.vy[i] - vs[1])});
    ex = std::max({ex, std::abs(raw.x[i] - xs[0]), std::abs(raw.y[i] - xs[1])});
  }
  return {ev / velocity_amp, ex / lattice_dx};
}

void bm_raw_elastic_2d(benchmark::State& state, std::int64_t cells) {
  const iksph::particle_set<2> ps = rock_block<2>(cells);
  if (cells <= 316) {  // the same physics as elastic_off: checked here, outside the timing
    const auto [ev, ex] = raw_vs_stepper(ps, 5);
    state.counters["check_dv_over_amp"] = ev;
    state.counters["check_dx_over_dx"] = ex;
    if (!(ev < 1e-9 && ex < 1e-12)) {
      state.SkipWithError("the raw loop and the elastic_off stepper disagree");
      return;
    }
  }
  raw_elastic_2d raw(ps);
  raw.step();
  for (auto _ : state) benchmark::DoNotOptimize(raw.step());
  std::vector<iksph::vector_t<double, 2>> x(raw.n);
  for (std::size_t i = 0; i < raw.n; ++i) x[i] = {raw.x[i], raw.y[i]};
  report(state, 2, raw.n, raw.nl.pair_count(),
         interacting_per_particle<iksph::vector_t<double, 2>>(x, raw.nl, 2 * raw.h));
  state.counters["rebuilds"] = static_cast<double>(raw.rebuilds - 1);
}

// ---- 4: the cell-list search, and how often the stepper needs it -------------------------------

void bm_neighbour_build(benchmark::State& state, std::int64_t cells) {
  const double h = h_over_dx * lattice_dx;
  const iksph::particle_set<2> ps = rock_block<2>(cells);
  const double radius = 2 * h + 0.3 * h;  // support + the stepper's default skin
  iksph::cell_list<2> search;
  iksph::neighbour_list nl;
  const std::span<const iksph::vector_t<double, 2>> x(ps.x);
  search.build(x, ps.n_real, radius, nl);  // buffers at capacity, as in a stepper's rebuild
  for (auto _ : state) {
    search.build(x, ps.n_real, radius, nl);
    benchmark::DoNotOptimize(nl.indices.data());
    benchmark::ClobberMemory();
  }
  const double n = static_cast<double>(ps.n_real);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(ps.n_real));
  state.counters["ns_per_particle"] = benchmark::Counter(
      n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pairs_per_second"] = benchmark::Counter(
      static_cast<double>(nl.pair_count()), benchmark::Counter::kIsIterationInvariantRate);

  // Rebuilds of an elastic_off stepper in 100 steps (the constructor's build not counted), and
  // the steps one skin lasts at the current speed: half the skin / (max|v| dt).
  struct rebuild_stats {
    double rebuilds, steps_per_skin;
  };
  static std::map<std::int64_t, rebuild_stats> cache;  // the same for every call at one size
  if (!cache.contains(cells)) {
    iksph::stepper<elastic_off<2>> s(ps, policies_of<elastic_off<2>>(h));
    const std::size_t before = s.neighbour_rebuilds();
    s.run(100);
    double v2 = 0;
    for (const auto& v : s.particles().v) v2 = std::max(v2, v.squaredNorm());
    cache[cells] = {static_cast<double>(s.neighbour_rebuilds() - before),
                    0.15 * h / (std::sqrt(v2) * s.next_dt())};
  }
  state.counters["rebuilds_in_100_steps"] = cache[cells].rebuilds;
  state.counters["steps_per_skin"] = cache[cells].steps_per_skin;
  char label[96];
  std::snprintf(label, sizeof label, "2D N=%zu h/dx=%.1f radius=2.3h nbr/p=%.1f threads=%d",
                ps.n_real, h_over_dx, static_cast<double>(nl.pair_count()) / n, thread_count());
  state.SetLabel(label);
}

// ---- registration
// --------------------------------------------------------------------------------

struct size_case {
  const char* name;
  std::int64_t cells;  // per side
};
constexpr size_case sizes_2d[] = {{"1e4", 100}, {"1e5", 316}, {"1e6", 1000}};
constexpr size_case sizes_3d[] = {{"1e4", 22}, {"1e5", 46}};  // 1e4: only for the smoke test

template <class Fn>
void add(const std::string& name, Fn fn, std::int64_t cells) {
  benchmark::RegisterBenchmark(name.c_str(), fn, cells)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

[[maybe_unused]] const bool registered = [] {
  for (const auto& sz : sizes_2d) {
    add(std::string("BM_step_2d/elastic_off/") + sz.name, bm_step<elastic_off<2>>, sz.cells);
    add(std::string("BM_step_2d/elastic_full/") + sz.name, bm_step<elastic_full<2>>, sz.cells);
  }
  for (const auto& sz : sizes_3d) {
    add(std::string("BM_step_3d/elastic_off/") + sz.name, bm_step<elastic_off<3>>, sz.cells);
    add(std::string("BM_step_3d/elastic_full/") + sz.name, bm_step<elastic_full<3>>, sz.cells);
  }
  for (const auto& sz : sizes_2d)
    add(std::string("BM_raw_elastic_2d/") + sz.name, bm_raw_elastic_2d, sz.cells);
  for (const auto& sz : {sizes_2d[0], sizes_2d[1]})
    add(std::string("BM_neighbour_build/") + sz.name, bm_neighbour_build, sz.cells);
  return true;
}();

}  // namespace
