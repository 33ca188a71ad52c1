// ctest-filter: /1e4/
// Neighbour search: one cell-list build (2D, 1e4 to 1e6 particles; 3D 1e5), and its reuse
// across steps: one elastic_off step (presets::elastic_solid<2>, the case of bench_step.cpp)
// with the Verlet skin 0 (lists rebuilt every step), 0.1 h, 0.3 h (the default) and 0.6 h.
// How to run: benchmarks/README.md.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>

#include <benchmark/benchmark.h>

#include "iksph/search/cell_list.hpp"

#include "bench_common.hpp"

namespace {

constexpr double dx = 0.01, h = 1.3 * dx;

template <int Dim>
void bm_build(benchmark::State& state, std::int64_t cells) {
  const auto ps = bench::rock_block<Dim>(cells, dx);
  const double radius = 2.3 * h;  // support 2h + the default skin 0.3h
  iksph::cell_list<Dim> search;
  iksph::neighbour_list nl;
  const std::span<const iksph::vector_t<double, Dim>> x(ps.x);
  search.build(x, ps.n_real, radius, nl);  // buffers at capacity, as in a stepper's rebuild
  for (auto _ : state) {
    search.build(x, ps.n_real, radius, nl);
    benchmark::DoNotOptimize(nl.indices.data());
    benchmark::ClobberMemory();
  }
  bench::step_counters(state, ps.n_real, nl.pair_count());  // "step" = one build here
  state.counters["list_entries_per_particle"] =
      static_cast<double>(nl.pair_count()) / static_cast<double>(ps.n_real);
}

void bm_step_skin(benchmark::State& state, std::int64_t cells, double skin) {
  using cfg = iksph::presets::elastic_solid<2>;
  typename iksph::stepper<cfg>::options_type opt;
  opt.skin_factor = skin;
  iksph::stepper<cfg> s(bench::rock_block<2>(cells, dx), bench::rock_policies<cfg>(h), opt);
  s.step();
  const std::size_t before = s.neighbour_rebuilds();
  std::size_t steps = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.step());
    ++steps;
  }
  bench::step_counters(state, s.particles().n_real, s.neighbours().pair_count());
  state.counters["rebuilds_per_step"] =
      static_cast<double>(s.neighbour_rebuilds() - before) / static_cast<double>(steps);
  state.counters["list_entries_per_particle"] =
      static_cast<double>(s.neighbours().pair_count()) / static_cast<double>(s.particles().n_real);
}

[[maybe_unused]] const bool registered = [] {
  char name[64];
  const std::pair<const char*, std::int64_t> sizes[] = {{"1e4", 100}, {"1e5", 316}, {"1e6", 1000}};
  for (const auto& [tag, cells] : sizes) {
    std::snprintf(name, sizeof name, "BM_search_build_2d/%s", tag);
    benchmark::RegisterBenchmark(name, bm_build<2>, cells)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("BM_search_build_3d/1e5", bm_build<3>, std::int64_t(46))
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  for (const auto& [tag, cells] : {sizes[0], sizes[1]})
    for (const double skin : {0.0, 0.1, 0.3, 0.6}) {
      std::snprintf(name, sizeof name, "BM_step_skin/%.1fh/%s", skin, tag);
      benchmark::RegisterBenchmark(name, bm_step_skin, cells, skin)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  return true;
}();

}  // namespace
