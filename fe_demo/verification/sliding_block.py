#!/usr/bin/env python3
"""Gross-sliding verification: a rubber block pressed on a rigid plane and dragged along it
with Coulomb friction (fe_demo/scenes/sliding_block.prm). Once every contact point slides,
the drive's tangential and normal reactions must stand in the ratio mu of the law:
F_T/F_N = mu, within the tolerance (1 %).

F_T and F_N are the reactions of the driven top (drive_force_x, drive_force_y): what a test rig
would measure, reached through the bulk, not the sum of the contact tractions. The sum over the
contact points (tool_force_*) is reported beside it as an equilibrium check. mu is the law's
mu_s at the mean contact pressure (static-friction eval), constant for Coulomb.

    sliding_block.py RUN_DIR [--report JSON] [--figure PNG] [--tolerance FRACTION] [--friction-law EXE]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import friction_law_eval  # noqa: E402
import gnuplot  # noqa: E402
import report  # noqa: E402
from run_data import Run  # noqa: E402


def main():
    ap = report.argument_parser(__doc__, "sliding_block", 0.01)
    ap.add_argument("--friction-law", help="the friction-law executable (default build/bin/static-friction)")
    args = ap.parse_args()
    run = Run(args.run_dir)
    law = run.summary["rigid_law"]
    if not law:
        raise SystemExit(f"{args.run_dir}: the rigid pair has no friction law")

    # Stage 1 presses; every later stage drags (the scene resolves the onset with small steps
    # in stage 2 and covers the long slide in stage 3).
    press = run.stage(1)
    slide = [h for h in run.history if int(h["stage"]) >= 2]
    if not press or not slide:
        raise SystemExit(f"{args.run_dir}: needs a pressing stage 1 and a sliding stage 2 in the history")
    gross = [h for h in slide if h["active_points"] > 0 and h["sliding_points"] == h["active_points"]]
    failure = None if gross else "gross sliding never reached: some contact point sticks in every step"
    use = gross or slide[-1:]
    ratio = sum(abs(h["drive_force_x"]) / abs(h["drive_force_y"]) for h in use) / len(use)
    ratio_tool = sum(abs(h["tool_force_x"]) / abs(h["tool_force_y"]) for h in use) / len(use)
    F_N = sum(abs(h["drive_force_y"]) for h in use) / len(use)
    p_mean = F_N / run.contact_length(run.contact_points(None, label="stage_1"))  # bottom face length
    f = run.parameter("Rigid contact/Friction")
    point = friction_law_eval.evaluate(law, p_mean, float(f["roughness"]), float(f["rubber modulus"]), args.friction_law)
    mu = point["mu_s"]

    measured, expected = {"F_T_over_F_N": ratio}, {"F_T_over_F_N": mu}
    details = {
        "law": law, "mu_s": mu, "p_mean": p_mean, "gross_sliding_steps": [int(h["step"]) for h in gross],
        "F_T_over_F_N_contact_sum": ratio_tool,
        "spread": (max(abs(h["drive_force_x"]) / abs(h["drive_force_y"]) for h in use) -
                   min(abs(h["drive_force_x"]) / abs(h["drive_force_y"]) for h in use)),
        "dofs": run.summary["dofs"], "wall_time": run.summary["wall_time"],
        "method": "mean of |drive_force_x|/|drive_force_y| over the steps after the press in which every active "
                  "contact point slides",
    }

    figure = args.figure or os.path.join(args.run_dir, "sliding_block.png")
    curve = [(1e3 * h["boundary_ux"], abs(h["drive_force_x"]) / abs(h["drive_force_y"]),
              h["sliding_points"] / max(1.0, h["active_points"])) for h in press[-1:] + slide]
    top = max(1.25 * mu, 1e-3)
    commands = f"""
set title "Sliding block on a rigid plane: F_T/F_N = {ratio:.5f} in gross sliding, {{/Symbol m}} = {mu:.4g}"
set xlabel "top displacement along the plane [mm]"
set ylabel "F_T / F_N [-]"
set y2label "fraction of contact points sliding"
set y2tics
set ytics nomirror
set yrange [0:{top:g}]
set y2range [0:1.25]
set key bottom right
plot {mu * (1 - args.tolerance):g} with lines dt 2 lc rgb "#888888" title "{{/Symbol m}} {{/Symbol \\261}} {100 * args.tolerance:g} %", \\
     {mu * (1 + args.tolerance):g} with lines dt 2 lc rgb "#888888" notitle, \\
     {mu:g} with lines lw 2 lc rgb "black" title "{{/Symbol m}} of the law", \\
     DATA:curve using 1:2 with linespoints pt 7 lc rgb "#1f77b4" title "FE: drive reactions F_T/F_N", \\
     DATA:curve using 1:3 axes x1y2 with steps lc rgb "#d62728" title "sliding fraction (right axis)"
"""
    drawn = gnuplot.plot(figure, commands, {"curve": curve})
    details["figure"] = figure if drawn else None
    out = args.report or os.path.join(args.run_dir, "verification.json")
    passed = report.write(out, "sliding_block", measured, expected, args.tolerance, details,
                          units={"F_T_over_F_N": "1"}, failure=failure)
    report.exit_with(passed)


if __name__ == "__main__":
    main()
