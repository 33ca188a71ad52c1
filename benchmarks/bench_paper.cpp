// ctest-filter: /100/
// One step of the paper's HF-NF model (examples/cases/hfnf_case.hpp) at 100 x 100 and at the
// paper's 300 x 300: the full 2P-IKSPH configuration (presets::two_phase_iksph<2>: Mie-Grueneisen,
// Monaghan viscosity, Mohr-Coulomb, paper pair rule, water loading, stress layer) against an
// elastic-only configuration on the same particles, with 1 and 2 OpenMP threads, and the peak
// resident memory per particle. How to run: benchmarks/README.md (or scripts/bench.sh).
#include <cstddef>
#include <cstdio>

#include <benchmark/benchmark.h>

#include "bench_common.hpp"

namespace {

/// RSS at static initialisation: the executable and its libraries, before any model exists.
const double start_rss = bench::peak_rss_bytes();

template <class Config>
void bm_paper(benchmark::State& state, int cells, int threads) {
  bench::set_threads(threads);
  auto s = bench::paper_model<Config>(cells);
  s.step();
  for (auto _ : state) benchmark::DoNotOptimize(s.step());
  const double peak = bench::peak_rss_bytes();
  const double n = static_cast<double>(s.particles().n_real);
  bench::step_counters(state, s.particles().n_real, s.neighbours().pair_count());
  // Whole-process peak / N: meaningful when this benchmark runs alone in its process
  // (scripts/bench.sh runs BM_paper/full/300/threads:1 by itself for it).
  state.counters["peak_rss_bytes_per_particle"] = peak / n;
  // The same less the RSS at static initialisation (executable and libraries): the model's share.
  state.counters["rss_above_start_bytes_per_particle"] = (peak - start_rss) / n;
  state.counters["boundary_particles"] = static_cast<double>(s.particles().boundary_count());
  state.counters["events"] = static_cast<double>(s.events().size());
  char label[128];
  std::snprintf(label, sizeof label, "HF-NF %dx%d N=%zu (+%zu boundary) nbr/p=%.1f threads=%d",
                cells, cells, s.particles().n_real, s.particles().boundary_count(),
                static_cast<double>(s.neighbours().pair_count()) / n, bench::thread_count());
  state.SetLabel(label);
}

[[maybe_unused]] const bool registered = [] {
  for (const int cells : {100, 300})
    for (const int threads : {1, 2}) {
      char name[64];
      std::snprintf(name, sizeof name, "BM_paper/full/%d/threads:%d", cells, threads);
      benchmark::RegisterBenchmark(name, bm_paper<bench::full_2p>, cells, threads)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
      // presets::hydrofrac and its pump (issue #17: the flow's cost, at most 1.3x the paper's).
      std::snprintf(name, sizeof name, "BM_paper/hydrofrac/%d/threads:%d", cells, threads);
      benchmark::RegisterBenchmark(name, bm_paper<bench::hydrofrac_2p>, cells, threads)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
      std::snprintf(name, sizeof name, "BM_paper/pumped/%d/threads:%d", cells, threads);
      benchmark::RegisterBenchmark(name, bm_paper<bench::pumped_2p>, cells, threads)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
      std::snprintf(name, sizeof name, "BM_paper/flow/%d/threads:%d", cells, threads);
      benchmark::RegisterBenchmark(name, bm_paper<bench::flowing_2p>, cells, threads)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
      std::snprintf(name, sizeof name, "BM_paper/elastic/%d/threads:%d", cells, threads);
      benchmark::RegisterBenchmark(name, bm_paper<bench::elastic_confined>, cells, threads)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  return true;
}();

}  // namespace
