#!/usr/bin/env bash
# Runs the paper's 300 x 300 series with presets::hydrofrac (issue #19 item 5) in the background,
# one case at a time on one pinned core: A, B, then C (C1 is 605,000 steps: hours). Every case is
# resumable (checkpoints every 600 s of wall time), so run this again after an interruption.
# It runs a copy of the app (results/series/bin/iksph) so that rebuilding build/ci does not
# change a running series. Finished cases go to docs/paper/series300/ by hand (scripts/
# series_table.py tabulates them).
#   nohup setsid bash scripts/run_series.sh [CPU] >> results/series/run.log 2>&1 < /dev/null &
set -euo pipefail
cd "$(dirname "$0")/.."
cpu=${1:-1}
mkdir -p results/series/bin
if [[ ! -x results/series/bin/iksph ]]; then
  cp build/ci/app/iksph results/series/bin/iksph
fi
for s in A B C; do
  echo "$(date -u +%FT%TZ) series $s start"
  OMP_NUM_THREADS=1 nice -n 10 taskset -c "$cpu" results/series/bin/iksph sweep \
    "scenes/sweeps/series_${s}_hydrofrac.toml" --jobs 1 || echo "series $s: rc $?"
  echo "$(date -u +%FT%TZ) series $s end"
done
