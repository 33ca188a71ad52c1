#!/usr/bin/env python3
"""Breakdown of a ring well through the app (issue #15 item 3): runs `iksph run` on each scene
(tests/app/breakdown/*.toml: a ring well, Rankine, moving ghosts, damped, the Kirsch field as
initial and boundary stress, p_l ramped from 0) and compares the water pressure at the first
failure event with two closed forms, printing both:

  P_b(a)  = 3 S_min - S_max + sigma_t   Hubbert-Willis at the wall r = a (the target);
  P_b(r1) = (sigma_t + C(r1)) / s1      the Kirsch hoop stress reaching sigma_t at the first
            ring r1 = a + dx/2 on the S_max axis, s1 = (a / r1)^2,
            C(r) = (S_max + S_min)/2 (1 + s) - (S_max - S_min)/2 (1 + 3 s^2), s = (a/r)^2.

Asserted (exit status 1 otherwise): the first failure is tensile, on the first ring
(r < a + dx), on the S_max axis (within half a ring spacing) when S_max > S_min, and within
TOLERANCE of the target closed form:
  --target wall (default): the scenes as they are (`criterion_at = "wall"`: the first ring is
    judged on its stress extrapolated half a spacing to the wall, fracture/surface_extrapolated.hpp),
    against Hubbert-Willis at the wall, P_b(a) (issue #15);
  --target row: a copy of each scene with `criterion_at = "particle"` (the local criterion at the
    first ring's own position), against P_b(r1).
docs/validation.md has the figures of both.

Usage: run_breakdown.py IKSPH WORKDIR [--resolution N] [--target wall|row] SCENE...
"""
import csv
import math
import re
import subprocess
import sys
import tomllib
from pathlib import Path

TOLERANCE = 0.05


def closed_forms(sc, dx):
    smax = max(sc["confining"]["sigma_x"], sc["confining"]["sigma_y"])
    smin = min(sc["confining"]["sigma_x"], sc["confining"]["sigma_y"])
    st = sc["material"]["tensile_strength"]
    a = sc["wells"][0]["radius"]
    r1 = a + dx / 2
    s = (a / r1) ** 2
    c = (smax + smin) / 2 * (1 + s) - (smax - smin) / 2 * (1 + 3 * s * s)
    return 3 * smin - smax + st, (st + c) / s, smax, smin, a


def main():
    args = sys.argv[1:]
    if len(args) < 3:
        print(__doc__)
        return 2
    app, work = args[0], Path(args[1])
    rest = args[2:]
    resolution, target_name = None, "wall"
    while rest and rest[0] in ("--resolution", "--target"):
        if rest[0] == "--resolution":
            resolution = int(rest[1])
        else:
            target_name = rest[1]
            if target_name not in ("wall", "row"):
                print(f"run_breakdown.py: --target must be wall or row, not {target_name}")
                return 2
        rest = rest[2:]
    scenes = rest
    work.mkdir(parents=True, exist_ok=True)
    failures = []
    for scene in scenes:
        text = Path(scene).read_text()
        if target_name == "row":  # judge the first ring at its own position
            text = re.sub(r'(?m)^criterion_at\s*=\s*"wall"', 'criterion_at = "particle"', text)
            scene = str(work / f"{Path(scene).stem}_particle.toml")
            Path(scene).write_text(text)
        sc = tomllib.loads(text)
        n = resolution or sc["domain"]["resolution"]
        width = sc["domain"]["upper"][0] - sc["domain"]["lower"][0]
        dx = width / n
        pw, pr, smax, smin, a = closed_forms(sc, dx)
        out = work / f"{Path(scene).stem}_res{n}"
        cmd = [app, "run", scene, "--quiet", "--output", str(out)]
        if resolution:
            cmd += ["--resolution", str(resolution)]
        run = subprocess.run(cmd, capture_output=True, text=True)
        line = run.stdout.strip().splitlines()[-1] if run.stdout.strip() else ""
        name = f"{Path(scene).stem} a/dx={a / dx:.0f}"
        if run.returncode != 0:
            failures.append(f"{name}: iksph exited {run.returncode}: {run.stderr.strip()}")
            continue
        with open(out / "events.csv") as f:
            events = [e for e in csv.DictReader(f) if e["kind"] != "wetted"]
        if not events:
            failures.append(f"{name}: no failure before max_steps ({line})")
            continue
        first = events[0]
        p = float(first["water_pressure_Pa"])
        x, y = float(first["x_m"]), float(first["y_m"])
        r = math.hypot(x, y)
        # Angle from the S_max axis, folded into [0, 90] deg.
        ax, ay = (abs(x), abs(y)) if sc["confining"]["sigma_x"] >= sc["confining"]["sigma_y"] \
            else (abs(y), abs(x))
        angle = math.degrees(math.atan2(ay, ax))
        same_step = sum(1 for e in events if e["step"] == first["step"])
        print(f"breakdown app rings S = ({smax / 1e6:4.1f}, {smin / 1e6:4.1f}) MPa, a/dx = "
              f"{a / dx:4.1f}: P_b(a) {pw / 1e6:.2f}, P_b(r1) {pr / 1e6:.2f} MPa | SPH "
              f"{p / 1e6:.2f} MPa ({first['kind']}, step {first['step']}, r = a + "
              f"{(r - a) / dx:.2f} dx, {angle:.1f} deg, {same_step} at once): "
              f"{100 * (p / pw - 1):+.2f}% vs P_b(a), {100 * (p / pr - 1):+.2f}% vs P_b(r1) | "
              f"{line.split(';')[0]}", flush=True)
        target = pr if target_name == "row" else pw
        if first["kind"] != "tensile":
            failures.append(f"{name}: the first failure is {first['kind']}, not tensile")
        if not r < a + dx:
            failures.append(f"{name}: the first failure is at r = a + {(r - a) / dx:.2f} dx, "
                            "not on the first ring")
        if smax > smin and not angle < math.degrees(0.5 * dx / a):
            failures.append(f"{name}: the first failure is {angle:.1f} deg off the S_max axis")
        if not abs(p / target - 1) < TOLERANCE:
            failures.append(f"{name}: SPH {p / 1e6:.2f} MPa is {100 * (p / target - 1):+.2f}% "
                            f"off P_b({'r1' if target_name == 'row' else 'a'}) = "
                            f"{target / 1e6:.2f} MPa (tolerance {100 * TOLERANCE:.0f}%)")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
