#!/usr/bin/env python3
"""Charts of an `iksph sweep` (docs/sweeps.md): reads SWEEP_DIR/sweep.json and sweep.csv.

    scripts/plot_sweep.py SWEEP_DIR

Writes into SWEEP_DIR (each to a temporary name, then renamed):
  loads.png       the characteristic loads (HF initiation, approaching, NF initiation, MPa)
                  against the first axis of the sweep, one line per value of the second axis;
  regime_map.png  each case as a cell coloured by its regime (the most telling over its
                  natural fractures: crossed, activated, dilated, arrested, reached, not
                  reached; failed cases black), over the first two axes (one row for a
                  one-axis sweep; one panel per combination of the other axes).
`iksph sweep` runs this script itself unless given --no-plots."""
import csv
import json
import math
import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

# One colour per regime (the test of the map, tests/app/check_sweep.py, looks for these).
REGIME_COLOURS = {
    "crossed": "#d62728",
    "activated": "#ff7f0e",
    "dilated": "#2ca02c",
    "arrested": "#1f77b4",
    "reached": "#9467bd",
    "not reached": "#c7c7c7",
    "failed": "#000000",
}
LOADS = [("hf_initiation_MPa", "HF initiation", "o"), ("approaching_MPa", "approaching", "s"),
         ("nf_initiation_MPa", "NF initiation", "^")]


def save(fig, path):
    tmp = path.with_name(path.name + ".tmp")
    fig.savefig(tmp, format="png", dpi=120)
    plt.close(fig)
    os.replace(tmp, path)


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def value_key(text):
    """Orders axis values: numbers by value, others as text."""
    v = as_number(text)
    return (0, v, "") if v is not None else (1, 0.0, text)


def tick(text):
    """An axis value as a tick label: large and small numbers in engineering form (15e6)."""
    v = as_number(text)
    if v is None or v == 0 or 1e-3 <= abs(v) < 1e4:
        return text
    e = 3 * int(math.floor(math.log10(abs(v)) / 3))
    return f"{v / 10 ** e:g}e{e}"


def axis_label(axis):
    return " = ".join(axis["fields"]) if len(axis["fields"]) > 1 else axis["fields"][0]


def plot_loads(rows, axes, out):
    a0 = axes[0]["fields"][0]
    a1 = axes[1]["fields"][0] if len(axes) > 1 else None
    xs = sorted({r[a0] for r in rows}, key=value_key)
    numeric = all(as_number(x) is not None for x in xs)
    pos = {x: (as_number(x) if numeric else i) for i, x in enumerate(xs)}
    groups = sorted({r[a1] for r in rows}, key=value_key) if a1 else [None]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    drawn = False
    for gi, g in enumerate(groups):
        sel = [r for r in rows if a1 is None or r[a1] == g]
        for col, name, marker in LOADS:
            pts = sorted((pos[r[a0]], float(r[col])) for r in sel if r["status"] == "ok" and r[col])
            if not pts:
                continue
            drawn = True
            label = name if a1 is None else f"{name}, {a1} = {tick(g)}"
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker,
                    color=colours[gi % len(colours)],
                    linestyle=["-", "--", ":"][[c for c, _, _ in LOADS].index(col)], label=label)
    if not numeric:
        ax.set_xticks(range(len(xs)), [tick(x) for x in xs])
    ax.set_xlabel(axis_label(axes[0]))
    ax.set_ylabel("water pressure (MPa)")
    ax.set_title("characteristic loads")
    ax.grid(alpha=0.3)
    if drawn:
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, "no characteristic load reached", ha="center", transform=ax.transAxes)
    fig.tight_layout()
    save(fig, out)


def plot_regimes(rows, axes, out):
    a0 = axes[0]["fields"][0]
    a1 = axes[1]["fields"][0] if len(axes) > 1 else None
    rest = [a["fields"][0] for a in axes[2:]]
    xs = sorted({r[a0] for r in rows}, key=value_key)
    ys = sorted({r[a1] for r in rows}, key=value_key) if a1 else [""]
    panels = sorted({tuple(r[f] for f in rest) for r in rows},
                    key=lambda t: [value_key(v) for v in t])[:16]
    n = len(panels)
    cols = min(n, 4)
    nrows = (n + cols - 1) // cols
    fig, axs = plt.subplots(nrows, cols, squeeze=False,
                            figsize=(max(4.5, 1.1 * len(xs) + 2.5) * cols,
                                     (max(2.2, 0.8 * len(ys) + 1.6)) * nrows + 0.6))
    present = set()
    for k, panel in enumerate(panels):
        ax = axs[k // cols][k % cols]
        for r in rows:
            if tuple(r[f] for f in rest) != panel:
                continue
            regime = r["regime"] or ("failed" if r["status"] != "ok" else "not reached")
            present.add(regime)
            i, j = xs.index(r[a0]), ys.index(r[a1]) if a1 else 0
            ax.add_patch(plt.Rectangle((i - 0.5, j - 0.5), 1, 1,
                                       color=REGIME_COLOURS.get(regime, "#ffffff"), linewidth=0))
            nf = r.get("nf_initiation_MPa", "")
            text = regime + (f"\n{float(nf):.1f} MPa" if nf else "")
            ax.text(i, j, text, ha="center", va="center", fontsize=7,
                    color="white" if regime in ("failed", "crossed", "arrested") else "black")
        ax.set_xlim(-0.5, len(xs) - 0.5)
        ax.set_ylim(-0.5, len(ys) - 0.5)
        ax.set_xticks(range(len(xs)), [tick(x) for x in xs], fontsize=8)
        ax.set_yticks(range(len(ys)), [tick(y) for y in ys] if a1 else [], fontsize=8)
        ax.set_xlabel(axis_label(axes[0]))
        if a1:
            ax.set_ylabel(axis_label(axes[1]))
        if rest:
            ax.set_title(", ".join(f"{f} = {v}" for f, v in zip(rest, panel)), fontsize=8)
    for k in range(n, nrows * cols):
        axs[k // cols][k % cols].axis("off")
    handles = [Patch(color=REGIME_COLOURS[g], label=g) for g in REGIME_COLOURS if g in present]
    fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    save(fig, out)


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    d = Path(argv[1])
    try:
        meta = json.loads((d / "sweep.json").read_text())
        with open(d / "sweep.csv", newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, json.JSONDecodeError, csv.Error) as e:
        print(f"plot_sweep: cannot read the sweep in {d}: {e}", file=sys.stderr)
        return 1
    axes = meta.get("axes", [])
    if not axes or not rows:
        print(f"plot_sweep: {d}: the sweep has no axes or no cases", file=sys.stderr)
        return 1
    plot_loads(rows, axes, d / "loads.png")
    plot_regimes(rows, axes, d / "regime_map.png")
    print(f"plot_sweep: {d / 'loads.png'}, {d / 'regime_map.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
