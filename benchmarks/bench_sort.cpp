// ctest-filter: /1e4/
// Effect of the particle order on one step (elastic_off = presets::elastic_solid<2>, the case of
// bench_step.cpp): lattice order (row-major sites, as make_block builds them), a random
// shuffle, and the shuffle sorted again by scene::sort_by_cell (row-major or Morton cells of
// the neighbour-list radius 2.3h, or of the lattice spacing dx). Also the cost of the sort itself.
// How to run: benchmarks/README.md.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "iksph/scene/sort.hpp"

#include "bench_common.hpp"

namespace {

using elastic_off = iksph::presets::elastic_solid<2>;
constexpr double dx = 0.01, h = 1.3 * dx, radius = 2.3 * h;  // support 2h + skin 0.3h

/// Sorted orders: row-major or Morton cells, of the list radius (_r) or of the spacing (_dx).
enum class order_kind { lattice, shuffled, row_major_r, morton_r, row_major_dx, morton_dx };
constexpr int order_count = 6;
constexpr const char* order_names[] = {
    "lattice",         "shuffled", "sorted_row_major_r", "sorted_morton_r", "sorted_row_major_dx",
    "sorted_morton_dx"};

bool is_morton(order_kind o) { return o == order_kind::morton_r || o == order_kind::morton_dx; }
double sort_cell(order_kind o) {
  return o == order_kind::row_major_r || o == order_kind::morton_r ? radius : dx;
}

/// Shuffles the real particles of `ps` (fixed seed), every field together.
void shuffle(iksph::particle_set<2>& ps) {
  iksph::scene::permutation p;
  p.old_of_new.resize(ps.size());
  std::iota(p.old_of_new.begin(), p.old_of_new.end(), iksph::index_type(0));
  std::mt19937_64 gen(99);
  std::shuffle(p.old_of_new.begin(), p.old_of_new.begin() + std::ptrdiff_t(ps.n_real), gen);
  for (auto* f : {&ps.x, &ps.v, &ps.x0}) p.apply(*f);
  for (auto* f : {&ps.mass, &ps.rho, &ps.p, &ps.tau_zz, &ps.e}) p.apply(*f);
  p.apply(ps.tau);
  p.apply(ps.fixed);
  p.apply(ps.state);
}

iksph::particle_set<2> ordered_block(std::int64_t cells, order_kind order) {
  auto ps = bench::rock_block<2>(cells, dx);
  if (order == order_kind::lattice) return ps;
  shuffle(ps);
  if (order != order_kind::shuffled)
    iksph::scene::sort_by_cell(
        ps, sort_cell(order),
        is_morton(order) ? iksph::scene::cell_order::morton : iksph::scene::cell_order::row_major);
  return ps;
}

void bm_step_order(benchmark::State& state, std::int64_t cells, order_kind order) {
  iksph::stepper<elastic_off> s(ordered_block(cells, order), bench::rock_policies<elastic_off>(h));
  s.step();
  for (auto _ : state) benchmark::DoNotOptimize(s.step());
  bench::step_counters(state, s.particles().n_real, s.neighbours().pair_count());
}

void bm_build_order(benchmark::State& state, std::int64_t cells, order_kind order) {
  const auto ps = ordered_block(cells, order);
  iksph::cell_list<2> search;
  iksph::neighbour_list nl;
  const std::span<const iksph::vector_t<double, 2>> x(ps.x);
  search.build(x, ps.n_real, radius, nl);
  for (auto _ : state) {
    search.build(x, ps.n_real, radius, nl);
    benchmark::DoNotOptimize(nl.indices.data());
  }
  bench::step_counters(state, ps.n_real, nl.pair_count());
}

void bm_sort_cost(benchmark::State& state, std::int64_t cells, order_kind order) {
  auto ps = ordered_block(cells, order_kind::shuffled);
  const auto co =
      is_morton(order) ? iksph::scene::cell_order::morton : iksph::scene::cell_order::row_major;
  for (auto _ : state) {
    state.PauseTiming();
    auto copy = ps;
    state.ResumeTiming();
    benchmark::DoNotOptimize(
        iksph::scene::sort_by_cell(copy, sort_cell(order), co).old_of_new.data());
  }
  bench::step_counters(state, ps.n_real, 0);
}

[[maybe_unused]] const bool registered = [] {
  const std::pair<const char*, std::int64_t> sizes[] = {{"1e4", 100}, {"1e5", 316}, {"1e6", 1000}};
  char name[96];
  for (const auto& [tag, cells] : sizes)
    for (int o = 0; o < order_count; ++o) {
      std::snprintf(name, sizeof name, "BM_step_order/%s/%s", order_names[o], tag);
      benchmark::RegisterBenchmark(name, bm_step_order, cells, order_kind(o))
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
      std::snprintf(name, sizeof name, "BM_build_order/%s/%s", order_names[o], tag);
      benchmark::RegisterBenchmark(name, bm_build_order, cells, order_kind(o))
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  for (const auto& [tag, cells] : sizes)
    for (int o = 2; o < order_count; ++o) {
      std::snprintf(name, sizeof name, "BM_sort_cost/%s/%s", order_names[o], tag);
      benchmark::RegisterBenchmark(name, bm_sort_cost, cells, order_kind(o))
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  return true;
}();

}  // namespace
