#!/usr/bin/env bash
# LAMMPS beside iksph on the same 90,000-particle lattice (300 x 300 sites, the paper's rock):
# installs Debian's lammps when missing (apt-get, needs root), runs a peridynamic deck (PERI
# package, pair peri/pmb) on 1 and 2 MPI processes, times it from LAMMPS's own "Loop time",
# runs iksph's bench_paper at the same size (full 2P-IKSPH and elastic-only, 1 and 2 OpenMP
# threads) and prints the ratios (iksph on N threads against LAMMPS on N processes).
#
#   scripts/lammps_compare.sh [STEPS]      (default 200 timed steps per LAMMPS run)
#
# Environment:
#   BUILD_DIR   default build/bench; bench_paper is configured and built there when missing
#               (an existing binary is reused as it is, with a warning when sources are
#               newer: rebuild it yourself after editing)
#   RESULTS     default $BUILD_DIR/results. lammps.txt gets one line
#               "lammps_ms_per_step <ms> PERI-pmb" (peri/pmb on 2 processes, or on 1 when
#               mpirun is missing) for benchmarks/summarize.py; lammps_all.txt every process
#               count ("peri/pmb <np> <median ms> <each run>"); lammps_peri_pmb.in the deck;
#               lammps_pmb_np<N>.log the last LAMMPS log at each; lammps_iksph.json
#               bench_paper's output.
#   NPROCS      MPI process counts to run (default "1 2"); REPEAT runs of each (default 3,
#               the median is reported; bench_paper gets as many repetitions)
#   IKSPH       1 (default); 0 skips the iksph side
# Exit status: 0 done, 2 usage or no LAMMPS, 3 LAMMPS without PERI, 4 a LAMMPS run failed,
#   5 bench_paper could not be built or run.
#
# The lattice: PERI is a 3D method in LAMMPS, so the model is one layer of 300 x 300 x 1
# simple-cubic sites (dx = 1 cm, layer thickness dx) and every site sees the in-plane
# neighbours of a 2D lattice: 28 within the horizon delta = 3.015 dx, against the 20 inside
# iksph's 2h = 2.6 dx. (bench_paper's block is 1 m wide, so its dx is 1/300 m: the cost of a
# step does not depend on dx, the neighbours per particle being the same.) The sites do not
# move out of the plane (z velocities are zeroed and in-plane bonds give no z force).
set -euo pipefail
cd "$(dirname "$0")/.."

