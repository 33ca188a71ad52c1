#!/usr/bin/env python3
"""Pictures of iksph app runs (matplotlib; Debian: python3-matplotlib, python3-numpy).

Per results folder (written by `iksph run`), into that folder:
  crack_pattern.png         intact rock as a flat background, damaged and water particles
                            drawn over it, the natural fractures of the scene as lines (as the
                            paper's Figs. 8, 10, 12);
  max_principal_stress.png  the maximum principal stress field (tension positive, MPa; a
                            diverging map centred at zero);
  pressure_history.png      water pressure against step, with the characteristic loads;
  volumes.png               under volume control: the pumped volume, the network's and the
                            fluid's growth since the pump started.
Per series (e.g. A1-A4), with --chart FILE: the characteristic loads (HF initiation,
approaching, NF initiation) against the series variable (as the paper's Figs. 9, 11, 13),
read from each folder's summary.json (scene.series_value, scene.series_variable).

    python3 scripts/plot_run.py results/B2
    python3 scripts/plot_run.py --chart results/series_A.png results/A1 results/A2 results/A3 results/A4

A case whose scene is the same as another's but for its [scene] labels (A3, B2 and C2 are
METHOD.md's base case) can stand in on a chart: `--stand-in results/B2 scenes/paper/C2.toml`
draws B2's loads under C2's name and series value, after checking that every table of the
run's scene.toml other than [scene] equals that of C2.toml.

Every picture is written to a temporary name, then renamed.
"""
import argparse
import json
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STATE_COLOURS = ["#c8b89a", "#d62728", "#1f5fbf"]  # solid (rock), damaged, water
STATE_NAMES = ["solid", "damaged", "water"]
LOADS = [("hf_initiation", "HF initiation", "o-"), ("approaching", "approaching", "s-"),
         ("nf_initiation", "NF initiation", "^-")]


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=150)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def read_summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")


# Markers a little wider than the spacing overlap their neighbours: a lattice of exactly
# spacing-wide squares shows the gaps between them as a moire of white lines at 300 x 300.
OVERLAP = 1.4


def marker_size(ax, fig, dx, width, overlap=OVERLAP):
    """Scatter size (points^2) of a square marker `overlap` particle spacings wide."""
    ax_width_in = fig.get_size_inches()[0] * ax.get_position().width
    side_pt = 72.0 * ax_width_in * overlap * dx / width
    return max(side_pt ** 2, 0.05)


def natural_fractures(folder):
    """The natural fractures of the run's scene.toml as ((x0, y0), (x1, y1)) segments."""
    try:
        with open(os.path.join(folder, "scene.toml"), "rb") as f:
            scene = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError):
        return []
    out = []
    for fr in scene.get("fractures", []):
        if fr.get("kind") != "natural":
            continue
        if "from" in fr and "to" in fr:
            out.append((tuple(fr["from"]), tuple(fr["to"])))
        elif "centre" in fr and "length" in fr and "angle" in fr:
            c, h, t = fr["centre"], fr["length"] / 2, np.radians(fr["angle"])
            d = (h * np.cos(t), h * np.sin(t))
            out.append(((c[0] - d[0], c[1] - d[1]), (c[0] + d[0], c[1] + d[1])))
    return out


def particle_axes(summary, title):
    fig, ax = plt.subplots(figsize=(7.0, 6.0))
    fig.subplots_adjust(left=0.1, right=0.78, bottom=0.1, top=0.9)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    sc = summary["scene"]
    ax.set_title(f"{sc['name']}: {title}\n{sc['description']}", fontsize=9)
    return fig, ax


