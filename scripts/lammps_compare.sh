#!/usr/bin/env bash
# LAMMPS beside iksph on the same 90,000-particle lattice (300 x 300, dx = 1 cm, the paper's
# rock): installs Debian's lammps when missing (apt-get, needs root), runs a peridynamic (PERI
# package, pair peri/pmb) deck on 2 MPI processes, times it, runs iksph's bench_paper at the same
# size (full 2P-IKSPH and elastic-only, 2 OpenMP threads) and prints the ratio.
#
#   scripts/lammps_compare.sh [STEPS]      (default 200 steps)
#
# Environment: BUILD_DIR (default build/bench; bench_paper is built there if missing),
#   RESULTS (default $BUILD_DIR/results): lammps.txt gets "lammps_ms_per_step <ms> <package>"
#   for benchmarks/summarize.py.
# PERI is a 3D method in LAMMPS: the lattice is one layer of 300 x 300 x 1 simple-cubic sites,
# horizon 3.015 dx, so every particle sees the same in-plane neighbours as a 2D lattice (28
# within the horizon, against 20 inside iksph's 2h = 2.6 dx). If the installed LAMMPS lacks
# the PERI package the script says so and stops (exit 3).
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-200}
BUILD_DIR=${BUILD_DIR:-build/bench}
RESULTS=${RESULTS:-$BUILD_DIR/results}
mkdir -p "$RESULTS"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if ! command -v lmp >/dev/null; then
  if [[ $(id -u) -ne 0 ]]; then
    echo "lammps_compare: 'lmp' not found and not root: install it with 'apt-get install lammps'" >&2
    exit 2
  fi
  echo "lammps_compare: installing Debian's lammps (apt-get install -y lammps)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q lammps >/dev/null
fi
packages=$(lmp -h | sed -n '/Installed packages:/,/^List of individual style options/p')
for pkg in PERI MACHDYN; do
  if grep -qw "$pkg" <<<"$packages"; then echo "lammps_compare: LAMMPS has $pkg"; \
  else echo "lammps_compare: LAMMPS lacks $pkg"; fi
done
if ! grep -qw PERI <<<"$packages"; then
  echo "lammps_compare: Debian's LAMMPS has no PERI package: no comparison (see docs/performance.md)"
  echo "lammps_ms_per_step nan no-PERI" >"$RESULTS/lammps.txt"
  exit 3
fi

# Rock: E = 17 GPa, nu = 0.14 -> K = E / (3 (1 - 2 nu)) = 7.87 GPa; PMB micromodulus
# c = 18 K / (pi delta^4); critical stretch s00 = 5e-4 (bonds do not break at this speed).
cat >"$work/peri.in" <<IN
units           si
dimension       3
boundary        s s s
atom_style      peri
atom_modify     map array
lattice         sc 0.01
region          box block 0 300 0 300 0 1
create_box      1 box
create_atoms    1 box
mass            1 2.6e-3
variable        delta equal 3.015*0.01
variable        c equal 18*7.87e9/(PI*v_delta^4)
pair_style      peri/pmb
pair_coeff      * * \${c} \${delta} 0.0005 0.25
set             group all density 2600
set             group all volume 1.0e-6
velocity        all create 1.9e18 12345 dist uniform
neighbor        0.003 bin
fix             1 all nve
timestep        2.0e-7
thermo          100
run             20
run             $steps
IN
np=2
mpi=()
if command -v mpirun >/dev/null; then
  mpi=(mpirun -np "$np")
  [[ $(id -u) -eq 0 ]] && mpi=(mpirun --allow-run-as-root --oversubscribe -np "$np")
else
  np=1
fi
echo "lammps_compare: ${mpi[*]:-} lmp (PERI pmb, 90000 particles, $steps steps)"
(cd "$work" && OMP_NUM_THREADS=1 "${mpi[@]}" lmp -in peri.in -log lammps.log >/dev/null)
loop=$(grep "^Loop time" "$work/lammps.log" | tail -1)
echo "lammps_compare: $loop"
lmp_ms=$(awk -v n="$steps" '{print 1000 * $4 / n}' <<<"$loop")
echo "lammps_ms_per_step $lmp_ms PERI-pmb" >"$RESULTS/lammps.txt"

if [[ ! -x "$BUILD_DIR/benchmarks/bench_paper" ]]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD_DIR" -j2 --target iksph_benchmark_bench_paper
fi
OMP_WAIT_POLICY=passive "$BUILD_DIR/benchmarks/bench_paper" \
  --benchmark_filter='BM_paper/(full|elastic)/300/threads:2/' \
  --benchmark_out="$work/ours.json" --benchmark_out_format=json >/dev/null
/usr/bin/python3 - "$work/ours.json" "$lmp_ms" "$np" <<'PY'
import json, sys
runs = {b["name"]: b["real_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]}
lmp, np = float(sys.argv[2]), sys.argv[3]
print(f"LAMMPS PERI (pmb), 300 x 300 x 1, {np} MPI processes: {lmp:.2f} ms/step")
for name, t in runs.items():
    print(f"iksph {name.split('/')[1]:8s} 300 x 300, 2 OpenMP threads:  {t:.2f} ms/step"
          f"   iksph / LAMMPS = {t / lmp:.2f}")
PY
