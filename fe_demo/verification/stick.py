#!/usr/bin/env python3
"""Stick-test verification: gross sliding of a pressed rubber block starts at the law's
limiting displacement delta_l(p) (fe_demo/scenes/stick.prm).

With a limiting displacement, every contact point is a tangential spring k(p) = tau_s/delta_l
until its stretch reaches delta_l, then slides at tau_s. So F_T against u, the mean tangential
displacement of the bottom contact points (x - X, less its value at the end of the press), is
a line of slope K = k L (L the contact length) up to the plateau F_s, and the onset
u* = F_s/K is delta_l at the mean pressure. Measured: K fitted through the origin to the steps
in which no point slides yet; F_s the mean F_T over the steps in which every point slides.
Expected: delta_l(F_N/L) from static-friction eval with the run's law, R_a and E. Exit code 1
when |u*/delta_l - 1| exceeds the tolerance (5 %).

    stick.py RUN_DIR [--report JSON] [--figure PNG] [--tolerance FRACTION] [--friction-law EXE]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import friction_law_eval  # noqa: E402
import gnuplot  # noqa: E402
import report  # noqa: E402
from run_data import Run  # noqa: E402


def mean_slide(points):
    return sum(p["x"] - p["X"] for p in points) / len(points)


def main():
    ap = report.argument_parser(__doc__, "stick", 0.05)
    ap.add_argument("--friction-law", help="the friction-law executable (default build/bin/static-friction)")
    args = ap.parse_args()
    run = Run(args.run_dir)
    law = run.summary["rigid_law"]
    if not law:
        raise SystemExit(f"{args.run_dir}: the rigid pair has no friction law")
    press, drag = run.stage(1), [h for h in run.history if int(h["stage"]) >= 2]
    if not press or not drag:
        raise SystemExit(f"{args.run_dir}: needs a pressing stage 1 and a dragging stage 2")

    start = run.contact_points(int(press[-1]["step"]))
    u0 = mean_slide(start)
    length = run.contact_length(start)
    n_points = len(start)
    rows = []
    for h in drag:
        pts = run.contact_points(int(h["step"]))
        rows.append({"step": int(h["step"]), "u": mean_slide(pts) - u0, "F_T": abs(h["drive_force_x"]),
                     "F_N": abs(h["drive_force_y"]), "sliding": int(h["sliding_points"]),
                     "active": int(h["active_points"]), "p": [p["pressure"] for p in pts],
                     "off_box": sum(1 for p in pts if p["active"] > 0 and p["law_status"] != 0)})
    stick = [r for r in rows if r["sliding"] == 0 and r["u"] > 0.0]
    gross = [r for r in rows if r["active"] == n_points and r["sliding"] == n_points]
    failure = None
    if len(stick) < 3:
        failure = f"only {len(stick)} steps before the first point slides: refine stage 2"
    if not gross:
        failure = "gross sliding never reached (some point sticks in every step): drag further"
    if failure:
        stick = stick or rows[:1]
        gross = gross or rows[-1:]
    K = sum(r["F_T"] * r["u"] for r in stick) / sum(r["u"] ** 2 for r in stick)
    linearity = max(abs(r["F_T"] / (K * r["u"]) - 1.0) for r in stick)
    F_s = sum(r["F_T"] for r in gross) / len(gross)
    F_N = sum(r["F_N"] for r in gross) / len(gross)
    u_star = F_s / K
    p_mean = F_N / length
    f = run.parameter("Rigid contact/Friction")
    R_a, E = float(f["roughness"]), float(f["rubber modulus"])
    point = friction_law_eval.evaluate(law, p_mean, R_a, E, args.friction_law)
    delta_l = point["delta_l"]
    onset = gross[0]

    measured, expected = {"onset_displacement": u_star}, {"onset_displacement": delta_l}
    details = {
        "law": law, "R_a": R_a, "E": E, "p_mean": p_mean, "law_in_range_at_p_mean": point["in_range"],
        "contact_length": length, "stick_slope": K, "stick_slope_expected": point["tau_s"] / delta_l * length,
        "stick_branch_nonlinearity": linearity, "stick_steps": len(stick),
        "F_s": F_s, "F_s_over_tau_s_L": F_s / (point["tau_s"] * length), "mu_s_at_p_mean": point["mu_s"],
        "first_gross_sliding_step": onset["step"], "p_range_at_gross_sliding": [min(onset["p"]), max(onset["p"])],
        "points_outside_the_law_box": max(r["off_box"] for r in rows),
        "dofs": run.summary["dofs"], "wall_time": run.summary["wall_time"],
        "method": "u* = F_s/K: K fitted through the origin to F_T(u) over the steps with no sliding point, "
                  "F_s the mean F_T over the steps in which every point slides; expected delta_l(F_N/L)",
    }

    figure = args.figure or os.path.join(args.run_dir, "stick.png")
    um = 1e6
    xmax = 4.0 * delta_l * um
    phase = lambda r: "stick" if r["sliding"] == 0 else ("gross" if r in gross else "partial")  # noqa: E731
    tables = {name: [(0.0, 0.0)] * (name == "stick") + [(um * r["u"], r["F_T"]) for r in rows if phase(r) == name]
              for name in ("stick", "partial", "gross")}
    umax = max(um * r["u"] for r in rows)
    tables["model"] = [(0.0, 0.0), (um * u_star, F_s), (umax, F_s)]
    curves = f"""DATA:model with lines lw 1 lc rgb "#555555" title sprintf("bilinear: K = %.4g N/m per {{/Symbol m}}m, F_s = %.4g N/m", {K / um}, {F_s}), \\
     DATA:stick with linespoints pt 7 ps 0.7 lc rgb "#1f77b4" title "FE, every point sticks", \\
     DATA:partial with linespoints pt 9 ps 0.8 lc rgb "#ff7f0e" title "FE, partial slip", \\
     DATA:gross with linespoints pt 5 ps 0.7 lc rgb "#d62728" title "FE, gross sliding"
