#!/usr/bin/env python3
"""Checkpoint and resume of the app (issue #19 items 1 and 4).

    check_resume.py APP QUICK_SCENE WORK
    check_resume.py --write-failure APP QUICK_SCENE WORK

Runs the quick HF-NF scene at 80 x 80 with a checkpoint every 0.25 s, once uninterrupted, and
three times killed with SIGKILL at a quarter, a half and three quarters of its wall time, each then
resumed with `iksph resume`. Every file of each resumed run must be byte-identical to the
uninterrupted run's, except summary.json's wall and CPU times (compared with those keys removed).
Then: a resume of a finished run does nothing; a resume after the scene file changed is refused,
naming the scene.

--write-failure: the same scene without VTU frames, checkpointed every 0.1 s, run with a file
size limit (RLIMIT_FSIZE, SIGXFSZ ignored: writes beyond it fail as on a full disk) a little
above its checkpoint before HF initiation, so that a checkpoint written after the first failures
fails. The run must stop with exit status 2 and one line naming the file, leave no temporary or
final file, and keep its last whole checkpoint: resumed without the limit, its files must be
byte-identical to an uninterrupted run's. Exit status 0 when all of it holds."""
import json
import os
import resource
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

TIMING_KEYS = ("run_time_s", "cpu_time_s", "ns_per_particle_step")


