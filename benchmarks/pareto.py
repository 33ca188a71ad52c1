#!/usr/bin/python3
"""Run time against error of a sweep (bench_kirsch, bench_crack): CSV, Pareto chart, fastest runs.

Usage: /usr/bin/python3 benchmarks/pareto.py SWEEP.json [--csv OUT.csv] [--png OUT.png]

SWEEP.json is Google Benchmark JSON output of build/.../benchmarks/bench_kirsch or bench_crack
(--benchmark_out=SWEEP.json --benchmark_out_format=json); which of the two it is follows from the
benchmark names (BM_kirsch/..., BM_crack/...). Prints the fastest settled configuration reaching
5%, 2% and 1% error (or says that none does): for the Kirsch hole the relative L2 error of s_rr,
s_tt, against the case's stepping time (wall clock); for the pressurised crack the relative L2
error of the opening against Sneddon (the s1 error is printed beside it), against the CPU time
of the whole run (cpu_seconds: the wall clock of a shared machine counts other processes). The
PNG needs matplotlib (Debian's /usr/bin/python3 has it; a pyenv python3 on PATH may not).
"""
import argparse
import csv
import json
import sys

KERNELS = {0: "cubic spline", 1: "Wendland C2"}
CONFIG = ["name", "kernel", "h_over_dx", "a_over_dx", "correction", "particles", "steps",
          "run_seconds"]
CASES = {
    "kirsch": {
        "prefix": "BM_kirsch/",
        "error": "error_l2",
        "errors": ["error_l2", "error_fixed"],
        "extra": [],
        "time": "run_seconds",
        "xlabel": "run time to a settled state, s (1 thread)",
        "title": "Kirsch hole: run time against error",
        "ylabel": "relative L2 error of s_rr, s_tt (a + 2dx <= r <= 4a), %",
    },
    "crack": {
        "prefix": "BM_crack/",
        "error": "error_opening",
        "errors": ["error_opening", "error_opening_rows", "error_s1", "error_s1_fixed"],
        "extra": ["cpu_seconds", "opening_ratio_centre", "failures"],
        "time": "cpu_seconds",
        "xlabel": "CPU time of the whole run to a settled state, s (1 thread)",
        "title": "Pressurised crack (moving ghosts + shielding): run time against error",
        "ylabel": "relative L2 error of the opening against Sneddon (|x| < 0.8 a), %",
    },
}


def fields(case):
    spec = CASES[case]
    return CONFIG + spec["errors"] + spec["extra"] + ["settled"]


def load(path):
    """(case, rows) of the sweep in the JSON file."""
    with open(path) as f:
        data = json.load(f)
    rows, cases = [], set()
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        case = next((c for c, s in CASES.items() if b["name"].startswith(s["prefix"])), None)
        if case is None or CASES[case]["error"] not in b:
            continue
        cases.add(case)
        spec = CASES[case]
        row = {
            "name": b["name"].removesuffix("/iterations:1/real_time"),
            "kernel": KERNELS.get(int(b["kernel_id"]), "?"),
            "h_over_dx": b["h_over_dx"],
            "a_over_dx": int(b["a_over_dx"]),
            "correction": "on" if b["correction"] else "off",
            "particles": int(b["particles"]),
            "steps": int(b["steps"]),
            "run_seconds": b["run_seconds"],
        }
        for k in spec["errors"]:
            row[k] = b[k]
        for k in spec["extra"]:
            row[k] = int(b[k]) if k == "failures" else b[k]
        row["settled"] = bool(b["settled"])
        rows.append(row)
    if len(cases) > 1:
        sys.exit(f"pareto.py: {path} mixes the sweeps {sorted(cases)}; give one per file")
    return (cases.pop() if cases else None), rows


def describe(r, case):
    e, t = CASES[case]["error"], CASES[case]["time"]
    s = (f"{r['kernel']}, h/dx {r['h_over_dx']:.1f}, a/dx {r['a_over_dx']}, correction "
         f"{r['correction']}: {100 * r[e]:.2f}% in {r[t]:.2f} s")
    if case == "crack":
        s = s.removesuffix(" s") + f" s CPU (s1 {100 * r['error_s1']:.1f}%)"
    return s


def pareto_front(rows, err, time):
    """Configurations no other one beats in both run time and error."""
    front, best = [], float("inf")
    for r in sorted(rows, key=lambda r: (r[time], r[err])):
        if r[err] < best:
            front.append(r)
            best = r[err]
    return front


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json")
    ap.add_argument("--csv")
    ap.add_argument("--png")
    args = ap.parse_args()
    case, rows = load(args.json)
    if not rows:
        sys.exit(f"pareto.py: no bench_kirsch or bench_crack results in {args.json}")
    spec = CASES[case]
    err, time = spec["error"], spec["time"]
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields(case))
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {args.csv} ({len(rows)} configurations)")
    for target in (0.05, 0.02, 0.01):
        ok = [r for r in rows if r[err] <= target and r["settled"]]
        if ok:
            print(f"fastest within {100 * target:.0f}%: "
                  f"{describe(min(ok, key=lambda r: r[time]), case)}")
        else:
            best = min(rows, key=lambda r: r[err])
            print(f"fastest within {100 * target:.0f}%: none reaches it "
                  f"(best: {describe(best, case)})")
    front = pareto_front(rows, err, time)
    print("Pareto front: " + "; ".join(describe(r, case) for r in front))
    if args.png:
        import matplotlib
        import matplotlib.ticker
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7.5, 5))
        markers = {("cubic spline", "off"): "o", ("cubic spline", "on"): "s",
                   ("Wendland C2", "off"): "^", ("Wendland C2", "on"): "D"}
        for (kern, corr), m in markers.items():
            sel = [r for r in rows if r["kernel"] == kern and r["correction"] == corr]
            if not sel:
                continue
            ax.scatter([r[time] for r in sel], [100 * r[err] for r in sel],
                       marker=m, s=45, label=f"{kern}, correction {corr}")
            for r in sel:
                note = "" if r["settled"] else " (not settled)"
                ax.annotate(f"h{r['h_over_dx']:.1f} a{r['a_over_dx']}{note}",
                            (r[time], 100 * r[err]), fontsize=7,
                            xytext=(4, 3), textcoords="offset points")
        ax.plot([r[time] for r in front], [100 * r[err] for r in front], "k--",
                lw=1, label="Pareto front")
        for t in (5, 2, 1):
            ax.axhline(t, color="grey", lw=0.6, ls=":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):  # plain numbers at 1, 2, 3, 5 x 10^k
            axis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1, 2, 3, 5)))
            axis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_xlabel(spec["xlabel"])
        ax.set_ylabel(spec["ylabel"])
        ax.set_title(spec["title"])
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
