// ctest-filter: BM_crack/wendland_c2/h1.3/a5/correction_off/
// Run time against error: the pressurised crack (examples/cases/crack_case.hpp, water particles
// at 1 MPa in a crack of half-length a, dynamic relaxation to a settled state) with the opening
// rule of tests/validation/test_crack.cpp (moving ghosts with shielding,
// extrapolated_pair_rule<double, true>, CFL 0.2) for kernel {cubic spline, Wendland C2} x h/dx
// {1.3, 1.5} x a/dx {5, 10} x gradient correction {off, randles_libersky}. One iteration is one
// whole run; the counters carry the configuration, the errors (opening against Sneddon's w(x)
// over |x| < 0.8a, the main metric; relative L2 of the maximum principal stress s1 against
// Westergaard, on the case's region and on its fixed region), the steps and the run time (wall
// and CPU). benchmarks/pareto.py turns the JSON output into a CSV and a Pareto chart. The smoke
// test runs the cheapest configuration only (Wendland C2, h 1.3 dx, a/dx 5: about 2 s).
// With -march=native on an AVX-512 machine, GCC 12 flags its own avx512fintrin.h (the
// intentionally undefined `__m256d __Y = __Y` of _mm512_extractf64x4_pd, inlined into Eigen's
// SelfAdjointEigenSolver of the moving-ghost rule's bounded inverse) as -Wmaybe-uninitialized:
// a false positive of GCC 12 (https://gcc.gnu.org/bugzilla/show_bug.cgi?id=105593).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <string>

#include <benchmark/benchmark.h>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/kernel/wendland_c2.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "../examples/cases/crack_case.hpp"
#include "bench_sweep.hpp"

namespace {

template <class Kernel, class Correction>
struct crack_config : iksph::presets::elastic_solid<2> {
  using kernel = Kernel;
  using correction = Correction;
  using boundary = iksph::stress_layer<2>;
  using fluid_loading = iksph::two_phase_loading<>;
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;  // moving ghosts + shielding
};

double finite_or_big(double v) { return std::isfinite(v) ? v : 1e9; }

template <class Config>
void bm_crack(benchmark::State& state, int kernel_id, double h_over_dx, int a_over_dx,
              bool corrected) {
  iksph::cases::crack_parameters prm;
  prm.h_over_dx = h_over_dx;
  prm.cells_per_half_length = a_over_dx;
  prm.cfl = 0.2;          // as every moving-ghost run (test_crack.cpp)
  prm.max_steps = 20000;  // settled runs need fewer; an unsettled one is cut off (settled = 0)
  iksph::cases::crack_result r;
  bool diverged = false;
  std::clock_t cpu0 = 0, cpu1 = 0;
  for (auto _ : state) {
    cpu0 = std::clock();
    try {
      r = iksph::cases::run_crack<Config>(prm);
    } catch (const std::exception& e) {  // relax_until_settled: a stress that is not finite
      diverged = true;
      state.SetLabel(std::string("diverged: ") + e.what());
    }
    cpu1 = std::clock();
  }
  state.counters["kernel_id"] = kernel_id;  // 0 cubic spline, 1 Wendland C2
  state.counters["h_over_dx"] = h_over_dx;
  state.counters["a_over_dx"] = a_over_dx;
  state.counters["correction"] = corrected;
  state.counters["error_opening"] = diverged ? 1e9 : finite_or_big(r.error_opening);
  state.counters["error_opening_rows"] = diverged ? 1e9 : finite_or_big(r.error_opening_rows);
  state.counters["error_s1"] = diverged ? 1e9 : finite_or_big(r.error_s1);
  state.counters["error_s1_fixed"] = diverged ? 1e9 : finite_or_big(r.error_s1_fixed);
  state.counters["opening_ratio_centre"] = r.opening_ratio_centre;
  state.counters["run_seconds"] = r.seconds;  // the case's own timer (wall clock, stepping)
  // Process CPU time of the whole run (set-up and metrics included): on a shared machine the
  // wall clock also counts the time other processes held the CPU.
  state.counters["cpu_seconds"] = static_cast<double>(cpu1 - cpu0) / CLOCKS_PER_SEC;
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["particles"] = static_cast<double>(r.particles);
  state.counters["failures"] = static_cast<double>(r.failures);
  state.counters["settled"] = !diverged && r.settled;
}

template <class Kernel, class Correction>
struct crack_case {
  static void run(benchmark::State& state, int kernel_id, double h_over_dx, int a_over_dx,
                  bool corrected) {
    bm_crack<crack_config<Kernel, Correction>>(state, kernel_id, h_over_dx, a_over_dx, corrected);
  }
};

[[maybe_unused]] const bool registered =
    (bench::register_accuracy_sweep<crack_case>("BM_crack", {5, 10}), true);

}  // namespace
