"""Checks the "modes" object of a run's summary.json (classify_modes, docs/modes.md) beside the
old "interaction_modes" flags, for the contact runs of tests/app (contact_weak_plane.toml,
contact_runaway.toml).

    python3 check_modes.py <results folder> <expected stop_reason> [<models>]

<models>: the natural fractures' models in network order, comma separated (default
"weak_plane,open_slot").
"""
import json
import math
import os
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check_stamp(t, where):
    if not isinstance(t, dict) or not isinstance(t.get("reached"), bool):
        fail(f"{where}: expected a table with a boolean 'reached', found {t!r}")
    if t["reached"]:
        for k in ("step", "pressure_Pa", "time_s", "particle"):
            if k not in t:
                fail(f"{where}: reached without '{k}'")


def main():
    folder, stop = sys.argv[1], sys.argv[2]
    models = (sys.argv[3] if len(sys.argv) > 3 else "weak_plane,open_slot").split(",")
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    if s.get("stop_reason") != stop:
        fail(f"stop_reason {s.get('stop_reason')!r}, expected {stop!r}")
    cfg = s["configuration"]
    if cfg.get("contact") != "coulomb" or cfg.get("pair_rule") != "moving":
        fail(f"configuration: contact {cfg.get('contact')!r}, pair_rule {cfg.get('pair_rule')!r}")
    if not isinstance(cfg.get("residual_friction_angle_deg"), (int, float)):
        fail("configuration: no residual_friction_angle_deg")
    old = s["interaction_modes"]  # analyse_interaction's flags, unchanged
    for k in ("dilation", "activation", "offset", "crossing", "arrest", "branching"):
        if not isinstance(old.get(k), bool):
            fail(f"interaction_modes.{k} is not a boolean")
    m = s.get("modes")
    if not isinstance(m, dict):
        fail("summary.json has no 'modes' object")
    o = m["options"]
    if o["balance_steps"] != s["scene"]["balance_steps"]:
        fail("modes.options.balance_steps is not the scene's balance")
    check_stamp(m["hf_initiation"], "modes.hf_initiation")
    check_stamp(m["runaway"], "modes.runaway")
    if m["runaway"]["checked"] != (o["runaway_rate_per_MPa"] > 0):
        fail("modes.runaway.checked does not follow runaway_rate")
    if stop == "runaway":
        if not m["runaway"]["reached"]:
            fail("stopped for a runaway the modes do not report")
        if m["runaway"]["step"] > s["steps"]:
            fail("the runaway lies after the last step")
    for k in ("balance_failures", "new_failures"):
        if not isinstance(m[k], int) or m[k] < 0:
            fail(f"modes.{k}: {m[k]!r}")
    for c in m["cracks"]:
        if c["root"] not in ("other", "well", "hf_tip", "nf_tip", "nf_intersection", "nf_along"):
            fail(f"crack root {c['root']!r}")
        check_stamp(c["first"], "crack.first")
    if len(m["hydraulic"]) != 2:
        fail(f"{len(m['hydraulic'])} hydraulic entries, expected 2")
    for h in m["hydraulic"]:
        check_stamp(h["initiation"], "hydraulic.initiation")
    if len(m["natural"]) != len(models):
        fail(f"{len(m['natural'])} natural entries, expected {len(models)}")
    for k, (nf, model) in enumerate(zip(m["natural"], models)):
        where = f"modes.natural[{k}]"
        if nf.get("model") != model:
            fail(f"{where}.model {nf.get('model')!r}, expected {model!r}")
        if model == "weak_plane" and not ("cohesion_Pa" in nf and "tensile_strength_Pa" in nf):
            fail(f"{where}: a weak plane without cohesion_Pa / tensile_strength_Pa")
        if not isinstance(nf.get("friction"), (int, float)):
            fail(f"{where}: no friction")
        for key in ("reached", "initiation", "crossed"):
            check_stamp(nf[key], f"{where}.{key}")
        for key in ("arrested", "dilated", "slipped"):
            if not isinstance(nf.get(key), bool):
                fail(f"{where}.{key} is not a boolean")
        if nf["arrested"] != (nf["reached"]["reached"] and not nf["crossed"]["reached"]):
            fail(f"{where}: arrested is not reached and not crossed")
        for key in ("aperture_m", "slip_m"):
            if not isinstance(nf.get(key), (int, float)) or not math.isfinite(nf[key]):
                fail(f"{where}.{key}: {nf.get(key)!r}")
        if len(nf["face_particles"]) != 2 or min(nf["face_particles"]) <= 0:
            fail(f"{where}.face_particles: {nf['face_particles']!r}")
        steps = [t["step"] for t in nf["activated_tips"]]
        if steps != sorted(steps) or any(t["end"] not in ("a", "b") for t in nf["activated_tips"]):
            fail(f"{where}.activated_tips not in order: {nf['activated_tips']!r}")
        if len(nf["tip_arms"]) != 2 or nf["branches"] != max(nf["tip_arms"]):
            fail(f"{where}: branches {nf['branches']!r}, tip_arms {nf['tip_arms']!r}")
        if not isinstance(nf["offset_cracks"], list):
            fail(f"{where}.offset_cracks is not a list")
    for k in ("dilation", "activation", "offset", "crossing", "arrest", "branching"):
        if not isinstance(m["summary"].get(k), bool):
            fail(f"modes.summary.{k} is not a boolean")
    print(f"ok: stop {stop}, {m['new_failures']} new failures, {len(m['cracks'])} cracks, "
          f"NF apertures {[nf['aperture_m'] for nf in m['natural']]} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
