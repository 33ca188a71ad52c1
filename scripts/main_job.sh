#!/usr/bin/env bash
# The main job: install packages, build the flagship example kirsch_hole in Release and run it
# from the repository root. Its output goes to the terminal and to results/kirsch_hole.log; the
# example writes its files into $IKSPH_RESULTS_DIR (results/). Extra arguments go to the example.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

fail() {
  echo "main_job: $*" >&2
  exit 1
}

bash scripts/install_deps.sh
if [[ ! -f examples/kirsch_hole.cpp && ! -f examples/kirsch_hole/CMakeLists.txt ]]; then
  fail "the flagship example does not exist yet (expected examples/kirsch_hole.cpp or" \
       "examples/kirsch_hole/CMakeLists.txt), so there is nothing to run"
fi

cmake --preset release
cmake --build --preset release -j2 --target kirsch_hole
exe=build/release/examples/kirsch_hole
[[ -x "$exe" ]] || fail "the build did not produce $exe"

mkdir -p results
export IKSPH_RESULTS_DIR="$PWD/results"
# Idle OpenMP threads sleep instead of spinning (a shared 2-core machine otherwise slows 10x).
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
echo "main_job: running $exe (outputs in results/)"
"$exe" "$@" 2>&1 | tee results/kirsch_hole.log

# Optional post-processing (plots) next to the example.
if [[ -f examples/kirsch_hole.py ]]; then
  py=python3
  [[ -x /usr/bin/python3 ]] && py=/usr/bin/python3  # Debian's, with numpy and matplotlib
  "$py" examples/kirsch_hole.py "$IKSPH_RESULTS_DIR"
fi
echo "main_job: done; results in $IKSPH_RESULTS_DIR"
