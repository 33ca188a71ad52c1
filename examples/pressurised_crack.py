#!/usr/bin/env python3
"""Plot the crack opening of pressurised_crack against Sneddon's profile.

Reads pressurised_crack_opening.csv (written by the pressurised_crack example) from
$IKSPH_RESULTS_DIR (default "results") and writes pressurised_crack.png next to it: one panel
per pair rule, the SPH jump u_y(y = +dx) - u_y(y = -dx) for each resolution, Sneddon's w(x) and
the exact jump of the Westergaard field at y = +-dx.

    python3 examples/pressurised_crack.py [results_dir]
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    folder = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("IKSPH_RESULTS_DIR") or "results"
    path = os.path.join(folder, "pressurised_crack_opening.csv")
    try:
        with open(path, newline="") as f:
            rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    except OSError as e:
        print(f"pressurised_crack.py: cannot read {path}: {e}", file=sys.stderr)
        return 1
    if not rows:
        print(f"pressurised_crack.py: {path} has no rows", file=sys.stderr)
        return 1
    names = {0: "paper pair rule", 1: "shielded pair rule", 2: "moving ghosts + shielding"}
    rules = sorted({int(r["rule"]) for r in rows})
    fig, axes = plt.subplots(1, len(rules), figsize=(6 * len(rules), 4.2), sharey=True, squeeze=False)
    for ax, rule in zip(axes[0], rules):
        sel = [r for r in rows if int(r["rule"]) == rule]
        finest = max(r["a_over_dx"] for r in sel)
        ref = sorted((r for r in sel if r["a_over_dx"] == finest), key=lambda r: r["x_m"])
        # Sneddon on a fine grid inside the crack.
        a = ref[0]["half_length_m"]
        xs = [a * (-1 + 2 * k / 400) for k in range(401)]
        w0 = max(r["sneddon_m"] / (1 - (r["x_m"] / a) ** 2) ** 0.5 for r in ref)
        ax.plot([x * 1e3 for x in xs], [w0 * max(0.0, 1 - (x / a) ** 2) ** 0.5 * 1e6 for x in xs],
                "k-", label="Sneddon w(x)")
        ax.plot([r["x_m"] * 1e3 for r in ref], [r["exact_rows_m"] * 1e6 for r in ref], "k--",
                label="exact jump at y = ±dx")
        for n in sorted({r["a_over_dx"] for r in sel}):
            pts = sorted((r for r in sel if r["a_over_dx"] == n), key=lambda r: r["x_m"])
            ax.plot([r["x_m"] * 1e3 for r in pts], [r["jump_m"] * 1e6 for r in pts], "o-", ms=3,
                    label=f"SPH, a/dx = {n:g}")
        ax.set_title(names.get(rule, f"rule {rule}"))
        ax.set_xlabel("x (mm)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("opening (µm)")
    fig.suptitle("Pressurised crack, p = 1 MPa, confining 1 MPa along x: opening vs Sneddon")
    fig.tight_layout()
    out = os.path.join(folder, "pressurised_crack.png")
    fig.savefig(out + ".tmp.png", dpi=130)
    os.replace(out + ".tmp.png", out)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
