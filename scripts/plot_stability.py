#!/usr/bin/env python3
"""Pictures of docs/stability.md from the CSV written by the stability tests.

Usage:
  IKSPH_STABILITY_CSV=/tmp/stab ctest -L stability        # or run iksph_stability_tests
  python3 scripts/plot_stability.py /tmp/stab docs/img/stability

Writes rings.png (the colliding rubber rings with and without artificial stress, snapshots
coloured by sigma_xx), rings_energy.png (E(t)/E(0) of both runs) and, when present,
cfl_sweep.png (energy error against the CFL number) and drift.png (energy of the 10^5-step
free vibration).
"""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else {}


def frames(src, stem):
    files = sorted(glob.glob(os.path.join(src, stem + "_[0-9]*.csv")),
                   key=lambda p: int(p.rsplit("_", 1)[1].split(".")[0]))
    final = os.path.join(src, stem + "_final.csv")
    if os.path.exists(final):
        files.append(final)
    return files


def plot_rings(src, dst):
    stems = [("rings_as", "with artificial stress (Gray et al. 2001)"),
             ("rings_plain", "without artificial stress")]
    stems = [(s, t) for s, t in stems if frames(src, s)]
    if not stems:
        return
    ncol = max(len(frames(src, s)) for s, _ in stems)
    fig, axes = plt.subplots(len(stems), ncol, figsize=(2.6 * ncol, 2.0 * len(stems) + 0.6),
                             squeeze=False, sharex=True, sharey=True)
    lim = 1e6
    for row, (stem, title) in enumerate(stems):
        for col, path in enumerate(frames(src, stem)):
            d = read(path)
            ax = axes[row][col]
            sc = ax.scatter(d["x"], d["y"], c=d["sxx"], s=0.6, cmap="coolwarm", vmin=-lim, vmax=lim)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            label = "final" if path.endswith("final.csv") else "frame " + path.rsplit("_", 1)[1][:-4]
            ax.set_title(label, fontsize=8)
        axes[row][0].set_ylabel(title, fontsize=8)
    fig.colorbar(sc, ax=axes.ravel().tolist(), shrink=0.8, label="sigma_xx, Pa")
    fig.savefig(os.path.join(dst, "rings.png"), dpi=130)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5, 3))
    for stem, title in stems:
        p = os.path.join(src, stem + "_energy.csv")
        if os.path.exists(p):
            d = read(p)
            ax.plot(d["t"] * 1e3, d["energy_ratio"], label=title)
    ax.set_xlabel("t, ms")
    ax.set_ylabel("E(t) / E(0)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(dst, "rings_energy.png"), dpi=130)
    plt.close(fig)


def plot_cfl(src, dst):
    p = os.path.join(src, "cfl_sweep.csv")
    if not os.path.exists(p):
        return
    d = read(p)
    fig, ax = plt.subplots(figsize=(5, 3))
    for corr, name in ((0, "plain SPH"), (1, "with gradient correction")):
        m = d["corrected"] == corr
        ok = m & (d["stopped"] == 0)
        ax.semilogy(d["cfl"][ok], d["max_dev"][ok], "o-", label=name + ": stable")
        st = m & (d["stopped"] == 1)
        ax.semilogy(d["cfl"][st], np.full(st.sum(), 1.0), "x", ms=8, label=name + ": guard stop")
    ax.set_xlabel("C in dt = C h / c_p")
    ax.set_ylabel("max |E - E0| / E0")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(dst, "cfl_sweep.png"), dpi=130)
    plt.close(fig)


def plot_drift(src, dst):
    p = os.path.join(src, "drift.csv")
    if not os.path.exists(p):
        return
    d = read(p)
    fig, ax = plt.subplots(figsize=(5, 3))
    ax.plot(d["step"], d["energy_ratio"] - 1)
    ax.set_xlabel("step")
    ax.set_ylabel("E / E0 - 1")
    fig.tight_layout()
    fig.savefig(os.path.join(dst, "drift.png"), dpi=130)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    src, dst = sys.argv[1], sys.argv[2]
    os.makedirs(dst, exist_ok=True)
    plot_rings(src, dst)
    plot_cfl(src, dst)
    plot_drift(src, dst)


if __name__ == "__main__":
    main()