def fail(msg):
    print(f"check_resume: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def files_of(d):
    return sorted(p.relative_to(d).as_posix() for p in Path(d).rglob("*") if p.is_file())


def same_outputs(a, b):
    fa, fb = files_of(a), files_of(b)
    if fa != fb:
        fail(f"{b}: files {sorted(set(fa) ^ set(fb))} differ from {a}'s")
    for name in fa:
        x, y = (Path(a) / name).read_bytes(), (Path(b) / name).read_bytes()
        if name == "summary.json":
            sx, sy = json.loads(x), json.loads(y)
            for k in TIMING_KEYS:
                sx.pop(k, None), sy.pop(k, None)
            if sx != sy:
                fail(f"{b}/summary.json differs from {a}'s beyond the timing keys")
        elif x != y:
            fail(f"{b}/{name} differs from {a}/{name}")
    return len(fa)


ENV = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")


def set_up(app, quick, work, name, output_keys):
    """A fresh WORK with QUICK's scene as WORK/name, `output_keys` added to its [output]; runs it
    uninterrupted into WORK/full. Returns the run command (without its folder) and the wall time."""
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    text = quick.read_text()
    if "[output]\n" not in text:
        fail(f"{quick} has no [output] table")
    scene = work / name
    scene.write_text(text.replace("[output]\n", "[output]\n" + output_keys, 1))
    run = [app, "run", str(scene), "--resolution", "80", "--quiet", "--output"]
    t0 = time.monotonic()
    r = subprocess.run(run + [str(work / "full")], env=ENV, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if r.returncode != 0:
        fail(f"the uninterrupted run failed ({r.returncode}): {r.stderr}")
    return run, wall


def start_and_kill(cmd, delay):
    """Starts cmd, SIGKILLs it after `delay` s; False when it had ended before."""
    p = subprocess.Popen(cmd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(delay)
    if p.poll() is not None:
        return False
    p.send_signal(signal.SIGKILL)
    p.wait()
    return True


def write_failure(app, quick, work):
    run, wall = set_up(app, quick, work, "nofail.toml", "checkpoint_every = 0.1  # s\nvtu = false\n")
    # The size of a checkpoint before HF initiation (the event log still empty).
    probe = work / "probe"
    start_and_kill(run + [str(probe)], 0.3 * wall)
    cps = [probe / n for n in ("checkpoint.bin", "checkpoint.prev.bin") if (probe / n).exists()]
    if not cps:
        fail("the probe run wrote no checkpoint in 0.3 of the run's wall time")
    limit = max(c.stat().st_size for c in cps) + 4096

    def limited():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    d = work / "limited"
    r = subprocess.run(run + [str(d)], env=ENV, capture_output=True, text=True,
                       preexec_fn=limited)
    lines = r.stderr.strip().splitlines()
    if r.returncode != 2 or len(lines) != 1 or "cannot write" not in lines[0]:
        fail(f"with files limited to {limit} bytes: rc {r.returncode} (want 2), stderr {r.stderr!r}"
             " (want one line naming the file)")
    left = files_of(d)
    stray = [f for f in left if f.endswith(".tmp") or f in ("summary.json", "events.csv",
                                                            "pressure_history.csv")]
    if stray:
        fail(f"the failed run left {stray}")
    if not any(f.startswith("checkpoint") for f in left):
        fail(f"the failed run kept no checkpoint: {left}")
    print(f"files limited to {limit} bytes: exit 2, {lines[0]}; kept {left}")
    r = subprocess.run([app, "resume", str(d), "--quiet"], env=ENV, capture_output=True,
                       text=True)
    m = re.search(r"resumed from the checkpoint at step (\d+)", r.stdout)
    if r.returncode != 0 or not m:
        fail(f"resume after the write failure: rc {r.returncode}, {r.stdout!r} {r.stderr!r}")
    n = same_outputs(work / "full", d)
    print(f"{m.group(0)}: {n} files identical to the uninterrupted run's")
    print("check_resume --write-failure: ok")
    return 0


def main(argv):
    if len(argv) == 5 and argv[1] == "--write-failure":
        return write_failure(argv[2], Path(argv[3]), Path(argv[4]))
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    app, quick, work = argv[1], Path(argv[2]), Path(argv[3])
    run, wall = set_up(app, quick, work, "resume.toml", "checkpoint_every = 0.25  # s\n")
    print(f"uninterrupted run: {wall:.1f} s wall")

    used = 0
    for k, frac in enumerate((0.25, 0.5, 0.75)):
        d = work / f"killed{k}"
        delay = frac * wall
        for _ in range(4):  # a run faster than the uninterrupted one: kill it sooner
            shutil.rmtree(d, ignore_errors=True)
            if start_and_kill(run + [str(d)], delay):
                break
            delay /= 2
        else:
            fail(f"run {k} ended before every kill (last at {delay:.2f} s)")
        had = (d / "checkpoint.bin").exists() or (d / "checkpoint.prev.bin").exists()
        used += had
        r = subprocess.run([app, "resume", str(d), "--quiet"], env=ENV, capture_output=True,
                           text=True)
        if r.returncode != 0:
            fail(f"resume {k} failed ({r.returncode}): {r.stderr}")
        m = re.search(r"resumed from the checkpoint at step (\d+)", r.stdout)
        if had and not (m and int(m.group(1)) > 0):
            fail(f"resume {k}: a checkpoint was there, but the run did not continue from it: "
                 f"{r.stdout!r}")
        n = same_outputs(work / "full", d)
        print(f"killed at {delay:.1f} s ({m.group(0) if had else 'no checkpoint yet'}),"
              f" resumed: {n} files identical")
    if used < 2:
        fail(f"only {used} of 3 kills came after a checkpoint: the test did not test restoring")

    r = subprocess.run([app, "resume", str(work / "full")], env=ENV, capture_output=True,
                       text=True)
    if r.returncode != 0 or "nothing to resume" not in r.stdout:
        fail(f"resuming a finished run: rc {r.returncode}, {r.stdout} {r.stderr}")

    changed = work / "changed.toml"
    shutil.copy(work / "resume.toml", changed)
    d = work / "changed"
    start_and_kill([app, "run", str(changed), "--resolution", "80", "--quiet", "--output", str(d)],
                   0.5 * wall)
    changed.write_text(changed.read_text() + "\n# edited\n")
    r = subprocess.run([app, "resume", str(d)], env=ENV, capture_output=True, text=True)
    if r.returncode != 1 or "changed.toml' has changed" not in r.stderr:
        fail(f"a resume after the scene changed: rc {r.returncode}, stderr {r.stderr!r}")
    print("a changed scene is refused:", r.stderr.strip())
    print("check_resume: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
