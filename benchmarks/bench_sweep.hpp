// The accuracy sweep that bench_crack.cpp and bench_kirsch.cpp share: every
// {cubic spline, Wendland C2} x {no correction, Randles-Libersky} configuration at h/dx 1.3 and
// 1.5 and two resolutions a/dx, one iteration each (a run is a whole validation case).
#pragma once

#include <array>
#include <cstdio>

#include <benchmark/benchmark.h>

#include "iksph/correction/randles_libersky.hpp"
#include "iksph/kernel/cubic_spline.hpp"
#include "iksph/kernel/wendland_c2.hpp"

namespace bench {

/// Registers `<prefix>/<kernel>/h<h/dx>/a<a/dx>/correction_<off|on>` for the four
/// configurations. `Case<Kernel, Correction>::run(state, kernel_id, h_over_dx, a_over_dx,
/// corrected)` is the benchmark function (kernel_id: 0 cubic spline, 1 Wendland C2).
template <template <class, class> class Case>
void register_accuracy_sweep(const char* prefix, std::array<int, 2> a_over_dx) {
  const auto add = [&]<class Kernel, class Correction>(const char* kernel, int kernel_id,
                                                       const char* corr, bool corrected) {
    for (const double hdx : {1.3, 1.5})
      for (const int adx : a_over_dx) {
        char name[128];
        std::snprintf(name, sizeof name, "%s/%s/h%.1f/a%d/correction_%s", prefix, kernel, hdx, adx,
                      corr);
        benchmark::RegisterBenchmark(name, &Case<Kernel, Correction>::run, kernel_id, hdx, adx,
                                     corrected)
            ->Iterations(1)
            ->UseRealTime()
            ->Unit(benchmark::kSecond);
      }
  };
  using cubic = iksph::cubic_spline<2>;
  using wendland = iksph::wendland_c2<2>;
  using off = iksph::no_correction<2>;
  using on = iksph::randles_libersky<2>;
  add.template operator()<cubic, off>("cubic", 0, "off", false);
  add.template operator()<cubic, on>("cubic", 0, "on", true);
  add.template operator()<wendland, off>("wendland_c2", 1, "off", false);
  add.template operator()<wendland, on>("wendland_c2", 1, "on", true);
}

}  // namespace bench