def plot_run(folder):
    summary = read_summary(folder)
    sc = summary["scene"]
    parts = read_csv(os.path.join(folder, "particles_final.csv"))
    x, y, state = parts["x_m"], parts["y_m"], parts["state"].astype(int)
    width = float(np.ptp(x)) + sc["dx_m"]
    written = []

    fig, ax = particle_axes(summary, f"crack pattern at step {summary['steps']}, "
                                     f"p_l = {summary['final_water_pressure_Pa'] / 1e6:.2f} MPa")
    s = marker_size(ax, fig, sc["dx_m"], width)
    half = sc["dx_m"] / 2
    solid = state == 0
    # Intact rock: one flat rectangle over the particles' extent (no lattice to alias), with the
    # intact particles' count in the legend; the failed ones drawn over it.
    ax.add_patch(plt.Rectangle((x.min() - half, y.min() - half), np.ptp(x) + 2 * half,
                               np.ptp(y) + 2 * half, facecolor=STATE_COLOURS[0], edgecolor="none",
                               label=f"{STATE_NAMES[0]} ({int(solid.sum())})", zorder=0))
    for k in (1, 2):
        m = state == k
        ax.scatter(x[m], y[m], s=s, marker="s", c=STATE_COLOURS[k], linewidths=0, zorder=2,
                   label=f"{STATE_NAMES[k]} ({int(m.sum())})")
    for k, (a, b) in enumerate(natural_fractures(folder)):
        ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="#303030", lw=0.8, zorder=3,
                label="natural fracture (scene)" if k == 0 else None)
    ax.autoscale_view()
    ax.legend(loc="upper right", fontsize=8, markerscale=max(1.0, 6 / np.sqrt(s)))
    written.append(save(fig, os.path.join(folder, "crack_pattern.png")))

    s1 = parts["max_principal_stress_Pa"] / 1e6
    fig, ax = particle_axes(summary, "maximum principal stress s1 (tension positive, with sigma_zz)")
    solid = state == 0
    lo, hi = (np.percentile(s1[solid], [0.5, 99.5]) if solid.any() else (-1.0, 1.0))
    if max(abs(lo), abs(hi)) < 1e-9:
        lo, hi = -1.0, 1.0
    # Centred at zero: white is s1 = 0, red tension, blue compression. Each side spans its own
    # range when the field holds both; a one-signed field spans +-its largest magnitude.
    norm = (mcolors.TwoSlopeNorm(vmin=lo, vcenter=0.0, vmax=hi) if lo < 0 < hi
            else mcolors.CenteredNorm(vcenter=0.0, halfrange=max(abs(lo), abs(hi))))
    ax.scatter(x[~solid], y[~solid], s=s, marker="s", c="#808080", linewidths=0,
               label="damaged or water")
    art = ax.scatter(x[solid], y[solid], s=s, marker="s", c=s1[solid], cmap="RdBu_r", norm=norm,
                     linewidths=0)
    cax = fig.add_axes([0.81, 0.1, 0.025, 0.8])
    fig.colorbar(art, cax=cax, extend="both").set_label("s1 (MPa)", labelpad=2)
    if (~solid).any():
        ax.legend(loc="upper right", fontsize=8)
    written.append(save(fig, os.path.join(folder, "max_principal_stress.png")))

    hist = read_csv(os.path.join(folder, "pressure_history.csv"))
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    ax.plot(hist["step"], hist["water_pressure_Pa"] / 1e6, "k-", lw=1, label="water pressure")
    for key, name, style in LOADS:
        load = summary["characteristic_loads"][key]
        if load["reached"]:
            ax.plot([load["step"]], [load["pressure_Pa"] / 1e6], style[0], label=name)
    ax.set_xlabel("step")
    ax.set_ylabel("p_l (MPa)")
    ax.set_title(f"{sc['name']}: water pressure and characteristic loads", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    written.append(save(fig, os.path.join(folder, "pressure_history.png")))

    if "injected_volume_m2" in (hist.dtype.names or ()):  # loading.control = "volume" (docs/fluid.md)
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        cavity = summary.get("fluid", {}).get("initial_fluid_m2", 0.0)
        ax.plot(hist["step"], hist["injected_volume_m2"] * 1e6, "b-", lw=1, label="pumped")
        ax.plot(hist["step"], (hist["network_volume_m2"] - cavity) * 1e6, "k--", lw=1,
                label="network growth (cavity + cracks - start)")
        ax.plot(hist["step"], (hist["fluid_volume_m2"] - cavity) * 1e6, "r:", lw=1.2,
                label="fluid volume growth")
        ax.set_xlabel("step")
        ax.set_ylabel("volume (mm^2 per m of thickness)")
        ax.set_title(f"{sc['name']}: the pump's fluid balance", fontsize=9)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        written.append(save(fig, os.path.join(folder, "volumes.png")))
    return written


def stand_in_summary(folder, scene_file):
    """The folder's summary with the [scene] labels of scene_file; the scenes must be the same
    model (every table but [scene] equal), else ValueError."""
    with open(os.path.join(folder, "scene.toml"), "rb") as f:
        ran = tomllib.load(f)
    with open(scene_file, "rb") as f:
        other = tomllib.load(f)
    keys = sorted(k for k in set(ran) | set(other) if k != "scene" and ran.get(k) != other.get(k))
    if keys:
        raise ValueError(f"{scene_file} is not the scene run in {folder}: "
                         f"tables {', '.join(keys)} differ")
    summary = read_summary(folder)
    sc = dict(summary["scene"])
    for key in ("name", "series", "series_variable", "series_value"):
        if key in other["scene"]:
            sc[key] = other["scene"][key]
    summary["scene"] = sc
    return summary


def plot_chart(path, folders, stand_ins=()):
    rows = []
    summaries = [read_summary(folder) for folder in folders]
    summaries += [stand_in_summary(folder, scene) for folder, scene in stand_ins]
    for summary in summaries:
        sc = summary["scene"]
        rows.append((sc["series_value"], sc, summary["characteristic_loads"]))
    rows.sort(key=lambda r: r[0])
    series = {r[1]["series"] for r in rows}
    variable = {r[1]["series_variable"] for r in rows}
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    xs = [r[0] for r in rows]
    for key, name, style in LOADS:
        ys = [r[2][key]["pressure_Pa"] / 1e6 if r[2][key]["reached"] else np.nan for r in rows]
        ax.plot(xs, ys, style, label=name)
    for xv, sc, _ in rows:
        ax.annotate(sc["name"], (xv, ax.get_ylim()[0]), textcoords="offset points",
                    xytext=(0, 4), ha="center", fontsize=7)
    ax.set_xlabel(", ".join(sorted(variable)) or "series value")
    ax.set_ylabel("water pressure (MPa)")
    ax.set_title("characteristic loads, series " + ", ".join(sorted(s or "?" for s in series)),
                 fontsize=9)
    ax.set_xticks(xs)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return save(fig, path)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folders", nargs="+", help="results folders written by `iksph run`")
    p.add_argument("--chart", metavar="FILE.png",
                   help="also draw the characteristic-load chart of these folders (a series)")
    p.add_argument("--stand-in", nargs=2, action="append", default=[],
                   metavar=("FOLDER", "SCENE.toml"),
                   help="on the chart, FOLDER's loads under SCENE's name and series labels "
                        "(the two scenes must differ only in [scene])")
    p.add_argument("--chart-only", action="store_true",
                   help="draw only the chart, not each folder's pictures")
    args = p.parse_args(argv)
    for folder in args.folders:
        if not os.path.isfile(os.path.join(folder, "summary.json")):
            p.error(f"{folder}: no summary.json (not a finished `iksph run` results folder)")
    if args.stand_in and not args.chart:
        p.error("--stand-in applies to a --chart")
    if not args.chart_only:
        for folder in args.folders:
            for path in plot_run(folder):
                print(path)
    if args.chart:
        try:
            print(plot_chart(args.chart, args.folders, args.stand_in))
        except (ValueError, OSError) as e:
            p.error(str(e))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
