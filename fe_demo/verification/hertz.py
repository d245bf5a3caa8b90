#!/usr/bin/env python3
"""Hertz verification: rigid cylinder on the pad rubber, plane strain (fe_demo/scenes/hertz.prm).

Reads an fe-demo output directory (run with Output/every = 1), fits the Hertz ellipse
p^2 = p0^2 (1 - x^2/a^2) to the contact pressures of every step, divides a and p0 by Hertz's
values at that step's load, interpolates those ratios to the target load P = 1 N/mm on the full
cylinder and compares: |a/a_H - 1| and |p0/p0_H - 1| within the tolerance. Why ratios: a and p0
grow like sqrt(P) while the FE's deviation from Hertz changes slowly with P, so interpolating
the ratio between the two steps that bracket the target is far more accurate than
interpolating a or p0 themselves. Writes verification.json and the figure; exit code 1 when
outside the tolerance.

    hertz.py RUN_DIR [--report JSON] [--figure PNG] [--load N_PER_M] [--tolerance FRACTION]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import contact_zone  # noqa: E402
import gnuplot  # noqa: E402
import johnson  # noqa: E402
import report  # noqa: E402
from run_data import Run, pair  # noqa: E402


def step_measurement(run, h, half_model):
    """Fitted a, p0 and the edge half-width of one step, in the tool's frame (x from the
    cylinder's current centre line)."""
    centre_x = pair(run.parameter("Tool/position"))[0] + h["tool_ux"]
    pts = run.contact_points(int(h["step"]))
    xs = [p["x"] - centre_x for p in pts]
    rows = sorted(zip(xs, pts), key=lambda r: r[0])
    active = [(x, p["pressure"]) for x, p in rows if p["active"] > 0]
    ax, ap = [x for x, _ in active], [p for _, p in active]
    if half_model:
        ax, ap = contact_zone.mirrored(ax, ap)
    a_fit, p0_fit, x0 = contact_zone.fit_ellipse(ax, ap)
    all_x = [x for x, _ in rows]
    flags = [p["active"] for _, p in rows]
    if half_model:
        all_x, flags = contact_zone.mirrored(all_x, flags)
    edge = contact_zone.edges(list(zip(all_x, flags)), lambda r: r[1] > 0)
    a_edge = 0.5 * (edge[1] - edge[0]) if edge else 0.0
    return {"a_fit": a_fit, "p0_fit": p0_fit, "x0": x0, "a_edge": a_edge,
            "points": [(x, p["pressure"], p["active"]) for x, p in rows]}


