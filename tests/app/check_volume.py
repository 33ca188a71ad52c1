#!/usr/bin/env python3
"""The app under volume control (issue #17 item 1; docs/fluid.md).

    check_volume.py RESULTS_DIR INJECTION_RATE [cubic_law | cubic_law_floor]

Reads the run of tests/app/volume_control.toml: pressure_history.csv must carry the pumped,
network and fluid volumes and the fluid bulk modulus used; the pumped volume grows as
Q (t - t_pump) (within 0.5% at the end: the sampled rows bracket the pump's start by a step);
the fluid never occupies more than the network (it is full, or dry at p = 0); the pump raised the
pressure above 1 MPa and, once the rock broke, the pressure fell below 0.9 of its maximum as the
crack grew; summary.json's "fluid" block agrees with the last row. With `cubic_law` (the run of
tests/app/flow_control.toml, [fluid] flow = "cubic_law"): summary.json says so, and the flow's
content balance |V_injected - content gained| / V_injected is below 1e-9. With `cubic_law_floor`
(flow_control.toml with [fluid] storage_lag_floor = true) the same, and summary.json says the floor
was on (without it: off). Exit status 0 when all of it holds (standard library only)."""
import csv
import json
import sys
from pathlib import Path


def fail(msg):
    print(f"check_volume: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4
                                   and argv[3] not in ("cubic_law", "cubic_law_floor")):
        print(__doc__, file=sys.stderr)
        return 2
    d, q = Path(argv[1]), float(argv[2])
    cubic_law = len(argv) == 4
    floor = cubic_law and argv[3] == "cubic_law_floor"
    rows = list(csv.DictReader((d / "pressure_history.csv").read_text().splitlines()))
    for c in ("injected_volume_m2", "network_volume_m2", "fluid_volume_m2", "fluid_bulk_modulus_Pa"):
        if c not in rows[0]:
            fail(f"pressure_history.csv has no column {c}")
    f = {k: [float(r[k]) for r in rows] for k in rows[0]}
    pumped = [i for i, v in enumerate(f["injected_volume_m2"]) if v > 0]
    if not pumped:
        fail("nothing was pumped")
    i0 = pumped[0] - 1  # the last row before the pump's volume shows
    t_start = f["time_s"][i0]
    expect = q * (f["time_s"][-1] - t_start)
    got = f["injected_volume_m2"][-1]
    if abs(got / expect - 1) > 0.005 + q * (f["time_s"][i0 + 1] - t_start) / expect:
        fail(f"pumped {got:.6g} m^2, expected Q (t - t_pump) = {expect:.6g}")
    for k in range(len(rows)):
        if f["fluid_volume_m2"][k] > f["network_volume_m2"][k] * (1 + 1e-12):
            fail(f"row {k}: the fluid ({f['fluid_volume_m2'][k]:.6g}) exceeds the network "
                 f"({f['network_volume_m2'][k]:.6g})")
    pmax = max(f["water_pressure_Pa"])
    if pmax < 1e6:
        fail(f"the pump raised the pressure to {pmax / 1e6:.3f} MPa only")
    # The run breaks the rock: under volume control the pressure then falls as the crack grows
    # (a prescribed pressure would keep rising).
    if f["events"][-1] > 0 and not f["water_pressure_Pa"][-1] < 0.9 * pmax:
        fail(f"{int(f['events'][-1])} failures, yet the pressure did not fall: final "
             f"{f['water_pressure_Pa'][-1] / 1e6:.2f} MPa, max {pmax / 1e6:.2f}")
    s = json.loads((d / "summary.json").read_text())
    fl = s.get("fluid")
    if not fl or fl.get("control") != "volume":
        fail("summary.json has no 'fluid' block with control 'volume'")
    if abs(fl["injected_volume_m2"] / got - 1) > 1e-9:
        fail(f"summary.json injected {fl['injected_volume_m2']} != the last row's {got}")
    if fl.get("flow") != ("cubic_law" if cubic_law else "instant"):
        fail(f"summary.json fluid.flow is {fl.get('flow')!r}")
    if cubic_law and fl.get("storage_lag_floor") is not floor:
        fail(f"summary.json fluid.storage_lag_floor is {fl.get('storage_lag_floor')!r}, "
             f"expected {floor}")
    if cubic_law and not fl["mass_balance_error"] < 1e-9:
        fail(f"the flow's content balance is off by {fl['mass_balance_error']:.3g}")
    if not 0 < fl["bulk_modulus_used_Pa"] <= fl["bulk_modulus_Pa"]:
        fail(f"bulk modulus used {fl['bulk_modulus_used_Pa']} outside (0, {fl['bulk_modulus_Pa']}]")
    print(f"check_volume: pumped {got:.4g} m^2 (Q (t - t_pump) {expect:.4g}); network "
          f"{fl['network_volume_m2']:.4g} m^2 (cavity {fl['cavity_volume_m2']:.4g}, crack opening "
          f"{fl['crack_opening_m2']:.4g} over {fl['crack_segments']} segments); p max "
          f"{pmax / 1e6:.2f} MPa, final {s['final_water_pressure_Pa'] / 1e6:.2f} MPa; K used "
          f"{fl['bulk_modulus_used_Pa']:.3g} Pa; {s['events']} failures; stop {s['stop_reason']}"
          + (f"; flow content balance {fl['mass_balance_error']:.2g}, {fl['part_filled_nodes']} "
             f"dry nodes" if cubic_law else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
