#!/usr/bin/env python3
"""`iksph sweep` (issue #19 item 2).

    check_sweep.py APP WORK

1. sweep/grid_2x2.toml (the quick scene at 40 x 40, initial x maximum pressure, 2 x 2) with
   --jobs 2: exit status 2 (a case failed); sweep.csv has four rows in case order with the two
   overrides, exactly one failed (case_003: max_pressure 25 MPa below initial_pressure 30 MPa)
   with that error, the three others ok with their steps and run time; regime_map.png and
   loads.png exist, are at least 400 x 300 pixels, and the map shows the colour of each regime
   in sweep.csv (scripts/plot_sweep.py's REGIME_COLOURS) over at least 2% of its pixels.
2. The same sweep again: the three finished cases are kept (not run), sweep.csv byte-identical.
3. sweep/interrupted.toml (the quick scene at 80 x 80 checkpointed every 0.25 s, two cases,
   --jobs 1): a second sweep of the same folder while it runs is refused (exit 2, "another iksph
   sweep is running"); the first is killed with SIGKILL (its whole process group) once case_000 has a checkpoint, then
   run again: case_000 is resumed, and every file of it is byte-identical to an uninterrupted run
   of its scene (summary.json compared without its timing keys).
Exit status 0 when all of it holds. Needs matplotlib (the charts)."""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent.parent / "scripts"))
from check_resume import same_outputs  # noqa: E402
from plot_sweep import REGIME_COLOURS  # noqa: E402

ENV = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
SWEEP_FILES = ("run.log", "run.err", "case_status.toml")  # the sweep's own files in a case folder


def fail(msg):
    print(f"check_sweep: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def sweep(app, sweep_file, out, jobs, expect_rc):
    r = subprocess.run([app, "sweep", str(sweep_file), "--jobs", str(jobs), "--output", str(out)],
                       env=ENV, capture_output=True, text=True, timeout=600)
    print(r.stdout, end="")
    print(r.stderr, end="", file=sys.stderr)
    if r.returncode != expect_rc:
        fail(f"iksph sweep {sweep_file}: exit status {r.returncode}, expected {expect_rc}")
    return r.stdout


def hex_rgb(h):
    return tuple(int(h[i:i + 2], 16) / 255 for i in (1, 3, 5))


def check_png(path, regimes):
    if not path.is_file():
        fail(f"{path} was not written")
    img = mpimg.imread(path)
    h, w = img.shape[:2]
    if w < 400 or h < 300:
        fail(f"{path}: {w} x {h} pixels, expected at least 400 x 300")
    for g in regimes:
        c = hex_rgb(REGIME_COLOURS[g])
        share = (abs(img[:, :, :3] - c).max(axis=2) < 1.5 / 255).mean()
        print(f"check_sweep: {path.name}: regime '{g}' colour {REGIME_COLOURS[g]} on {100 * share:.1f}% of the pixels")
        if share < 0.02:
            fail(f"{path}: the colour of regime '{g}' covers {100 * share:.2f}% of the pixels (< 2%)")
    return w, h


def grid(app, work):
    out = work / "grid_2x2"
    sweep(app, HERE / "sweep" / "grid_2x2.toml", out, 2, 2)
    text = (out / "sweep.csv").read_bytes()
    rows = list(csv.DictReader(text.decode().splitlines()))
    if [r["case"] for r in rows] != ["case_000", "case_001", "case_002", "case_003"]:
        fail(f"sweep.csv rows {[r['case'] for r in rows]}, expected case_000 .. case_003")
    want = [("1.8e+07", "4e+07"), ("1.8e+07", "2.5e+07"), ("3e+07", "4e+07"), ("3e+07", "2.5e+07")]
    got = [(r["loading.initial_pressure"], r["loading.max_pressure"]) for r in rows]
    if got != want:
        fail(f"sweep.csv overrides {got}, expected {want}")
    failed = [r for r in rows if r["status"] != "ok"]
    if [r["case"] for r in failed] != ["case_003"]:
        fail(f"failed cases {[r['case'] for r in failed]}, expected only case_003")
    err = failed[0]["error"]
    if "loading.max_pressure" not in err or "below loading.initial_pressure" not in err:
        fail(f"case_003's error does not name the field: {err!r}")
    if failed[0]["exit"] != "1" or failed[0]["regime"] != "failed":
        fail(f"case_003: exit {failed[0]['exit']}, regime {failed[0]['regime']}")
    for r in rows[:3]:
        if not r["steps"] or int(r["steps"]) <= 0 or not r["run_time_s"] or not r["regime"]:
            fail(f"{r['case']}: ok but no steps, run time or regime in sweep.csv: {r}")
    regimes = sorted({r["regime"] for r in rows})
    print(f"check_sweep: 4 rows, case_003 failed ({err[:60]}...), regimes {regimes}")
    check_png(out / "regime_map.png", regimes)
    check_png(out / "loads.png", [])
    again = sweep(app, HERE / "sweep" / "grid_2x2.toml", out, 2, 2)
    if again.count("finished before, kept") != 3:
        fail("the second sweep did not keep the three finished cases")
    if (out / "sweep.csv").read_bytes() != text:
        fail("the second sweep's sweep.csv differs from the first's")
    print("check_sweep: the second sweep kept the three finished cases; sweep.csv identical")


def interrupted(app, work):
    out = work / "interrupted"
    cmd = [app, "sweep", str(HERE / "sweep" / "interrupted.toml"), "--jobs", "1", "--output",
           str(out), "--no-plots"]
    p = subprocess.Popen(cmd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    ck = out / "case_000" / "checkpoint.bin"
    t0 = time.monotonic()
    while not ck.exists():
        if p.poll() is not None:
            fail("the sweep finished before case_000 wrote a checkpoint (the case is too short)")
        if time.monotonic() - t0 > 120:
            os.killpg(p.pid, signal.SIGKILL)
            fail("no checkpoint of case_000 after 120 s")
        time.sleep(0.02)
    second = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=60)
    if second.returncode != 2 or "another iksph sweep is running in" not in second.stderr:
        os.killpg(p.pid, signal.SIGKILL)
        fail(f"a second sweep of the same folder was not refused: exit {second.returncode}, "
             f"{second.stderr!r}")
    print(f"check_sweep: a second sweep of the same folder is refused: {second.stderr.strip()}")
    os.killpg(p.pid, signal.SIGKILL)  # the sweep and its running case
    p.wait()
    if (out / "case_000" / "summary.json").exists():
        fail("case_000 finished before the kill; nothing was resumed")
    stdout = sweep(app, HERE / "sweep" / "interrupted.toml", out, 1, 0)
    if "case_000" not in stdout or "resumed, ok" not in stdout.split("case_000", 1)[1].split("\n")[0]:
        fail("the second sweep did not resume case_000")
    ref = work / "interrupted_reference"
    r = subprocess.run([app, "run", str(out / "scenes" / "case_000.toml"), "--resolution", "80",
                        "--quiet", "--output", str(ref)], env=ENV, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"the reference run failed: {r.stderr}")
    resumed = work / "interrupted_case_000"
    shutil.copytree(out / "case_000", resumed, ignore=shutil.ignore_patterns(*SWEEP_FILES))
    n = same_outputs(ref, resumed)
    print(f"check_sweep: case_000 killed after its first checkpoint and resumed by the sweep: "
          f"{n} files byte-identical to an uninterrupted run")


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    app, work = argv[1], Path(argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    grid(app, work)
    interrupted(app, work)
    print("check_sweep: PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
