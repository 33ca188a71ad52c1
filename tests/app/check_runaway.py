#!/usr/bin/env python3
"""No runaway under a pump (issue #17's acceptance; docs/fluid.md).

    check_runaway.py RESULTS_DIR

Reads a run of scenes/studies/A1_pump.toml (A1 with a pump and cubic-law flow, run at
100 x 100) and checks, printing every figure:
  - the water set: at every row after the pump started, the water particles are at most 1.5x
    the particles the fluid fills (`wet_particles`: what the mass balance allows);
  - the kinetic energy: at every row from the HF initiation on, below 1% of the injection work
    W(t) = integral of p dV_injected (trapezoidal over the rows), less the kinetic energy the
    in-situ balance left when the pump started;
  - the characteristic loads (summary.json): all three reached and distinct (each pair at least
    1% apart in pressure), and NF initiation at least 1% above approaching (the issue: "the three
    characteristic loads are distinct (approaching below NF initiation, as the paper's
    figures show)"). HF initiation is not required below approaching: under a pump the
    breakdown is where the pressure peaks and falls while the crack grows (the KGD toughness
    solution), unlike the paper's prescribed, rising pressure.
Exit status 0 when all of it holds (standard library only)."""
import csv
import json
import sys
from pathlib import Path


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    d = Path(argv[1])
    rows = list(csv.DictReader((d / "pressure_history.csv").read_text().splitlines()))
    if "wet_particles" not in rows[0]:
        print("check_runaway: FAIL: pressure_history.csv has no wet_particles (not a pump run)",
              file=sys.stderr)
        return 1
    f = {k: [float(r[k]) for r in rows] for k in rows[0]}
    s = json.loads((d / "summary.json").read_text())
    loads = s["characteristic_loads"]
    failures = []

    pumped = [i for i, v in enumerate(f["injected_volume_m2"]) if v > 0]
    if not pumped:
        print("check_runaway: FAIL: nothing was pumped", file=sys.stderr)
        return 1
    i0 = max(0, pumped[0] - 1)
    worst_water = max(range(i0, len(rows)),
                      key=lambda k: f["water"][k] / max(f["wet_particles"][k], 1e-300))
    ratio = f["water"][worst_water] / max(f["wet_particles"][worst_water], 1e-300)
    print(f"water set: at most {ratio:.3f} x the wet particles (step {int(f['step'][worst_water])}:"
          f" {int(f['water'][worst_water])} water, {f['wet_particles'][worst_water]:.1f} wet);"
          f" at the end {int(f['water'][-1])} water of {s['particles']} particles")
    if ratio > 1.5:
        failures.append(f"water set {ratio:.3f} x the wet particles (allowed 1.5)")

    ke0 = f["kinetic_energy_J_per_m"][i0]
    work = [0.0] * len(rows)
    for k in range(i0 + 1, len(rows)):
        dv = f["injected_volume_m2"][k] - f["injected_volume_m2"][k - 1]
        work[k] = work[k - 1] + 0.5 * (f["water_pressure_Pa"][k] + f["water_pressure_Pa"][k - 1]) * dv
    hf = loads["hf_initiation"]
    if not hf["reached"]:
        failures.append("the HF did not initiate")
    else:
        first = next(k for k in range(len(rows)) if f["step"][k] >= hf["step"])
        ke = [(max(0.0, f["kinetic_energy_J_per_m"][k] - ke0) / work[k], k)
              for k in range(first, len(rows)) if work[k] > 0]
        worst, k = max(ke)
        print(f"kinetic energy: at most {100 * worst:.3f}% of the injection work from the HF "
              f"initiation on (step {int(f['step'][k])}: {f['kinetic_energy_J_per_m'][k]:.1f} J/m,"
              f" W {work[k]:.1f} J/m; {ke0:.2f} J/m when the pump started); at the end "
              f"{100 * ke[-1][0]:.3f}%")
        if worst > 0.01:
            failures.append(f"kinetic energy {100 * worst:.3f}% of the injection work (allowed 1%)")

    names = ("hf_initiation", "approaching", "nf_initiation")
    print("characteristic loads: " + ", ".join(
        f"{n} {loads[n]['pressure_Pa'] / 1e6:.3f} MPa (step {loads[n]['step']})" if loads[n]["reached"]
        else f"{n} not reached" for n in names))
    if all(loads[n]["reached"] for n in names):
        p = {n: loads[n]["pressure_Pa"] for n in names}
        for a, b in (("hf_initiation", "approaching"), ("hf_initiation", "nf_initiation")):
            if abs(p[a] - p[b]) < 0.01 * max(p[a], p[b]):
                failures.append(f"{a} ({p[a] / 1e6:.3f} MPa) and {b} ({p[b] / 1e6:.3f} MPa) "
                                f"not 1% apart")
        if not p["nf_initiation"] > 1.01 * p["approaching"]:
            failures.append(f"nf_initiation ({p['nf_initiation'] / 1e6:.3f} MPa) not 1% above "
                            f"approaching ({p['approaching'] / 1e6:.3f} MPa)")
    else:
        failures.append("not every characteristic load was reached")

    for m in failures:
        print(f"check_runaway: FAIL: {m}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
