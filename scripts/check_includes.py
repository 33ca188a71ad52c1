#!/usr/bin/env python3
"""The floors of include/iksph (docs/architecture.md): a header includes only its own floor or the
floors below it, and no two headers include each other (directly or through others).

  floor 0  base/, analytic/                      basic types, particle set, closed forms
  floor 1  the policy folders (one slot each)    kernel/, eos/, ..., interaction/, loading/
  floor 2  presets/ (policies composed), core/ (the engine: stepper, passes, sweeps, tracker)
  floor 3  rooms above the engine                drive/ (guard, checkpoint), analysis/, scene/, io/

presets/ may not include core/ (a configuration is a list of policies, not an engine), and no
policy folder includes another floor-1 folder except through base/, with the exceptions listed in
POLICY_USES (a policy built on another slot's types). Forwarding headers (first line
"// Forwarding header") are skipped: they stay at their old paths for one minor version.

Usage: check_includes.py [include-root]   (default: include/ beside this script's parent)
Exit 0 when every rule holds, 1 with one line per broken rule.
"""
import re
import sys
from pathlib import Path

FLOOR = {
    "base": 0, "analytic": 0,
    "kernel": 1, "eos": 1, "stress": 1, "viscosity": 1, "stabilisation": 1, "correction": 1,
    "hourglass": 1, "fracture": 1, "interaction": 1, "loading": 1, "momentum": 1, "search": 1,
    "integrate": 1, "boundary": 1, "contact": 1,
    "presets": 2, "core": 2,
    "drive": 3, "analysis": 3, "scene": 3, "io": 3,
}
# Policy folders that may use another policy folder's headers (and why).
POLICY_USES = {}
INCLUDE = re.compile(r'^\s*#\s*include\s+[<"]iksph/([^">]+)[">]')


def folder_of(rel):
    parts = rel.split("/")
    return parts[0] if len(parts) > 1 else ""  # "" = the top (iksph.hpp, version.hpp)


def main():
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "include"
    top = root / "iksph"
    errors = []
    graph = {}
    for path in sorted(top.rglob("*.hpp")):
        rel = path.relative_to(top).as_posix()
        text = path.read_text().splitlines()
        if text and text[0].startswith("// Forwarding header"):
            continue
        here = folder_of(rel)
        if here and here not in FLOOR:
            errors.append(f"{rel}: folder '{here}' has no floor in scripts/check_includes.py")
            continue
        deps = []
        for n, line in enumerate(text, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            dep = m.group(1)
            deps.append(dep)
            there = folder_of(dep)
            if not here or not there or here == there:
                continue  # the umbrella header, version.hpp, or the same folder
            if there not in FLOOR:
                errors.append(f"{rel}:{n}: includes {dep}, whose folder has no floor")
                continue
            if FLOOR[there] > FLOOR[here]:
                errors.append(f"{rel}:{n}: floor {FLOOR[here]} ({here}/) includes {dep} "
                              f"(floor {FLOOR[there]}): only lower floors may be included")
            elif here == "presets" and there == "core":
                errors.append(f"{rel}:{n}: presets/ includes the engine ({dep})")
            elif FLOOR[here] == 1 and FLOOR[there] == 1 and (here, there) not in POLICY_USES:
                errors.append(f"{rel}:{n}: policy folder {here}/ includes another policy folder's "
                              f"header {dep} (add it to POLICY_USES with a reason if it must)")
        graph[rel] = deps
    # Cycles: depth-first search over the include graph.
    state = {}
    def visit(node, stack):
        state[node] = 1
        stack.append(node)
        for dep in graph.get(node, []):
            if dep not in graph:
                continue
            if state.get(dep) == 1:
                cycle = stack[stack.index(dep):] + [dep]
                errors.append("include cycle: " + " -> ".join(cycle))
            elif dep not in state:
                visit(dep, stack)
        stack.pop()
        state[node] = 2
    for node in sorted(graph):
        if node not in state:
            visit(node, [])
    for e in errors:
        print(e)
    print(f"check_includes: {len(graph)} headers, {len(errors)} broken rules")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
