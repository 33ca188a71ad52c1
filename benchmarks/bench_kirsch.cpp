// ctest-filter: BM_kirsch/cubic/h1.3/a4/correction_off/
// Run time against error: the Kirsch hole (examples/cases/kirsch_case.hpp, dynamic relaxation to
// a settled state) for kernel {cubic spline, Wendland C2} x h/dx {1.3, 1.5} x a/dx {4, 8} x
// gradient correction {off, randles_libersky}. One iteration is one whole run; the counters
// carry the configuration, the error (relative L2 of s_rr, s_tt over a + 2dx <= r <= 4a, and on
// the fixed annulus 1.5a..4a), the steps and the run time. benchmarks/pareto.py turns the JSON
// output into a CSV and a Pareto chart. The smoke test runs the cheapest configuration only.
#include <cmath>
#include <cstdio>

#include <benchmark/benchmark.h>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/kernel/wendland_c2.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "../examples/cases/kirsch_case.hpp"
#include "bench_sweep.hpp"

namespace {

template <class Kernel, class Correction>
struct kirsch_config : iksph::presets::elastic_solid<2> {
  using kernel = Kernel;
  using correction = Correction;
  using boundary = iksph::stress_layer<2>;
};

template <class Config>
void bm_kirsch(benchmark::State& state, int kernel_id, double h_over_dx, int a_over_dx,
               bool corrected) {
  iksph::cases::kirsch_parameters prm;
  prm.h_over_dx = h_over_dx;
  prm.cells_per_radius = a_over_dx;
  prm.max_steps = 12000;  // settled runs need fewer; an unstable one is cut off (settled = 0)
  iksph::cases::kirsch_result r;
  for (auto _ : state) r = iksph::cases::run_kirsch<Config>(prm);
  state.counters["kernel_id"] = kernel_id;  // 0 cubic spline, 1 Wendland C2
  state.counters["h_over_dx"] = h_over_dx;
  state.counters["a_over_dx"] = a_over_dx;
  state.counters["correction"] = corrected;
  state.counters["error_l2"] = std::isfinite(r.error_l2) ? r.error_l2 : 1e9;
  state.counters["error_fixed"] = std::isfinite(r.error_fixed) ? r.error_fixed : 1e9;
  state.counters["run_seconds"] = r.seconds;
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["particles"] = static_cast<double>(r.particles);
  state.counters["settled"] = r.steps < prm.max_steps;
}

template <class Kernel, class Correction>
struct kirsch_case {
  static void run(benchmark::State& state, int kernel_id, double h_over_dx, int a_over_dx,
                  bool corrected) {
    bm_kirsch<kirsch_config<Kernel, Correction>>(state, kernel_id, h_over_dx, a_over_dx, corrected);
  }
};

[[maybe_unused]] const bool registered =
    (bench::register_accuracy_sweep<kirsch_case>("BM_kirsch", {4, 8}), true);

}  // namespace
