#!/usr/bin/env bash
# The main job: install packages, build in Release and run from the repository root
#  1. the validation flagship kirsch_hole (results/kirsch_hole.{log,csv,png}; extra arguments go
#     to it), then
#  2. one of the paper's cases through the app with presets::hydrofrac's physics (Coulomb
#     contact, the natural fractures as weak planes): A2 (sigma_y = 15 MPa, theta = 50 deg;
#     scenes/studies/A2_hydrofrac.toml) at 60 x 60 particles with the paper's loading rate per
#     unit length (results/A2_hydrofrac_res60/: summary.json with the per-fracture modes, CSVs,
#     VTU/PVD, the pictures of scripts/plot_run.py, and the modes table of
#     scripts/mode_table.py). Set IKSPH_MAIN_JOB_PAPER=0 to skip it.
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

# The app's first 4 configurations only: cubic spline x Mohr-Coulomb with every pair rule, the
# paper's and hydrofrac's (moving ghosts with Coulomb contact) among them.
cmake --preset release -DIKSPH_APP_CONFIGURATIONS=4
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

if [[ "${IKSPH_MAIN_JOB_PAPER:-1}" != 0 ]]; then
  cmake --build --preset release -j2 --target iksph_app
  app=build/release/app/iksph
  [[ -x "$app" ]] || fail "the build did not produce $app (are libtomlplusplus-dev and libcli11-dev installed?)"
  out="$IKSPH_RESULTS_DIR/A2_hydrofrac_res60"
  scene=scenes/studies/A2_hydrofrac.toml
  echo "main_job: running $app run $scene --resolution 60 (outputs in $out)"
  "$app" run "$scene" --resolution 60 --output "$out"
  py=python3
  [[ -x /usr/bin/python3 ]] && py=/usr/bin/python3
  "$py" scripts/plot_run.py "$out"
  "$py" scripts/mode_table.py "$out" | tee "$out/modes.md"
fi
echo "main_job: done; results in $IKSPH_RESULTS_DIR"
