#!/usr/bin/env python3
"""Draws docs/img/architecture.png: the floors of include/iksph (left) and the data flow of one
kick-drift-kick step (right). Usage: python3 docs/img/architecture.py [out.png]"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import FancyBboxPatch


def box(ax, x, y, w, h, text, color, size=8.5):
    ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.01,rounding_size=0.015",
                                fc=color, ec="0.3", lw=0.8))
    ax.text(x + w / 2, y + h / 2, text, ha="center", va="center", fontsize=size, wrap=True)


def arrow(ax, x0, y0, x1, y1, text=None):
    ax.annotate("", xy=(x1, y1), xytext=(x0, y0),
                arrowprops=dict(arrowstyle="->", color="0.25", lw=1.0))
    if text:
        ax.text((x0 + x1) / 2 + 0.01, (y0 + y1) / 2, text, fontsize=7, color="0.25", va="center")


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("architecture.png")
    fig, (left, right) = plt.subplots(1, 2, figsize=(17, 8.5), gridspec_kw={"width_ratios": [1, 1.15]})
    for ax in (left, right):
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.axis("off")

    left.set_title("Floors of include/iksph: a header includes its own floor or lower ones", fontsize=10)
    rows = [
        (0.80, "floor 3: rooms", [("drive/\nguard, checkpoint", 0.0), ("analysis/\ncharacteristic loads", 0.25),
                                  ("scene/\nblocks, layers, networks", 0.5), ("io/\nCSV, atomic files", 0.75)], "#f3e1c7"),
        (0.58, "floor 2", [("presets/\nelastic_solid, two_phase_iksph", 0.0),
                           ("core/  the engine\nengine, passes, sweeps, tracker, stepper", 0.42)], "#d6e6f5"),
        (0.30, "floor 1: policies, one slot per folder (concept.hpp + null model + models)", [
            ("kernel/ eos/ stress/\ncorrection/ search/\nintegrate/ boundary/", 0.0),
            ("viscosity/ stabilisation/\nhourglass/ momentum/\n(pair terms)", 0.26),
            ("interaction/\nfailed-neighbour\nrule", 0.52),
            ("fracture/ loading/\ncriterion, water pressure,\ndiscrimination", 0.74)], "#dcefd9"),
        (0.06, "floor 0: ground", [("base/  types, particle_set, neighbour_list, states, hooks.hpp, pair_term.hpp", 0.0),
                                   ("analytic/\nclosed forms", 0.8)], "#eeeeee"),
    ]
    for y, label, items, color in rows:
        left.text(0.0, y + 0.165, label, fontsize=8.5, weight="bold")
        n = len(items)
        for k, (text, x) in enumerate(items):
            nxt = items[k + 1][1] if k + 1 < n else 1.0
            box(left, x + 0.005, y, nxt - x - 0.02, 0.15, text, color, size=7.8)
    for x in (0.2, 0.5, 0.8):
        arrow(left, x, 0.79, x, 0.74)
        arrow(left, x, 0.57, x, 0.46)
        arrow(left, x, 0.29, x, 0.22)
    left.text(0.0, 0.005, "arrows: 'may include'; checked by scripts/check_includes.py (no cycles, "
              "presets/ without core/, policies without each other)", fontsize=7)

    right.set_title("One step (kick-drift-kick) and who computes what", fontsize=10)
    steps = [
        ("kick dt/2: v += dt/2 (a - gamma v)", "integrator, boundary"),
        ("drift dt: x += dt v;  fluid_loading.update(n, t)\nnew neighbour list when moved > skin/2: shielding, clean flags",
         "search, pair_rule (shields)"),
        ("velocity-gradient pass: L_i (and B_i or C_i)\nclean rows: sweep;  other rows: failed-neighbour rule",
         "correction, pair_rule"),
        ("per particle: continuity, stress rate, EOS, terms' advance (F)\nfracture check: events, discrimination (who becomes water)\nvolumes, stored stress s_i, terms' prepare (R_i)",
         "stress_model, eos, fracture,\ndiscrimination, momentum form"),
        ("momentum pass: a_i = sum_j m_j (t_ij grad W + f_ij)\nclean rows: sweep (+ viscosity inline);  other rows: fold over\nform's pair stress, terms' stress and force; failed j: ghost_force(pressure_at)",
         "momentum form, pair terms,\npair_rule, fluid_loading"),
        ("kick dt/2", "integrator, boundary"),
    ]
    y = 0.93
    heights = [0.07, 0.11, 0.11, 0.17, 0.17, 0.07]
    for (what, who), h in zip(steps, heights):
        box(right, 0.0, y - h, 0.66, h, what, "#d6e6f5", size=7.6)
        box(right, 0.69, y - h, 0.31, h, who, "#dcefd9", size=7.4)
        if y - h > 0.05:
            arrow(right, 0.33, y - h, 0.33, y - h - 0.025)
        y -= h + 0.03
    right.text(0.0, 0.0, "blue: the engine (core/); green: the policies it calls.  "
               "State for checkpoints: stepper::visit_state (particles, workspace, terms, tracker, policies)",
               fontsize=7)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.94, bottom=0.02, wspace=0.04)
    fig.savefig(out, dpi=110)
    print(f"architecture.py: wrote {out}")


if __name__ == "__main__":
    main()
