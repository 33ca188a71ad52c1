"""The crack pattern of a 300 x 300 run shows the rock as a flat background (issue #19 item 3).

    python3 check_moire.py APP SCENE WORK

Runs SCENE (a paper case at its 300 x 300) for 3 steps without VTU frames, draws it with
scripts/plot_run.py, and reads crack_pattern.png back: in a window of the rock away from the
well and the fractures no pixel may be white (a lattice of spacing-wide square markers leaves a
moire of white lines between them: 10-20% of such a window), and the rock's colour must be the
one plot_run.py gives intact rock. Exit status 0 when it holds.
"""
import os
import shutil
import subprocess
import sys

import matplotlib.image as mpimg
import numpy as np

ROCK = np.array([0xC8, 0xB8, 0x9A]) / 255.0  # plot_run.py STATE_COLOURS[0]


def main():
    app, scene, work = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    with open(scene) as f:
        text = f.read()
    short = os.path.join(work, "short.toml")
    lines = []
    for line in text.splitlines():
        if line.startswith("max_steps ="):
            line = "max_steps = 3"
        elif line.startswith("vtu_every ="):
            line = "vtu = false"
        lines.append(line)
    with open(short, "w") as f:
        f.write("\n".join(lines) + "\n")
    out = os.path.join(work, "run")
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    r = subprocess.run([app, "run", short, "--quiet", "--output", out], env=env,
                       capture_output=True, text=True)
    if r.returncode != 0:
        print("FAIL: the run failed:", r.stdout, r.stderr)
        return 1
    script = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "plot_run.py")
    r = subprocess.run([sys.executable, script, out], capture_output=True, text=True)
    if r.returncode != 0:
        print("FAIL: plot_run.py failed:", r.stdout, r.stderr)
        return 1
    img = mpimg.imread(os.path.join(out, "crack_pattern.png"))[:, :, :3]
    h, w = img.shape[:2]
    # The axes span x in [0.1, 0.78] and y in [0.1, 0.9] of the figure (plot_run.py); the plate
    # fills their height. A window in its upper left quarter: rock only (the well, the HFs and
    # the NFs lie within 0.35 m of the centre).
    x0, x1 = int(w * 0.20), int(w * 0.30)
    y0, y1 = int(h * 0.18), int(h * 0.28)
    win = img[y0:y1, x0:x1]
    white = np.all(win > 0.97, axis=2).mean()
    rock = np.all(np.abs(win - ROCK) < 0.02, axis=2).mean()
    print(f"crack_pattern.png {w} x {h}: window of {win.shape[1]} x {win.shape[0]} px, "
          f"{100 * white:.2f}% white, {100 * rock:.2f}% rock colour")
    if white > 0.0 or rock < 0.99:
        print("FAIL: the rock is not a flat background (moire)")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
