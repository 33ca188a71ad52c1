#!/usr/bin/python3
"""Issue #4 targets against the measured values, from the JSON files of scripts/bench.sh.

Usage: /usr/bin/python3 benchmarks/summarize.py RESULTS_DIR [--plots DIR]

RESULTS_DIR holds Google Benchmark JSON output: step.json (bench_step, 1 thread), paper.json
(bench_paper), rss.json (bench_paper's BM_paper/full/300/threads:1 alone in its process),
search.json (bench_search), sort.json (bench_sort) and optionally lammps.txt (the last line of
scripts/lammps_compare.sh: "lammps_ms_per_step <value> <package>"). Files that are missing are
reported as not measured. With --plots, writes scaling.png (ns per particle-step against N).
"""
import argparse
import json
import math
import os
import sys

# Steps of the paper's HF-NF case at 300 x 300: 3000 balance steps, then 200 Pa/step up to the
# NF initiation at about 28.4 MPa (docs/status.md: 28.38 MPa at 80 x 80) = 142,000 steps.
PAPER_STEPS = 3000 + 28.4e6 / 200


def load(path):
    """name -> run (median aggregate if repetitions were run, else the single run)."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        data = json.load(f)
    runs = {}
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        if b.get("error_occurred"):  # SkipWithError: a failed self-check, no figures
            print(f"summarize: {os.path.basename(path)}: {name}: ERROR {b.get('error_message')}",
                  file=sys.stderr)
            continue
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                runs[name] = b
        elif name not in runs or runs[name].get("run_type") != "aggregate":
            runs[name] = b
    return runs


def ms(run):
    unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[run.get("time_unit", "ns")]
    return run["real_time"] * unit


def find(runs, prefix):
    for name, run in runs.items():
        if name.startswith(prefix):
            return run
    return None


def slope(ns, ts):
    lx = [math.log(n) for n in ns]
    ly = [math.log(t) for t in ts]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--plots")
    args = ap.parse_args()
    r = args.results
    step, paper, rss = (load(os.path.join(r, f)) for f in ("step.json", "paper.json", "rss.json"))
    search, sort = load(os.path.join(r, "search.json")), load(os.path.join(r, "sort.json"))
    rows = []

    def target(text, value, ok):
        status = "not measured" if ok is None else ("met" if ok else "NOT met")
        rows.append((text, value, status))

    full1, full2 = find(paper, "BM_paper/full/300/threads:1"), find(paper, "BM_paper/full/300/threads:2")
    el1, el2 = find(paper, "BM_paper/elastic/300/threads:1"), find(paper, "BM_paper/elastic/300/threads:2")
    if full1 and full2:
        best = min(ms(full1), ms(full2))
        target("full 2P-IKSPH step, 300 x 300 (90k), 2 cores: <= 4 ms",
               f"{ms(full2):.1f} ms (2 threads), {ms(full1):.1f} ms (1 thread); "
               f"{full1['ns_per_particle_step']:.0f} ns/particle-step, "
               f"{full1['pairs_per_second'] / 1e6:.0f} M pairs/s (1 thread)", best <= 4.0)
    else:
        target("full 2P-IKSPH step, 300 x 300, 2 cores: <= 4 ms", "-", None)
    if full1 and el1:
        q1 = ms(full1) / ms(el1)
        q2 = ms(full2) / ms(el2) if full2 and el2 else float("nan")
        target("elastic-only >= 1.5x faster than full (same particles)",
               f"{q1:.2f}x (1 thread: {ms(el1):.1f} vs {ms(full1):.1f} ms), {q2:.2f}x (2 threads)",
               q1 >= 1.5)
    else:
        target("elastic-only >= 1.5x faster than full", "-", None)
    sizes = [("1e4", 1e4), ("1e5", 99856), ("1e6", 1e6)]
    scal = {}
    for cfg in ("BM_step_2d/elastic_off", "BM_step_2d/elastic_full", "BM_raw_elastic_2d"):
        got = [(n, find(step, f"{cfg}/{tag}/")) for tag, n in sizes]
        if all(g for _, g in got):
            scal[cfg] = [(n, g["ns_per_particle_step"], ms(g), ms(g) * g["cpu_time"] /
                          g["real_time"] * 1e6 / n) for n, g in got]
    if scal:
        parts, worst = [], 0.0
        for cfg, pts in scal.items():
            c = [p[1] for p in pts]
            spread = max(c) / min(c) - 1
            cpu = [p[3] for p in pts]
            worst = max(worst, spread) if "step_2d" in cfg else worst
            parts.append(f"{cfg.split('/')[-1]}: {' / '.join(f'{x:.0f}' for x in c)} ns, "
                         f"spread {100 * spread:.0f}% (CPU time {100 * (max(cpu) / min(cpu) - 1):.0f}%),"
                         " exponent "
                         f"{slope([p[0] for p in pts], [p[2] for p in pts]):.2f}")
        target("cost per particle-step flat within 15%, 1e4 -> 1e6 (1 thread)", "; ".join(parts),
               worst <= 0.15)
    else:
        target("cost per particle-step flat within 15%, 1e4 -> 1e6", "-", None)
    if full1 and full2:
        sp = ms(full1) / ms(full2)
        spe = ms(el1) / ms(el2) if el1 and el2 else float("nan")
        target("2-thread speedup >= 1.8 (full, 300 x 300)",
               f"{sp:.2f} (elastic: {spe:.2f}; needs an otherwise idle machine)", sp >= 1.8)
    else:
        target("2-thread speedup >= 1.8", "-", None)
    mem = find(rss, "BM_paper/full/300/threads:1")
    if mem:
        b = mem["peak_rss_bytes_per_particle"]
        target("peak RSS <= 400 bytes per particle (full, 90k)",
               f"{b:.0f} B/particle (process peak / N; "
               f"{mem['rss_above_start_bytes_per_particle']:.0f} B above the start-up RSS)",
               b <= 400)
    else:
        target("peak RSS <= 400 bytes per particle", "-", None)
    if full1 and full2:
        minutes = PAPER_STEPS * min(ms(full1), ms(full2)) / 6e4
        target("one paper case at 300 x 300 in < 15 min",
               f"about {minutes:.0f} min (estimate: {PAPER_STEPS:.0f} steps x the step time above; "
               "not run)", minutes < 15)
    else:
        target("one paper case at 300 x 300 in < 15 min", "-", None)
    lammps = os.path.join(r, "lammps.txt")
    if os.path.exists(lammps) and full2:
        parts = open(lammps).read().split()
        if len(parts) >= 3 and parts[0] == "lammps_ms_per_step":
            lm = float(parts[1])
            target(f"LAMMPS {parts[2]} on the same 90k lattice (reference, no target)",
                   f"LAMMPS {lm:.1f} ms/step, iksph full {ms(full2):.1f} ms/step (2 threads): "
                   f"iksph / LAMMPS = {ms(full2) / lm:.2f}", True)
        else:
            target("LAMMPS comparison", " ".join(parts) or "no result", None)

    print("\nissue #4 targets (Release; medians of one run; timings need an otherwise idle machine)")
    w = max(len(t) for t, _, _ in rows)
    for t, v, s in rows:
        print(f"  [{s:^12}] {t:<{w}}  {v}")

    extra = []
    b5 = find(search, "BM_search_build_2d/1e5/")
    s0, s3 = find(search, "BM_step_skin/0.0h/1e5/"), find(search, "BM_step_skin/0.3h/1e5/")
    if b5 and s0 and s3:
        extra.append(f"search: one build at 1e5 {ms(b5):.1f} ms; step with rebuild every step "
                     f"{ms(s0):.1f} ms vs skin 0.3h {ms(s3):.1f} ms "
                     f"({s3['rebuilds_per_step']:.3f} rebuilds/step)")
    lat, shf = find(sort, "BM_step_order/lattice/1e5/"), find(sort, "BM_step_order/shuffled/1e5/")
    sdx = find(sort, "BM_step_order/sorted_morton_dx/1e5/")
    if lat and shf and sdx:
        extra.append(f"order at 1e5: lattice {ms(lat):.1f} ms, shuffled {ms(shf):.1f} ms, "
                     f"shuffled then sort_by_cell (Morton, dx cells) {ms(sdx):.1f} ms")
    for e in extra:
        print("  " + e)

    if args.plots and scal:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        for cfg, pts in scal.items():
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=cfg)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("particles (2D)")
        ax.set_ylabel("ns per particle-step (1 thread, real time)")
        ax.set_title("Cost per particle-step against size")
        ax.legend(fontsize=8)
        ax.grid(True, which="both", lw=0.3)
        fig.tight_layout()
        os.makedirs(args.plots, exist_ok=True)
        out = os.path.join(args.plots, "scaling.png")
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")


if __name__ == "__main__":
    sys.exit(main())
