#!/usr/bin/env python3
"""Plots the kirsch_hole example: stresses along the x and y axes, SPH against Kirsch.

usage: python3 examples/kirsch_hole.py [RESULTS_DIR]

Reads RESULTS_DIR/kirsch_hole.csv (and kirsch_hole_summary.csv for a and a/dx), written by
build/release/examples/kirsch_hole; RESULTS_DIR defaults to $IKSPH_RESULTS_DIR, else "results".
Writes RESULTS_DIR/kirsch_hole.png (atomically: a temporary name, then os.replace).
Needs python3, numpy and matplotlib (Debian: python3-numpy python3-matplotlib).
"""
import os
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
except ImportError as missing:
    # A python3 ahead of Debian's on PATH (pyenv, a virtual environment) may lack the Debian
    # packages: run again with the system interpreter, which has them.
    system = "/usr/bin/python3"
    if os.path.exists(system) and os.path.realpath(sys.executable) != os.path.realpath(system):
        os.execv(system, [system] + sys.argv)
    sys.exit(f"kirsch_hole.py: {missing}; install python3-numpy and python3-matplotlib")

BAND_DEG = 5.0  # particles within this angle of an axis are plotted on that axis


def kirsch(a, sxx, syy, r, theta):
    """Kirsch closed form, compression positive (as iksph/analytic/kirsch.hpp, no wall pressure)."""
    s = (a / r) ** 2
    mean, dev = (sxx + syy) / 2, (sxx - syy) / 2
    c2 = np.cos(2 * theta)
    srr = mean * (1 - s) + dev * (1 - 4 * s + 3 * s * s) * c2
    stt = mean * (1 + s) - dev * (1 + 3 * s * s) * c2
    return srr, stt


def read_csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return np.atleast_1d(data)


def main():
    if len(sys.argv) > 2 or (len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help")):
        ok = len(sys.argv) == 2
        print(__doc__, file=sys.stdout if ok else sys.stderr)
        return 0 if ok else 2
    results = sys.argv[1] if len(sys.argv) == 2 else os.environ.get("IKSPH_RESULTS_DIR", "results")
    samples_path = os.path.join(results, "kirsch_hole.csv")
    if not os.path.isfile(samples_path):
        sys.exit(f"kirsch_hole.py: {samples_path} not found; "
                 "run build/release/examples/kirsch_hole first")
    d = read_csv(samples_path)
    # Defaults of examples/cases/kirsch_case.hpp, replaced by the summary's values.
    a, res, sxx, syy = 0.05, None, 10.0, 5.0  # m, -, MPa, MPa (compression positive)
    summary_path = os.path.join(results, "kirsch_hole_summary.csv")
    if os.path.isfile(summary_path):
        last = read_csv(summary_path)[-1]  # the finest run, whose samples are in kirsch_hole.csv
        a, res = float(last["radius_m"]), int(last["a_over_dx"])
        sxx, syy = float(last["sxx_pa"]) * 1e-6, float(last["syy_pa"]) * 1e-6

    # The lines below use this script's closed form; check it against the example's own.
    srr_c, stt_c = kirsch(a, sxx * 1e6, syy * 1e6, d["r_m"], d["theta_rad"])
    scale = np.max(np.abs(d["stt_exact_pa"]))
    if max(np.max(np.abs(srr_c - d["srr_exact_pa"])), np.max(np.abs(stt_c - d["stt_exact_pa"]))) \
            > 1e-6 * scale:
        print("kirsch_hole.py: warning: the closed-form lines differ from the CSV's exact columns "
              "(a wall pressure?); the dots are still the SPH values", file=sys.stderr)

    mpa = 1e-6
    err = np.sqrt(
        np.sum((d["srr_pa"] - d["srr_exact_pa"]) ** 2 + (d["stt_pa"] - d["stt_exact_pa"]) ** 2)
        / np.sum(d["srr_exact_pa"] ** 2 + d["stt_exact_pa"] ** 2))

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), sharey=True)
    deg = np.degrees(d["theta_rad"])
    rho = np.linspace(1.0, 4.0, 300)
    for ax, axis_deg in zip(axes, (0.0, 90.0)):
        # Angle to the axis, folded so that theta and theta + 180 deg (same stresses) both count.
        off = np.abs((deg - axis_deg + 90.0) % 180.0 - 90.0)
        sel = off < BAND_DEG
        r = d["r_m"][sel] / a
        srr_x, stt_x = kirsch(1.0, sxx, syy, rho, np.radians(axis_deg))
        ax.plot(rho, stt_x, "-", color="tab:red", lw=1.8, label=r"$\sigma_{\theta\theta}$ Kirsch")
        ax.plot(rho, srr_x, "-", color="tab:blue", lw=1.8, label=r"$\sigma_{rr}$ Kirsch")
        ax.plot(r, d["stt_pa"][sel] * mpa, "o", ms=3.5, color="tab:red", alpha=0.6,
                label=r"$\sigma_{\theta\theta}$ SPH")
        ax.plot(r, d["srr_pa"][sel] * mpa, "s", ms=3.0, color="tab:blue", alpha=0.6,
                label=r"$\sigma_{rr}$ SPH")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_xlim(1.0, 4.0)
        ax.set_xlabel("r / a  (hole radius a = %.0f mm)" % (a * 1e3))
        ax.set_title(r"$\theta$ = %.0f$^\circ$ (particles within %.0f$^\circ$, n = %d)"
                     % (axis_deg, BAND_DEG, int(sel.sum())), fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("stress, MPa (compression positive)")
    axes[1].legend(loc="upper right", fontsize=9)
    res_text = f", a/dx = {res}" if res else ""
    fig.suptitle(f"Kirsch hole, far field {sxx:g} MPa (x) / {syy:g} MPa (y){res_text}: "
                 f"relative L2 error {err:.4f} (tolerance 0.05)")
    fig.tight_layout()

    out = os.path.join(results, "kirsch_hole.png")
    tmp = os.path.join(results, ".kirsch_hole.png.tmp")
    try:
        fig.savefig(tmp, dpi=120, format="png")
        os.replace(tmp, out)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)
    print(f"kirsch_hole.py: wrote {out} (relative L2 error {err:.4f}, {len(d)} samples)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
