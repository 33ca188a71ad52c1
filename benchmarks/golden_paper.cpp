// ctest-filter: /100/
// Golden outputs of the paper's HF-NF model (bench::paper_model, as bench_paper builds it): the
// full 2P-IKSPH configuration and the cubic-law flow (presets::hydrofrac + cubic_law_loading) at
// 100 x 100 and 300 x 300, 1000 steps each, then positions, velocities, densities, pressures,
// deviatoric stresses, energies and particle states written as raw doubles / bytes to
// $IKSPH_GOLDEN_DIR/golden_<config>_<cells>.bin (nothing is written when the variable is unset).
// A refactor that leaves the arithmetic unchanged gives byte-identical files: build this in the
// old and the new tree and `cmp` them (issue #18, stage 0). One iteration per benchmark.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_common.hpp"

namespace {

template <class T>
bool write_array(std::FILE* f, const std::vector<T>& a) {
  return a.empty() || std::fwrite(a.data(), sizeof(T), a.size(), f) == a.size();
}

template <class Config>
void bm_golden(benchmark::State& state, const char* name, int cells, int steps) {
  auto s = bench::paper_model<Config>(cells);
  for (auto _ : state)
    for (int k = 0; k < steps; ++k) benchmark::DoNotOptimize(s.step());
  const auto& ps = s.particles();
  state.counters["particles"] = static_cast<double>(ps.n_real);
  state.counters["events"] = static_cast<double>(s.events().size());
  const char* dir = std::getenv("IKSPH_GOLDEN_DIR");
  if (dir == nullptr) return;
  const std::string path =
      std::string(dir) + "/golden_" + name + "_" + std::to_string(cells) + ".bin";
  // Written to a temporary name and renamed: never a half-written golden file.
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    state.SkipWithError(("cannot open " + tmp).c_str());
    return;
  }
  bool ok = write_array(f, ps.x) && write_array(f, ps.v) && write_array(f, ps.rho) &&
            write_array(f, ps.p) && write_array(f, ps.tau) && write_array(f, ps.tau_zz) &&
            write_array(f, ps.e) && write_array(f, ps.state);
  ok = std::fclose(f) == 0 && ok;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    state.SkipWithError(("cannot write " + path).c_str());
  }
}

[[maybe_unused]] const bool registered = [] {
  for (const int cells : {100, 300}) {
    const std::string full = "BM_golden/full/" + std::to_string(cells);
    benchmark::RegisterBenchmark(full.c_str(), bm_golden<bench::full_2p>, "full", cells, 1000)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
    const std::string flow = "BM_golden/flow/" + std::to_string(cells);
    benchmark::RegisterBenchmark(flow.c_str(), bm_golden<bench::flowing_2p>, "flow", cells, 1000)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
