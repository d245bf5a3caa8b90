#!/usr/bin/env python3
"""Cattaneo–Mindlin verification: the rigid cylinder of the Hertz scene, pressed to P and then
moved sideways with Coulomb friction (fe_demo/scenes/mindlin.prm, full model).

For every step of the tangential stage: Q = |tool_force_x|, P = |tool_force_y|, mu from the
contact points (the law's mu_s(p)); the contact half-width a from the ellipse fit of the
pressures (contact_zone.py) and the stick half-width c from the run of active, non-sliding
Gauss points around the centre (its edges halfway to the first sliding neighbours). At the step
whose Q/(mu P) is nearest the target 0.5 the measured c/a is compared with
sqrt(1 - Q/(mu P)) at that step's own Q/(mu P). Writes verification.json and the figure
(traction against x with the Cattaneo–Mindlin distribution, sticking points marked); exit code
1 when outside the tolerance.

    mindlin.py RUN_DIR [--report JSON] [--figure PNG] [--ratio Q_OVER_MU_P] [--tolerance FRACTION]
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import contact_zone  # noqa: E402
import gnuplot  # noqa: E402
import johnson  # noqa: E402
import report  # noqa: E402
from run_data import Run, pair  # noqa: E402


def step_measurement(run, h):
    cx0, cy0 = pair(run.parameter("Tool/position"))
    cx, cy = cx0 + h["tool_ux"], cy0 + h["tool_uy"]
    pts = sorted(run.contact_points(int(h["step"])), key=lambda p: p["x"])
    rows = []
    drag = math.copysign(1.0, -h["tool_force_x"])  # direction of Q on the body
    for p in pts:
        dx, dy = p["x"] - cx, p["y"] - cy
        r = math.hypot(dx, dy)
        n_y = dy / r
        # Friction on the body is -tau t with t = (n_y, -n_x) (rigid_surface.hpp): its x part is
        # -tau n_y; signed so that positive is the direction of Q on the body.
        q = -p["traction"] * n_y * drag
        rows.append({"x": dx, "p": p["pressure"], "q": q, "active": p["active"] > 0,
                     "sliding": p["sliding"] > 0, "mu": p["mu"]})
    active = [r for r in rows if r["active"]]
    a, p0, x0 = contact_zone.fit_ellipse([r["x"] for r in active], [r["p"] for r in active])
    mus = [r["mu"] for r in active if r["mu"] > 0]
    if not mus:
        raise SystemExit(f"step {int(h['step'])}: no active point has a friction coefficient (frictionless scene?)")
    mu = sum(mus) / len(mus)
    stick = contact_zone.edges([(r["x"], r) for r in rows], lambda t: t[1]["active"] and not t[1]["sliding"])
    c = 0.5 * (stick[1] - stick[0]) if stick else 0.0
    c_centre = 0.5 * (stick[1] + stick[0]) if stick else float("nan")
    Q, P = abs(h["tool_force_x"]), abs(h["tool_force_y"])
    return {"step": int(h["step"]), "Q": Q, "P": P, "mu": mu, "ratio": Q / (mu * P), "a": a, "p0": p0,
            "x0": x0, "c": c, "c_centre": c_centre, "c_over_a": c / a, "rows": rows}


def main():
    ap = report.argument_parser(__doc__, "mindlin", 0.10)
    ap.add_argument("--ratio", type=float, default=0.5, help="target Q/(mu P)")
    args = ap.parse_args()
    run = Run(args.run_dir)
    G, nu = run.number("Pad/shear modulus"), run.number("Pad/Poisson's ratio")
    R = run.number("Tool/radius")
    e_star = johnson.contact_modulus(G, nu)

    tangential = [h for h in run.stage(2) if abs(h["tool_force_x"]) > 0.0]
    if not tangential:
        raise SystemExit(f"{args.run_dir}: no tangential stage (stage 2) in the history")
    steps = [step_measurement(run, h) for h in tangential]
    best = min(steps, key=lambda s: abs(s["ratio"] - args.ratio))
    failure = None
    if abs(best["ratio"] - args.ratio) > 0.05:
        failure = (f"no step near Q/(mu P) = {args.ratio}: nearest {best['ratio']:.3f} at step {best['step']}; "
                   "give the tangential stage more steps or a larger displacement")
    expected_ratio = johnson.stick_ratio(best["ratio"])
    measured = {"c_over_a": best["c_over_a"]}
    expected = {"c_over_a": expected_ratio}

    a_h = johnson.hertz_half_width(best["P"], R, e_star)
    p0_h = johnson.hertz_peak_pressure(best["P"], R, e_star)
    details = {
        "step": best["step"], "Q": best["Q"], "P": best["P"], "mu": best["mu"], "Q_over_mu_P": best["ratio"],
        "a_fit": best["a"], "p0_fit": best["p0"], "c": best["c"], "stick_zone_centre": best["c_centre"],
        "a_hertz": a_h, "p0_hertz": p0_h, "dundurs_beta": johnson.dundurs_beta(nu),
        "dofs": run.summary["dofs"], "wall_time": run.summary["wall_time"],
        "delta_min": run.number("Rigid contact/Friction/delta_min"),
        "steps": [{k: s[k] for k in ("step", "Q", "P", "ratio", "a", "c", "c_over_a", "c_centre")} for s in steps],
        "method": "c: half-width of the run of active non-sliding Gauss points around x = 0 (edges halfway "
                  "to the first sliding neighbours); a: ellipse fit of p^2; at the step nearest the target Q/(mu P)",
    }

    figure = args.figure or os.path.join(args.run_dir, "mindlin.png")
    mu, c_h = best["mu"], a_h * expected_ratio
    closed = [(1e3 * x, 1e-3 * johnson.mindlin_traction(x, mu, p0_h, a_h, c_h))
              for x in (a_h * (i / 300.0 - 1.0) * 1.1 for i in range(601))]
    limit = [(1e3 * x, 1e-3 * mu * johnson.hertz_pressure(x, p0_h, a_h))
             for x in (a_h * (i / 300.0 - 1.0) * 1.1 for i in range(601))]
    rows = [r for r in best["rows"] if abs(r["x"]) < 1.5 * a_h]
    slip_pts = [(1e3 * r["x"], 1e-3 * r["q"]) for r in rows if r["active"] and r["sliding"]]
    stick_pts = [(1e3 * r["x"], 1e-3 * r["q"]) for r in rows if r["active"] and not r["sliding"]]
    commands = f"""