die() { local rc=$1; shift; echo "lammps_compare: $*" >&2; exit "$rc"; }
steps=${1:-200}
[[ $# -le 1 && $steps =~ ^[1-9][0-9]*$ ]] || die 2 "usage: $0 [STEPS] (a positive integer)"
BUILD_DIR=${BUILD_DIR:-build/bench}
RESULTS=${RESULTS:-$BUILD_DIR/results}
NPROCS=${NPROCS:-1 2}
REPEAT=${REPEAT:-3}
IKSPH=${IKSPH:-1}
[[ $REPEAT =~ ^[1-9][0-9]*$ ]] || die 2 "REPEAT='$REPEAT' is not a positive integer"
for n in $NPROCS; do [[ $n =~ ^[1-9][0-9]*$ ]] || die 2 "NPROCS: '$n' is not a positive integer"; done
[[ -n ${NPROCS// /} ]] || die 2 "NPROCS must not be empty"
mkdir -p "$RESULTS"
rm -f "$RESULTS/lammps.txt"  # no stale figure for summarize.py if this run stops early
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# --- LAMMPS and MPI ---------------------------------------------------------------------------
if ! command -v lmp >/dev/null; then
  [[ $(id -u) -eq 0 ]] || die 2 "'lmp' not found and not root: install it with 'apt-get install lammps'"
  echo "lammps_compare: installing Debian's lammps (apt-get install -y lammps)"
  export DEBIAN_FRONTEND=noninteractive
  if ! apt-get install -y -q lammps >"$work/apt.log" 2>&1; then
    apt-get update -q >>"$work/apt.log" 2>&1 || true
    apt-get install -y -q lammps >>"$work/apt.log" 2>&1 ||
      { tail -5 "$work/apt.log" >&2; die 2 "apt-get install lammps failed"; }
  fi
  command -v lmp >/dev/null || die 2 "package lammps installed but no 'lmp' on PATH"
fi
lmp -h >"$work/help.txt" || die 2 "'lmp -h' failed"
version=$(sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' \
  "$work/help.txt" | head -1)
packages=$(sed -n '/^Installed packages:/,/^List of individual style options/p' "$work/help.txt")
echo "lammps_compare: LAMMPS ${version:-(version unknown)}; packages: $(sed '1d;$d' <<<"$packages" | xargs)"
for pkg in PERI MACHDYN; do
  if grep -qw "$pkg" <<<"$packages"; then echo "lammps_compare: LAMMPS has $pkg"
  else echo "lammps_compare: LAMMPS lacks $pkg"; fi
done
# MACHDYN (smd/ulsph, an SPH solid) would be the closest method to iksph, but Debian's build has
# no MACHDYN, so no smd deck is written (it could not be tested here).
if ! grep -qw PERI <<<"$packages"; then
  echo "lammps_ms_per_step nan no-PERI" >"$RESULTS/lammps.txt"
  die 3 "this LAMMPS has no PERI package: no comparison (see docs/performance.md)"
fi
if ! command -v mpirun >/dev/null; then
  echo "lammps_compare: no mpirun (Debian package openmpi-bin): LAMMPS runs on 1 process only"
  NPROCS=1
fi

# --- The peridynamic deck ------------------------------------------------------------------
# Rock: E = 17 GPa, nu = 0.14, rho = 2600 kg/m^3 (bench_paper's material).
# peri/pmb is bond-based: its Poisson ratio is fixed by the model (nu = 1/4 in 3D, 1/3 in 2D
# plane stress), so the rock's 0.14 cannot be represented; the micromodulus matches E instead.
# The 3D calibration c = 18 K / (pi delta^4), K = E / (3 (1 - 2 nu)), assumes a full spherical
# family: on a one-site layer (in-plane bonds only) it makes the plate about 3x too soft
# (checked in LAMMPS: a uniaxial strain gives C11 = 5 GPa). The 2D plane-stress one for a plate
# of thickness t = dx, c = 9 E / (pi t delta^3) = 1.78e17 N/m^6, gives C11 = 16.5 GPa (the
# continuum 2D PMB value is E / (1 - 1/9) = 19.1 GPa; the rest is LAMMPS's partial-volume
# weights at delta = 3 dx; the rock's own plane-stress C11 is E / (1 - nu^2) = 17.3 GPa).
# Critical stretch s00 = 5e-4 (alpha = 0.25): no bond breaks in this run (max damage printed).
# Mass: atom_style peri has no per-type mass (the 'mass' command is an error); 'set density'
# stores the density as the per-atom mass and the pair forces are force densities (N/m^3),
# so a = f / rho. volume = dx^3.
# Motion: random in-plane velocities, 0.1 m/s rms before the z part is zeroed (units si:
# velocity create takes T = m v^2 / (3 k_B) = 6.28e23 K with m = 2600); strain ~ v / c_p
# ~ 4e-5, far below s00.
# Time step: the PMB stability bound (Silling & Askari 2005) dt < sqrt(2 rho / sum_j c V_j /
# |xi_j|) = 4.4e-6 s here; dt = 5e-7 s keeps the total energy of this grid-scale random field
# within 0.25% (1e-6 s: 1%; the error goes as dt^2). The cost of a step does not depend on dt
# (no neighbour-list rebuild happens in these runs: skin 0.3 dx).
# (peri/lps would take the rock's K and G, but with Debian's LAMMPS 29 Sep 2021 it lost half of
# its bonds (damage/atom 0.5) in the first step whatever s00 and alpha, in a 3D block too, in
# our tests, so it is not run.)
cat >"$work/peri_pmb.in" <<IN
units           si
dimension       3
# z is fixed, not shrink-wrapped: a shrink-wrapped one-site layer is too thin for binning
boundary        s s f
atom_style      peri
atom_modify     map array
variable        dx equal 0.01
lattice         sc \${dx}
# sites at the integer lattice positions 0..299: exactly 300 x 300 x 1
region          box block -0.5 299.5 -0.5 299.5 -0.5 0.5
create_box      1 box
create_atoms    1 box
variable        delta equal 3.015*\${dx}
variable        c equal 9*17.0e9/(PI*\${dx}*v_delta^3)
pair_style      peri/pmb
pair_coeff      * * \${c} \${delta} 0.0005 0.25
set             group all density 2600
set             group all volume 1.0e-6
velocity        all create 6.28e23 12345 dist gaussian
velocity        all set NULL NULL 0.0
neighbor        0.003 bin
fix             1 all nve
timestep        5.0e-7
compute         dmg all damage/atom
compute         dmax all reduce max c_dmg
thermo_style    custom step ke pe etotal c_dmax
thermo          20
run             20
thermo          $steps
run             $steps
IN
cp "$work/peri_pmb.in" "$RESULTS/lammps_peri_pmb.in"

declare -A lmp_ms=()
lammps_all="$work/lammps_all.txt"
: >"$lammps_all"
for np in $NPROCS; do
  launch=()
  if [[ $np -gt 1 ]]; then
    launch=(mpirun -np "$np")
    if [[ $(id -u) -eq 0 ]]; then launch+=(--allow-run-as-root); fi
    if [[ $np -gt $(nproc) ]]; then launch+=(--oversubscribe); fi
  fi
  log="$RESULTS/lammps_pmb_np$np.log"
  echo "lammps_compare: ${launch[*]:+${launch[*]} }lmp -in peri_pmb.in  (90000 sites, $steps" \
    "steps, $REPEAT runs)"
  times=() cpu=()
  for ((rep = 1; rep <= REPEAT; rep++)); do
    d="$work/np$np-$rep"
    mkdir -p "$d"
    if ! (cd "$d" && OMP_NUM_THREADS=1 "${launch[@]}" lmp -nocite -in ../peri_pmb.in \
            -log log.lammps -screen screen.txt </dev/null >stdout.txt 2>&1); then
      cp "$d/log.lammps" "$log" 2>/dev/null || true
      grep -h "ERROR" "$d/screen.txt" "$d/log.lammps" 2>/dev/null | head -3 >&2 || true
      tail -5 "$d/stdout.txt" >&2
      die 4 "LAMMPS on $np process(es) failed (log: $log)"
    fi
    cp "$d/log.lammps" "$log"
    # "Loop time of <s> on <procs> procs for <steps> steps with <atoms> atoms"
    loop=$(grep "^Loop time of" "$log" | tail -1 || true)
    read -r t p s a < <(awk '{print $4, $6, $9, $12}' <<<"${loop:-x}")
    [[ -n $loop && $s == "$steps" && $a == 90000 && $p == "$np" ]] ||
      die 4 "unexpected LAMMPS timing line '$loop' (want $steps steps, 90000 atoms, $np procs; log: $log)"
    times+=("$(awk -v t="$t" -v n="$steps" 'BEGIN {printf "%.3f", 1000 * t / n}')")
    # "<x>% CPU use with ...": below 100% the machine was busy with other work
    cpu+=("$(awk '/^Loop time of/ {f = 1} f && /% CPU use/ {v = $1} END {print v}' "$log")")
  done
  ms=$(printf '%s\n' "${times[@]}" | sort -g |
    awk '{v[NR] = $1} END {printf "%.3f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}')
  lmp_ms[$np]=$ms
  bonds=$(awk '/bonds\/atom =/ {print $3; exit}' "$log")
  nbrs=$(grep "^Ave neighs/atom" "$log" | tail -1 | awk '{print $4}')
  # the timed run's thermo, first and last rows (step ke pe etotal dmax)
  read -r e0 e1 dmax < <(awk '
    /^ *Step / {on = 1; f = ""; next} /^Loop time/ {on = 0}
    on && $1 ~ /^[0-9]+$/ {if (f == "") f = $4; l = $4; d = $5}
    END {printf "%s %s %s\n", f, l, d}' "$log")
  drift=$(awk -v a="$e0" -v b="$e1" 'BEGIN {printf "%.1e", (b - a) / a}')
  echo "lammps_compare:   np=$np: ${times[*]} ms/step (CPU use ${cpu[*]}) -> median $ms" \
    "ms/step; $bonds bonds/atom, $nbrs neighbours/atom (LAMMPS's half pair list); energy" \
    "change over the run $drift, max damage $dmax"
  echo "peri/pmb $np $ms ${times[*]}" >>"$lammps_all"
done
cp "$lammps_all" "$RESULTS/lammps_all.txt"
ref_np=1
for np in $NPROCS; do if [[ $np -le 2 && $np -gt $ref_np ]]; then ref_np=$np; fi; done
if [[ -n ${lmp_ms[$ref_np]:-} ]]; then
  tag=PERI-pmb
  if [[ $ref_np != 2 ]]; then tag=PERI-pmb-np$ref_np; fi
  echo "lammps_ms_per_step ${lmp_ms[$ref_np]} $tag" >"$RESULTS/lammps.txt"
fi

[[ $IKSPH == 1 ]] || { echo "lammps_compare: IKSPH=$IKSPH: iksph side skipped"; exit 0; }

# --- iksph: bench_paper at 300 x 300 ------------------------------------------------------------
bench="$BUILD_DIR/benchmarks/bench_paper"
if [[ ! -x $bench ]]; then
  echo "lammps_compare: building bench_paper in $BUILD_DIR"
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DIKSPH_BUILD_BENCHMARKS=ON \
    >"$work/cmake.log" 2>&1 || { tail -20 "$work/cmake.log" >&2
    die 5 "cmake configure of $BUILD_DIR failed (Google Benchmark: apt-get install libbenchmark-dev)"; }
  cmake --build "$BUILD_DIR" -j2 --target iksph_benchmark_bench_paper ||
    die 5 "building bench_paper failed"
  [[ -x $bench ]] || die 5 "no $bench after the build"
else
  echo "lammps_compare: reusing $bench (built $(date -r "$bench" '+%F %T'))"
  newer=$(find include benchmarks examples/cases -newer "$bench" -type f \( -name '*.hpp' -o \
    -name '*.cpp' \) 2>/dev/null | head -3 | paste -sd' ')
  if [[ -n $newer ]]; then
    echo "lammps_compare: warning: sources newer than bench_paper ($newer ...): rebuild with" \
      "'cmake --build $BUILD_DIR --target iksph_benchmark_bench_paper' for a current figure" >&2
  fi
fi
threads=$(for np in $NPROCS; do if [[ $np -le 2 ]]; then echo "$np"; fi; done | sort -u | paste -sd'|')
[[ -n $threads ]] || threads=2
echo "lammps_compare: $bench, BM_paper/(full|elastic)/300/threads:($threads), $REPEAT repetitions"
reps=()
if [[ $REPEAT -gt 1 ]]; then
  reps=(--benchmark_repetitions="$REPEAT" --benchmark_report_aggregates_only=true)
fi
OMP_WAIT_POLICY=passive "$bench" --benchmark_filter="^BM_paper/(full|elastic)/300/threads:($threads)/" \
  "${reps[@]}" --benchmark_out="$work/ours.json" --benchmark_out_format=json >"$work/bench.txt" 2>&1 ||
  { tail -5 "$work/bench.txt" >&2; die 5 "bench_paper failed"; }
cp "$work/ours.json" "$RESULTS/lammps_iksph.json"

/usr/bin/python3 - "$work/ours.json" "$lammps_all" "$steps" "$REPEAT" "${version:-?}" <<'PY'
import json, sys
ours, lammps_all, steps, repeat, version = sys.argv[1:]
scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
iksph = {}  # (config, threads) -> ms/step: the median aggregate, or the single run
for b in json.load(open(ours))["benchmarks"]:
    if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
        continue
    _, config, _, thr = b.get("run_name", b["name"]).split("/")[:4]
    iksph[(config, int(thr.split(":")[1]))] = b["real_time"] * scale[b["time_unit"]]
if not iksph:
    sys.exit("lammps_compare: bench_paper reported no BM_paper/.../300 benchmark")
lammps = {int(line.split()[1]): float(line.split()[2]) for line in open(lammps_all)}
print(f"\nLAMMPS {version}, peri/pmb, 300 x 300 x 1 sites, {steps} steps "
      f"(Loop time / steps, median of {repeat}):")
for np, ms in sorted(lammps.items()):
    print(f"  {np} MPI process{'es' if np > 1 else '  '}: {ms:8.2f} ms/step")
print(f"iksph bench_paper 300 x 300 (median of {repeat}); ratio against LAMMPS on as many "
      "processes as threads:")
for (config, thr), t in sorted(iksph.items()):
    ratio = (f"iksph / LAMMPS = {t / lammps[thr]:.2f}" if thr in lammps
             else "(no LAMMPS run on as many processes)")
    print(f"  {config:8s} {thr} OpenMP thread{'s' if thr > 1 else ' '}: {t:8.2f} ms/step   {ratio}")
PY
