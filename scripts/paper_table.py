#!/usr/bin/env python3
"""Markdown table of the paper cases' results from the summary.json files of an app run set.

    python3 scripts/paper_table.py docs/paper/res60

One row per case (sorted by name): series value, particles, steps, wall and CPU time, the three
characteristic loads (MPa, '-' if not reached) and the interaction modes flagged.
"""
import json
import os
import sys


def load(folder):
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def mpa(entry):
    return f"{entry['pressure_Pa'] / 1e6:.2f}" if entry.get("reached") else "-"


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = argv[1]
    names = sorted(d for d in os.listdir(root) if os.path.isfile(os.path.join(root, d, "summary.json")))
    if not names:
        print(f"paper_table.py: no summary.json under {root}", file=sys.stderr)
        return 1
    print("| case | series value | particles | steps | wall s | CPU s | HF initiation MPa | "
          "approaching MPa | NF initiation MPa | modes flagged |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n in names:
        s = load(os.path.join(root, n))
        sc, cl = s["scene"], s["characteristic_loads"]
        var = sc.get("series_variable", "")
        val = f"{var} = {sc.get('series_value', 0):g}" if var else "-"
        modes = ", ".join(k for k, v in sorted(s.get("interaction_modes", {}).items()) if v) or "-"
        print(f"| {n} | {val} | {s['particles']} | {s.get('steps', '-')} | {s['run_time_s']:.0f} | "
              f"{s['cpu_time_s']:.0f} | {mpa(cl['hf_initiation'])} | {mpa(cl['approaching'])} | "
              f"{mpa(cl['nf_initiation'])} | {modes} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