set title "Cattaneo-Mindlin, plane strain: step {best['step']}, Q/({{/Symbol m}}P) = {best['ratio']:.3f}, c/a = {best['c_over_a']:.3f} (FE) vs {expected_ratio:.3f}"
set xlabel "x - x_{{cylinder}} [mm]"
set ylabel "tangential traction q on the rubber [kPa]"
set xrange [{-1.5e3 * a_h:g}:{1.5e3 * a_h:g}]
set key below maxrows 2
set arrow from {-1e3 * c_h:g}, graph 0 to {-1e3 * c_h:g}, graph 1 nohead dt 2 lc rgb "black"
set arrow from {1e3 * c_h:g}, graph 0 to {1e3 * c_h:g}, graph 1 nohead dt 2 lc rgb "black"
plot DATA:limit with lines lw 1 dt 3 lc rgb "black" title sprintf("{{/Symbol m}} p, Hertz (a = %.3f mm)", {1e3 * a_h}), \\
     DATA:closed with lines lw 2 lc rgb "black" title sprintf("Cattaneo-Mindlin, c = %.3f mm", {1e3 * c_h}), \\
     DATA:slip with points pt 7 ps 0.9 lc rgb "#d62728" title "FE, sliding", \\
     DATA:stick with points pt 5 ps 0.9 lc rgb "#1f77b4" title sprintf("FE, sticking (c = %.3f mm)", {1e3 * best['c']})
"""
    drawn = gnuplot.plot(figure, commands, {"closed": closed, "limit": limit, "slip": slip_pts, "stick": stick_pts},
                         size=(900, 650))
    details["figure"] = figure if drawn else None
    out = args.report or os.path.join(args.run_dir, "verification.json")
    passed = report.write(out, "mindlin", measured, expected, args.tolerance, details,
                          units={"c_over_a": "1"}, failure=failure)
    report.exit_with(passed)


if __name__ == "__main__":
    main()
