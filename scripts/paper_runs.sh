#!/usr/bin/env bash
# Runs every scene of scenes/paper/ through the app at a reduced resolution (default 60
# particles along x, the paper's loading rate per unit length kept), draws the pictures and the
# per-series characteristic-load charts, and copies the small outputs (summary.json,
# characteristic_loads.csv, crack_pattern.png) into docs/paper/res<N>/ for
# docs/paper-reproduction.md. Usage: bash scripts/paper_runs.sh [N] [jobs]
# Needs a built app: build/release/app/iksph (or IKSPH_APP=<path>).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
res=${1:-60}
jobs=${2:-1}
app=${IKSPH_APP:-build/release/app/iksph}
[[ -x "$app" ]] || { echo "paper_runs: no app at $app (build the target iksph_app)" >&2; exit 1; }
py=python3
[[ -x /usr/bin/python3 ]] && py=/usr/bin/python3
out=results/paper_res$res
docs=docs/paper/res$res
mkdir -p "$out" "$docs"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
run_one() {
  local scene=$1 name
  name=$(basename "$scene" .toml)
  local t0=$SECONDS
  "$app" run "$scene" --resolution "$res" --output "$out/$name" --quiet
  echo "paper_runs: $name done in $((SECONDS - t0)) s"
}
export -f run_one
export app res out
ls scenes/paper/*.toml | xargs -P "$jobs" -I{} bash -c 'run_one {}'
"$py" scripts/plot_run.py "$out"/*/
for s in A B C; do
  "$py" scripts/plot_run.py --chart "$docs/series_$s.png" "$out/$s"[1-4]
done
for d in "$out"/*/; do
  name=$(basename "$d")
  mkdir -p "$docs/$name"
  cp "$d/summary.json" "$d/characteristic_loads.csv" "$d/crack_pattern.png" "$docs/$name/"
done
echo "paper_runs: results in $out, copies in $docs"