"""
    law_name = os.path.basename(law).replace("_", "\\\\_")  # gnuplot's enhanced text: _ is a subscript
    # Left: the stick branch and the onset on a linear scale; right: the whole drag on a log
    # scale, where the slow rise to the plateau (the leading corner sticks longest) shows.
    commands = f"""
set multiplot layout 1,2 title "Stick test, {law_name}: onset u* = F_s/K = {um * u_star:.4f} {{/Symbol m}}m, {{/Symbol d}}_l(p_{{mean}} = {p_mean:.4g} Pa) = {um * delta_l:.4f} {{/Symbol m}}m"
set xlabel "mean tangential displacement of the bottom contact points u [{{/Symbol m}}m]"
set ylabel "F_T [N/m]"
set yrange [0:{1.15 * F_s:g}]
set key bottom right
set arrow 1 from {um * delta_l:g}, graph 0 to {um * delta_l:g}, graph 1 nohead dt 2 lw 2 lc rgb "black"
set label 1 "{{/Symbol d}}_l(p_{{mean}})" at {um * delta_l:g}, graph 0.55 offset 0.5, 0
set xrange [0:{xmax:g}]
plot {curves}
set logscale x
set xrange [{0.02 * um * delta_l:g}:{1.5 * umax:g}]
plot {curves}
unset multiplot
"""
    drawn = gnuplot.plot(figure, commands, tables, size=(1400, 600))
    details["figure"] = figure if drawn else None
    out = args.report or os.path.join(args.run_dir, "verification.json")
    passed = report.write(out, "stick", measured, expected, args.tolerance, details,
                          units={"onset_displacement": "m"}, failure=failure)
    report.exit_with(passed)


if __name__ == "__main__":
    main()
