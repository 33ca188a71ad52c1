#!/usr/bin/env bash
# The benchmark suite of issue #4 in one command: builds the benchmarks in Release, runs them,
# and prints each target with its measured value (met / NOT met). Details: docs/performance.md.
#
#   scripts/bench.sh [--quick] [--no-sweep] [--lammps] [--jobs N]
#
#   --quick     smallest sizes only, no sweep (a check that the suite runs: about a minute)
#   --no-sweep  skip the run-time-against-error sweeps, Kirsch hole and pressurised crack
#               (they take several minutes each)
#   --lammps    also run scripts/lammps_compare.sh (installs Debian's lammps when missing)
#   --jobs N    build jobs (default 2)
# Environment: BUILD_DIR (default build/bench), RESULTS (default $BUILD_DIR/results),
#   PYTHON (default /usr/bin/python3, which has matplotlib).
# Every run uses OMP_WAIT_POLICY=passive (spinning threads on a loaded machine slow runs
# ten-fold, docs/status.md); 1-thread runs set OMP_NUM_THREADS=1, bench_paper sets its own.
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0 sweep=1 lammps=0 jobs=2
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1; sweep=0 ;;
    --no-sweep) sweep=0 ;;
    --lammps) lammps=1 ;;
    --jobs) jobs="$2"; shift ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option '$1' (allowed: --quick --no-sweep --lammps --jobs N)" >&2; exit 2 ;;
  esac
  shift
done
BUILD_DIR=${BUILD_DIR:-build/bench}
RESULTS=${RESULTS:-$BUILD_DIR/results}
PYTHON=${PYTHON:-/usr/bin/python3}
mkdir -p "$RESULTS"
# Timings need an otherwise idle machine: say how busy it was before we start.
echo "bench.sh: load average at the start: $(cut -d' ' -f1-3 /proc/loadavg) (2 cores: above ~0.5 the thread figures suffer)"

cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DIKSPH_NATIVE=${IKSPH_NATIVE:-ON} -DIKSPH_BUILD_TESTS=OFF \
  -DIKSPH_BUILD_EXAMPLES=OFF -DIKSPH_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$BUILD_DIR" -j"$jobs" --target iksph_benchmark_bench_step \
  iksph_benchmark_bench_paper iksph_benchmark_bench_search iksph_benchmark_bench_sort \
  iksph_benchmark_bench_kirsch iksph_benchmark_bench_crack
B="$BUILD_DIR/benchmarks"
export OMP_WAIT_POLICY=passive

run() {  # run <out.json> <binary> [args...]: prints the console table, keeps the JSON
  local out="$1"; shift
  echo "== $(basename "$1") ${*:2}"
  "$@" --benchmark_out="$RESULTS/$out" --benchmark_out_format=json
}
reps=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true
      --benchmark_enable_random_interleaving=true)
if [[ $quick == 1 ]]; then
  small='/1e4/'
  run rss.json "$B/bench_paper" --benchmark_filter='BM_paper/full/100/threads:1/'
  run paper.json "$B/bench_paper" --benchmark_filter='/100/' --benchmark_min_time=0.05
  OMP_NUM_THREADS=1 run step.json "$B/bench_step" --benchmark_filter="$small" --benchmark_min_time=0.05
  OMP_NUM_THREADS=1 run search.json "$B/bench_search" --benchmark_filter="$small" --benchmark_min_time=0.05
  OMP_NUM_THREADS=1 run sort.json "$B/bench_sort" --benchmark_filter="$small" --benchmark_min_time=0.05
else
  # Peak RSS first, alone in its process, so that the process peak is this model's.
  run rss.json "$B/bench_paper" --benchmark_filter='BM_paper/full/300/threads:1/' --benchmark_min_time=0.2
  run paper.json "$B/bench_paper" --benchmark_filter='/300/' "${reps[@]}"
  OMP_NUM_THREADS=1 run step.json "$B/bench_step" \
    --benchmark_filter='(BM_step_2d|BM_raw_elastic_2d)/.*1e[456]/|BM_step_3d/.*/1e5/' "${reps[@]}"
  OMP_NUM_THREADS=1 run search.json "$B/bench_search" "${reps[@]}"
  OMP_NUM_THREADS=1 run sort.json "$B/bench_sort" --benchmark_filter='/1e[56]/' "${reps[@]}"
fi
if [[ $sweep == 1 ]]; then
  OMP_NUM_THREADS=1 run kirsch.json "$B/bench_kirsch"
  "$PYTHON" benchmarks/pareto.py "$RESULTS/kirsch.json" --csv "$RESULTS/kirsch_sweep.csv" \
    --png "$RESULTS/kirsch_pareto.png"
  OMP_NUM_THREADS=1 run crack.json "$B/bench_crack"
  "$PYTHON" benchmarks/pareto.py "$RESULTS/crack.json" --csv "$RESULTS/crack_sweep.csv" \
    --png "$RESULTS/crack_pareto.png"
fi
if [[ $lammps == 1 ]]; then
  RESULTS="$RESULTS" BUILD_DIR="$BUILD_DIR" scripts/lammps_compare.sh | tee "$RESULTS/lammps.log"
fi
"$PYTHON" benchmarks/summarize.py "$RESULTS" --plots "$RESULTS"
echo "results (JSON, CSV, PNG): $RESULTS"
