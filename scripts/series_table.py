#!/usr/bin/env python3
"""One Markdown table per series of the paper (issue #19 item 5): for each case, what the paper
says, what the crossing criteria predict (../shared/HFNF.md sections 1-3), the paper preset's
loads at 300 x 300 (docs/paper/res300) and the `hydrofrac` sweep's loads and per-NF modes.

    scripts/series_table.py SERIES SWEEP_DIR [--paper DIR]

SERIES is A, B, B15 (series B at sigma_y = 15 MPa) or C; SWEEP_DIR the folder of
scenes/sweeps/series_<SERIES>_hydrofrac.toml (results/series/<...>). A case is read from its own
folder (SWEEP_DIR/case_<k>/summary.json), so a sweep still running is tabulated as far as it
got: a case without summary.json shows the step and pressure of its last history row."""
import argparse
import csv
import json
import sys
from pathlib import Path

A_WORDS = "cracks at all four NF tips; the HF prone to branch"
SERIES = {
    "A": ("sigma_y (MPa)", [
        ("A1", "20", A_WORDS, "HF kinks towards y, may bifurcate; arrest + dilation + activation", "A1"),
        ("A2", "15", A_WORDS, "kinks towards y; arrest + dilation + activation", "A2"),
        ("A3", "10", "four-tip start, no branching", "straight; arrest + dilation + activation", "B2"),
        ("A4", "5", "one tip of each NF, no branching; lowest loads",
         "straight; arrest + dilation; the outer tip first", "A4"),
    ]),
    "B": ("theta (deg)", [
        ("B1", "30", "cracks also on the well's vertical side; branching near the NF",
         "as A3 (no mechanism depends on theta at sigma_x = sigma_y)", "B1"),
        ("B2", "50", "HF initiation peaks; four NF tips, the NF branches", "as A3", "B2"),
        ("B3", "70", "NF tips, no branching", "as A3", "B3"),
        ("B4", "90", "NF tips, no branching", "as A3", "B4"),
    ]),
    "B15": ("theta (deg), sigma_y = 15 MPa", [
        ("B1'", "30", "(not in the paper)", "sigma_n 13.75 MPa: the highest NF initiation", None),
        ("B2'", "50", "(not in the paper; = A2)", "sigma_n 12.07 MPa", "A2"),
        ("B3'", "70", "(not in the paper)", "sigma_n 10.58 MPa", None),
        ("B4'", "90", "(not in the paper)", "sigma_n 10.0 MPa: the lowest NF initiation", None),
    ]),
    "C": ("rate (Pa/step)", [
        ("C1", "100", "loads much smaller; one NF tip", "arrest + dilation + activation", "C1"),
        ("C2", "200", "first rise then fall; four tips, branching", "as C1", "B2"),
        ("C3", "400", "approaching and NF initiation increase dramatically", "as C1", "C3"),
        ("C4", "800", "as C3", "as C1", "C4"),
    ]),
}
LOADS = ("hf_initiation", "approaching", "nf_initiation")


def mpa(stamp):
    return f"{stamp['pressure_Pa'] / 1e6:.2f}" if stamp and stamp.get("reached") else "-"


def loads_text(summary):
    loads = summary["characteristic_loads"]
    return " / ".join(mpa(loads[k]) for k in LOADS)


def nf_text(nf):
    if nf["crossed"].get("reached"):
        word = "crossed"
    else:
        word = "arrested" if nf["arrested"] else ("reached" if nf["reached"].get("reached") else "not reached")
    if nf.get("dilated"):
        word += f", dilated ({nf['aperture_m'] * 1e6:.0f} um)"
    tips = nf.get("activated_tips", [])
    if tips:
        word += ", tips " + " ".join(f"{t['end']} {t['pressure_Pa'] / 1e6:.2f}" for t in tips)
    return word


def hydrofrac_cell(case_dir):
    s = case_dir / "summary.json"
    if s.is_file():
        d = json.loads(s.read_text())
        nfs = d["modes"]["natural"]
        modes = "; ".join(f"NF {k}: {nf_text(nf)}" for k, nf in enumerate(nfs))
        time = f"{d['run_time_s'] / 60:.0f} / {d['cpu_time_s'] / 60:.0f} min"
        return loads_text(d), modes, d["modes"]["balance_failures"], time
    h = case_dir / "pressure_history.csv"
    if h.is_file():
        rows = list(csv.reader(h.read_text().splitlines()))
        if len(rows) > 1:
            return "running", f"at step {rows[-1][0]}, p_l {float(rows[-1][2]) / 1e6:.2f} MPa", "-", "-"
    return "not run", "", "-", "-"


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("series", choices=sorted(SERIES))
    ap.add_argument("sweep_dir", type=Path)
    ap.add_argument("--paper", type=Path, default=Path(__file__).resolve().parent.parent / "docs/paper/res300",
                    help="the paper preset's 300 x 300 results (default docs/paper/res300)")
    a = ap.parse_args(argv[1:])
    label, cases = SERIES[a.series]
    if not a.sweep_dir.is_dir():
        print(f"series_table: {a.sweep_dir} is not a folder", file=sys.stderr)
        return 1
    print(f"| case | {label} | the paper's words | predicted (HFNF.md) | paper preset: HF init. / approaching / "
          "NF init. (MPa) | hydrofrac: HF init. / approaching / NF init. (MPa) | hydrofrac: per-NF modes "
          "| balance failures | wall / CPU |")
    print("|---|---|---|---|---|---|---|---|---|")
    for k, (name, value, words, predicted, paper) in enumerate(cases):
        pp = "-"
        if paper and (a.paper / paper / "summary.json").is_file():
            pp = loads_text(json.loads((a.paper / paper / "summary.json").read_text()))
            if paper != name:
                pp += f" ({paper}'s run)"
        h_loads, h_modes, bal, time = hydrofrac_cell(a.sweep_dir / f"case_{k:03d}")
        print(f"| {name} | {value} | {words} | {predicted} | {pp} | {h_loads} | {h_modes} | {bal} | {time} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
