#!/usr/bin/env python3
"""Tabulates the per-NF mode report (summary.json "modes", docs/modes.md) of app runs.

    scripts/mode_table.py RESULTS_DIR [RESULTS_DIR ...]

Prints a Markdown table, one row per natural fracture of each run: the HF initiation, when the
HF reached the NF, crossed / arrested, dilated (mean aperture), slipped (slip), the activated
tips in order, offset cracks, branches, the balance failures and the run's stop reason."""
import json
import sys
from pathlib import Path


def mpa(stamp):
    return f"{stamp['pressure_Pa'] / 1e6:.2f}" if stamp and stamp.get("reached") else "-"


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    runs = []
    for d in argv[1:]:  # all read before anything is printed
        path = Path(d) / "summary.json"
        try:
            runs.append(json.loads(path.read_text()))
        except (OSError, json.JSONDecodeError) as e:
            print(f"mode_table: cannot read {path}: {e}", file=sys.stderr)
            return 1
        if "modes" not in runs[-1]:
            print(f"mode_table: {path} has no 'modes' (an app older than issue #16's)",
                  file=sys.stderr)
            return 1
    print("| run | NF | HF init. (MPa) | reached (MPa) | crossed | arrested | dilated (aperture, um) "
          "| slipped (slip, um) | activated tips (MPa) | offset | branches | balance failures | stop | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in runs:
        m = s["modes"]
        for k, nf in enumerate(m["natural"]):
            tips = ", ".join(f"{t['end']} {t['pressure_Pa'] / 1e6:.2f}" for t in nf["activated_tips"]) or "none"
            print(f"| {s['scene']['name']} | {k} | {mpa(m['hf_initiation'])} | {mpa(nf['reached'])} "
                  f"| {'yes ' + mpa(nf['crossed']) if nf['crossed'].get('reached') else 'no'} "
                  f"| {'yes' if nf['arrested'] else 'no'} "
                  f"| {'yes' if nf['dilated'] else 'no'} ({nf['aperture_m'] * 1e6:.0f}) "
                  f"| {'yes' if nf['slipped'] else 'no'} ({nf['slip_m'] * 1e6:.0f}) "
                  f"| {tips} | {len(nf['offset_cracks'])} | {nf['branches']} "
                  f"| {m['balance_failures']} | {s['stop_reason']} | {s['run_time_s']:.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
