#!/usr/bin/env python3
"""Figure of the convergence study (scripts/fe_convergence_study.sh): R_f after springback against
the number of dofs, Coulomb 0.3 and the thesis law on the three meshes, the half-step runs and the
default mesh at half and twice the penalty as separate points. Writes OUT/convergence.png (gnuplot, mm on the axis; the run.json files are SI).
  python3 scripts/fe_convergence_plot.py [OUT]   (default results/fe_convergence)"""
import json
import os
import subprocess
import sys


def point(out, run):
    try:
        d = json.load(open(os.path.join(out, run, "run.json")))
    except OSError:
        return None
    return None if d["R_f_springback"] is None else (d["dofs"], d["R_f_springback"] * 1e3)


def series(out, runs):
    rows = [p for p in (point(out, r) for r in runs) if p]
    return "\n".join(f"{n} {r:.5f}" for n, r in rows) + "\ne\n"


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "results/fe_convergence"
    curves = [("Coulomb 0.3, 112 steps", ["default", "medium", "fine"], "linespoints pt 7 lc 1"),
              ("Coulomb 0.3, 224 steps", ["default_half_step", "medium_half_step"], "points pt 6 ps 2 lc 1"),
              ("thesis law, 112 steps", ["thesis_default", "thesis_medium", "thesis_fine"], "linespoints pt 5 lc 2"),
              ("Coulomb 0.3, default mesh, penalty x1/2 and x2", ["penalty_half", "penalty_double"], "points pt 4 ps 1.5 lc 3"),
              ("thesis law, default mesh, penalty x1/2 and x2", ["thesis_penalty_half", "thesis_penalty_double"],
               "points pt 8 ps 1.5 lc 4")]
    png = os.path.join(out, "convergence.png")
    script = (f"set terminal pngcairo noenhanced size 800,550 font 'DejaVu Sans,10'\nset output '{png}.tmp'\n"
              "set logscale x\nset xlabel 'dofs'\nset ylabel 'R_f after springback [mm]'\nset grid\n"
              "set key outside bottom center horizontal maxcols 2 box\nset title 'Formed radius against mesh and step size (default scene)'\n"
              "plot " + ", ".join(f"'-' using 1:2 with {style} lw 1.5 title '{name}'" for name, _, style in curves) + "\n"
              + "".join(series(out, runs) for _, runs, _ in curves))
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.replace(png + ".tmp", png)
    print(png)


if __name__ == "__main__":
    main()
