// Shared pieces of the benchmarks (not bench_step.cpp, which keeps its own): the paper's rock,
// the counters, the thread count, peak RSS, and the paper's HF-NF model at any resolution.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <random>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#if defined(_OPENMP)
#include <omp.h>
#endif

#include "iksph/base/material.hpp"
#include "iksph/base/neighbour_list.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/loading/cubic_law_loading.hpp"
#include "iksph/loading/volume_control.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/presets/hydrofrac.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/scene/contact_planes.hpp"
#include "iksph/scene/hfnf_model.hpp"

namespace bench {

/// The paper's rock (E = 17 GPa, nu = 0.14, rho0 = 2600 kg/m^3).
inline const iksph::elastic_material<double> rock =
    iksph::elastic_material<double>::from_young(17e9, 0.14, 2600.0);

inline int thread_count() {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// Sets the OpenMP thread count of the following parallel regions (no-op without OpenMP).
inline void set_threads(int n) {
#if defined(_OPENMP)
  omp_set_num_threads(n);
#else
  (void)n;
#endif
}

/// Peak resident set size of this process so far, bytes (getrusage; Linux reports KiB).
inline double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

/// Counters of a step benchmark: ns_per_particle_step (JSON value in ns; the console prints the
/// inverted rate with an "s" suffix), pairs_per_second (list entries x steps per second),
/// items_per_second (particle-steps per second).
inline void step_counters(benchmark::State& state, std::size_t particles, std::size_t pairs) {
  const double n = static_cast<double>(particles);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(particles));
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pairs_per_second"] =
      benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["particles"] = n;
  state.counters["threads"] = thread_count();
}

/// The stepper's configuration of the paper's method (presets::two_phase_iksph<2>).
using full_2p = iksph::presets::two_phase_iksph<2>;

/// presets::hydrofrac<2> (moving ghosts, Coulomb contact; the paper's schedule), and the same with
/// the pump: instant flow (volume_controlled_loading) and cubic-law flow (cubic_law_loading).
using hydrofrac_2p = iksph::presets::hydrofrac<2>;
struct pumped_2p : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::volume_controlled_loading<double>;
};
struct flowing_2p : iksph::presets::hydrofrac<2> {
  using fluid_loading = iksph::cubic_law_loading<double>;
};

/// Elastic only on the same particles and confining layer: no fracture, no water, no viscosity,
/// linear EOS (presets::elastic_solid<2> with a stress layer).
struct elastic_confined : iksph::presets::elastic_solid<2> {
  using boundary = iksph::stress_layer<2>;
};

/// The paper's HF-NF model (examples/cases/hfnf_case.hpp: 1 m x 1 m plate, 10/10 MPa confining
/// stress held by a stress layer, a well of radius 2 cm with two hydraulic fractures to 12 cm
/// and two natural fractures at 50 degrees, marked by the domain search), `cells` particles per
/// side, the in-situ stress set initially. For `full_2p` the well is water filled at 20 MPa
/// from the first step (no balance, rate 0: the water load acts but nothing fractures, so the
/// timing is steady); for `elastic_confined` every particle is intact.
template <class Config>
iksph::stepper<Config> paper_model(int cells) {
  using st = iksph::stepper<Config>;
  const double dx = 1.0 / cells, h = 1.3 * dx;
  const auto kernel = typename Config::kernel(h);
  const auto eos = [&] {
    if constexpr (std::is_same_v<typename Config::eos, iksph::mie_grueneisen<double>>)
      return typename Config::eos({rock.density, rock.bulk_modulus()});
    else
      return typename Config::eos(rock.bulk_modulus(), rock.density);
  }();
  iksph::scene::hfnf_model<> m;  // the paper's plate, 10/10 MPa, d = 0.6 dx, in-situ stress
  m.dx = dx;
  m.density = rock.density;
  m.network = iksph::scene::paper_fracture_network<double>();
  m.support = kernel.support();
  m.poisson = rock.poisson;
  auto model = iksph::scene::build_hfnf(m, eos);
  typename st::policies pol{kernel, eos, typename Config::stress_model(rock.shear_modulus()),
                            typename Config::integrator(0.3)};
  pol.boundary = model.boundary;
  const double pi = 3.14159265358979323846;
  if constexpr (requires { pol.fluid_loading.schedule; }) {
    pol.fracture = typename Config::fracture(25e6, 45 * pi / 180, 25.5e6);
    pol.fluid_loading.schedule.balance_steps = 0;
    pol.fluid_loading.schedule.rate = 0;
    pol.fluid_loading.schedule.initial_pressure = 20e6;
  } else if constexpr (requires { pol.fluid_loading.injection_rate; }) {
    // A pump (volume control, instant or cubic-law flow) with contact: the network is measured
    // (and the flow solved) every step; Q = 0, so the pressure stays 0 and the timing steady.
    pol.fracture = typename Config::fracture(25e6, 45 * pi / 180, 25.5e6);
    pol.fluid_loading.balance_steps = 0;
    pol.fluid_loading.injection_rate = 0;
  } else {
    std::fill(model.particles.state.begin(), model.particles.state.end(), std::uint8_t(0));
  }
  if constexpr (iksph::contact_t<Config>::enabled)  // the NFs as open slots (friction 0.6)
    iksph::scene::assign_contact_planes(pol.contact, model,
                                        {iksph::scene::natural_fracture_properties<double>{}});
  return st(std::move(model.particles), pol);
}

/// A `cells`^Dim lattice block of the rock, dx = 1 cm, with a random velocity field (each
/// component uniform in [-0.1, 0.1] m/s, fixed seed): the case of bench_step.cpp.
template <int Dim>
iksph::particle_set<Dim> rock_block(std::int64_t cells, double dx = 0.01) {
  iksph::scene::box<Dim> domain;
  domain.lo.setZero();
  domain.hi.setConstant(static_cast<double>(cells) * dx);
  auto block = iksph::scene::make_block<Dim>(domain, dx, rock.density);
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (auto& v : block.particles.v)
    for (int d = 0; d < Dim; ++d) v[d] = u(gen);
  return std::move(block.particles);
}

/// Policies of an unconfined elastic_solid-like Config on the rock at smoothing length h.
template <class Config>
typename iksph::stepper<Config>::policies rock_policies(double h) {
  return {typename Config::kernel(h), typename Config::eos(rock.bulk_modulus(), rock.density),
          typename Config::stress_model(rock.shear_modulus())};
}

}  // namespace bench
