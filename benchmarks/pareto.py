#!/usr/bin/python3
"""Run time against error of the Kirsch sweep (bench_kirsch): CSV, Pareto chart, fastest configs.

Usage: /usr/bin/python3 benchmarks/pareto.py KIRSCH.json [--csv OUT.csv] [--png OUT.png]

KIRSCH.json is Google Benchmark JSON output of build/.../benchmarks/bench_kirsch
(--benchmark_out=KIRSCH.json --benchmark_out_format=json). Prints the fastest configuration
reaching 5%, 2% and 1% relative L2 error (or says that none does). The PNG needs matplotlib
(Debian's /usr/bin/python3 has it; a pyenv python3 on PATH may not).
"""
import argparse
import csv
import json
import sys

KERNELS = {0: "cubic spline", 1: "Wendland C2"}
FIELDS = ["name", "kernel", "h_over_dx", "a_over_dx", "correction", "particles", "steps",
          "run_seconds", "error_l2", "error_fixed", "settled"]


def load(path):
    with open(path) as f:
        data = json.load(f)
    rows = []
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" or "error_l2" not in b:
            continue
        rows.append({
            "name": b["name"].removesuffix("/iterations:1/real_time"),
            "kernel": KERNELS.get(int(b["kernel_id"]), "?"),
            "h_over_dx": b["h_over_dx"],
            "a_over_dx": int(b["a_over_dx"]),
            "correction": "on" if b["correction"] else "off",
            "particles": int(b["particles"]),
            "steps": int(b["steps"]),
            "run_seconds": b["run_seconds"],
            "error_l2": b["error_l2"],
            "error_fixed": b["error_fixed"],
            "settled": bool(b["settled"]),
        })
    return rows


def describe(r):
    return (f"{r['kernel']}, h/dx {r['h_over_dx']:.1f}, a/dx {r['a_over_dx']}, correction "
            f"{r['correction']}: {100 * r['error_l2']:.2f}% in {r['run_seconds']:.2f} s")


def pareto_front(rows):
    """Configurations no other one beats in both run time and error."""
    front, best = [], float("inf")
    for r in sorted(rows, key=lambda r: (r["run_seconds"], r["error_l2"])):
        if r["error_l2"] < best:
            front.append(r)
            best = r["error_l2"]
    return front


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json")
    ap.add_argument("--csv")
    ap.add_argument("--png")
    args = ap.parse_args()
    rows = load(args.json)
    if not rows:
        sys.exit(f"pareto.py: no bench_kirsch results in {args.json}")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {args.csv} ({len(rows)} configurations)")
    for target in (0.05, 0.02, 0.01):
        ok = [r for r in rows if r["error_l2"] <= target and r["settled"]]
        if ok:
            print(f"fastest within {100 * target:.0f}%: {describe(min(ok, key=lambda r: r['run_seconds']))}")
        else:
            best = min(rows, key=lambda r: r["error_l2"])
            print(f"fastest within {100 * target:.0f}%: none reaches it (best: {describe(best)})")
    front = pareto_front(rows)
    print("Pareto front: " + "; ".join(describe(r) for r in front))
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7.5, 5))
        markers = {("cubic spline", "off"): "o", ("cubic spline", "on"): "s",
                   ("Wendland C2", "off"): "^", ("Wendland C2", "on"): "D"}
        for (kern, corr), m in markers.items():
            sel = [r for r in rows if r["kernel"] == kern and r["correction"] == corr]
            if not sel:
                continue
            ax.scatter([r["run_seconds"] for r in sel], [100 * r["error_l2"] for r in sel],
                       marker=m, s=45, label=f"{kern}, correction {corr}")
            for r in sel:
                ax.annotate(f"h{r['h_over_dx']:.1f} a{r['a_over_dx']}",
                            (r["run_seconds"], 100 * r["error_l2"]), fontsize=7,
                            xytext=(4, 3), textcoords="offset points")
        ax.plot([r["run_seconds"] for r in front], [100 * r["error_l2"] for r in front], "k--",
                lw=1, label="Pareto front")
        for t in (5, 2, 1):
            ax.axhline(t, color="grey", lw=0.6, ls=":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("run time to a settled state, s (1 thread)")
        ax.set_ylabel("relative L2 error of s_rr, s_tt (a + 2dx <= r <= 4a), %")
        ax.set_title("Kirsch hole: run time against error")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