def main():
    ap = report.argument_parser(__doc__, "hertz", 0.05)
    ap.add_argument("--load", type=float, default=1000.0, help="target P on the full cylinder [N/m] (1 N/mm)")
    args = ap.parse_args()
    run = Run(args.run_dir)

    G, nu = run.number("Pad/shear modulus"), run.number("Pad/Poisson's ratio")
    R = run.number("Tool/radius")
    e_star = johnson.contact_modulus(G, nu)
    first = run.contact_points(int(run.history[0]["step"]))
    half_model = min(p["X"] for p in first) >= -1e-12  # all reference points on x >= 0
    factor = 2.0 if half_model else 1.0  # load on the full cylinder

    steps = []
    for h in run.history:
        P = factor * abs(h["tool_force_y"])
        if P <= 0.0 or h["active_points"] < 3:
            continue
        m = step_measurement(run, h, half_model)
        m.update(step=int(h["step"]), P=P, a_hertz=johnson.hertz_half_width(P, R, e_star),
                 p0_hertz=johnson.hertz_peak_pressure(P, R, e_star))
        m["ratio_a"], m["ratio_p0"] = m["a_fit"] / m["a_hertz"], m["p0_fit"] / m["p0_hertz"]
        steps.append(m)

    target = args.load
    a_t, p0_t = johnson.hertz_half_width(target, R, e_star), johnson.hertz_peak_pressure(target, R, e_star)
    failure = None
    below = [s for s in steps if s["P"] <= target]
    above = [s for s in steps if s["P"] >= target]
    if not below or not above:
        failure = (f"the run's loads {steps[0]['P'] if steps else 0:.4g}-{steps[-1]['P'] if steps else 0:.4g} N/m "
                   f"do not bracket the target {target:.4g} N/m")
        lo = hi = min(steps, key=lambda s: abs(s["P"] - target))
    else:
        lo, hi = below[-1], above[0]
    w = 0.0 if hi["P"] == lo["P"] else (target - lo["P"]) / (hi["P"] - lo["P"])
    ratio_a = lo["ratio_a"] + w * (hi["ratio_a"] - lo["ratio_a"])
    ratio_p0 = lo["ratio_p0"] + w * (hi["ratio_p0"] - lo["ratio_p0"])

    measured = {"a": ratio_a * a_t, "p0": ratio_p0 * p0_t}
    expected = {"a": a_t, "p0": p0_t}
    details = {
        "E_star": e_star, "R": R, "half_model": half_model, "target_load": target,
        "bracketing_steps": [lo["step"], hi["step"]],
        "dofs": run.summary["dofs"], "wall_time": run.summary["wall_time"],
        "steps": [{k: s[k] for k in ("step", "P", "a_fit", "a_edge", "p0_fit", "a_hertz", "p0_hertz", "x0")}
                  for s in steps],
        "method": "ellipse fit of p^2 over the active Gauss points; a/a_H and p0/p0_H interpolated "
                  "linearly in P to the target load",
    }

    figure = args.figure or os.path.join(args.run_dir, "hertz.png")
    near = min(steps, key=lambda s: abs(s["P"] - target))
    fe_active = [(1e3 * x, 1e-6 * p) for x, p, act in near["points"] if act > 0]
    fe_open = [(1e3 * x, 1e-6 * p) for x, p, act in near["points"] if act <= 0 and abs(x) < 2.0 * near["a_hertz"]]
    ellipse = [(1e3 * x, 1e-6 * johnson.hertz_pressure(x, near["p0_hertz"], near["a_hertz"]))
               for x in (near["a_hertz"] * (i / 200.0 - 1.0) * 1.2 for i in range(401))]
    xmin = -1.5e3 * near["a_hertz"] if not half_model else 0.0
    commands = f"""
set title "Hertz, plane strain: rigid cylinder R = {1e3 * R:g} mm on rubber (E* = {1e-6 * e_star:.3g} MPa), step {near['step']}, P = {near['P']:.4g} N/m"
set xlabel "x - x_{{cylinder}} [mm]"
set ylabel "contact pressure p [MPa]"
set xrange [{xmin:g}:{1.5e3 * near['a_hertz']:g}]
set yrange [0:*]
set key bottom left Left reverse
plot DATA:ellipse with lines lw 2 lc rgb "black" title sprintf("Hertz: a = %.3f mm, p_0 = %.3f MPa", {1e3 * near['a_hertz']}, {1e-6 * near['p0_hertz']}), \\
     DATA:active with points pt 7 ps 0.9 lc rgb "#1f77b4" title sprintf("FE Gauss points (fit: a = %.3f mm, p_0 = %.3f MPa)", {1e3 * near['a_fit']}, {1e-6 * near['p0_fit']}), \\
     DATA:open with points pt 6 ps 0.9 lc rgb "#999999" title "FE, open"
"""
    drawn = gnuplot.plot(figure, commands, {"ellipse": ellipse, "active": fe_active, "open": fe_open})
    details["figure"] = figure if drawn else None
    out = args.report or os.path.join(args.run_dir, "verification.json")
    passed = report.write(out, "hertz", measured, expected, args.tolerance, details,
                          units={"a": "m", "p0": "Pa"}, failure=failure)
    report.exit_with(passed)


if __name__ == "__main__":
    main()
