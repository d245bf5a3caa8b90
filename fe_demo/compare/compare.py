#!/usr/bin/env python3
"""The comparison run of the forming demo (thesis section 7.2): one scene, several friction laws on
the strip-pad pair, each with and without the limiting displacement.

  compare.py SCENE.prm [--output results/<scene>] [--fe-demo build/bin/fe-demo]
             [--friction-law build/bin/static-friction] [--jobs 2] [--set KEY=VALUE]...

Models: frictionless; Coulomb mu = 0.3; the thesis's published law (deladi2006_Fs_pn_Ra: eqs. 7.1
and 7.2 at the scene's R_a and E); a law fitted for this scene (a sweep of the statistical model
over the pressure box the Coulomb run reaches, at the pad's R_a and E). Every model runs with its
own output folder; a finished model (run.json complete, same inputs) is not run again, so an
interrupted comparison resumes where it stopped (same inputs: the scene file, the law file, the
fe-demo program and the overrides, compared by content). Writes summary.json (SI units), prints a table,
and plots the strip profiles (PNG, gnuplot).
"""
import argparse
import concurrent.futures
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAWS = os.path.join(ROOT, "friction_law", "laws")
FRICTION = "Deformable contact/Friction/"
DELTA_MIN_WITH_DELTA_L = "1e-7"  # delta_min [m] of the models with the law's delta_l


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def file_digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def law_has_delta_l(law):
    if law == "none":
        return False
    with open(law) as f:
        return "delta_l" in json.load(f)


def model_list(fitted_law):
    thesis = os.path.join(LAWS, "deladi2006_Fs_pn_Ra.json")
    models = [("frictionless", "none", True), ("coulomb_0.3", os.path.join(LAWS, "coulomb_0.3.json"), True),
              ("thesis_law", thesis, True), ("thesis_law_no_delta_l", thesis, False)]
    if fitted_law:
        models += [("scene_law", fitted_law, True), ("scene_law_no_delta_l", fitted_law, False)]
    return models


def remove_run_outputs(folder):
    """A rerun that stops early writes fewer files than a finished one: without this, the profiles
    of an older run would stay beside it and be plotted as its own (the scene law's folder also
    keeps its sweep and law file, which stay)."""
    for f in os.listdir(folder):
        if f in ("run.json", "inputs.json", "history.csv") or f.startswith(("profile_", "contact_stage_")):
            os.remove(os.path.join(folder, f))
    shutil.rmtree(os.path.join(folder, "vtu"), ignore_errors=True)


def run_model(args, name, law, with_delta, log):
    out = os.path.join(args.output, name)
    overrides = list(args.set) + [FRICTION + "law=" + law, FRICTION + "limiting displacement=" + ("true" if with_delta else "false")]
    if with_delta and law_has_delta_l(law):
        # The C API floors delta_l at delta_min: the scene's 2.5 um, meant for the laws without
        # delta_l, would hide the laws' own delta_l (0.2-1.7 um), so these models use 0.1 um.
        overrides.append(FRICTION + "delta_min=" + DELTA_MIN_WITH_DELTA_L)
    # What the run depends on: a finished run is reused only if none of it changed.
    inputs = json.dumps({"scene": os.path.abspath(args.scene), "scene_sha256": file_digest(args.scene),
                         "law_sha256": file_digest(law) if law != "none" else None,
                         "fe_demo_sha256": file_digest(args.fe_demo), "overrides": overrides}, sort_keys=True)
    run_json = os.path.join(out, "run.json")
    stamp = os.path.join(out, "inputs.json")
    if os.path.exists(run_json) and os.path.exists(stamp) and open(stamp).read() == inputs:
        done = json.load(open(run_json))
        if done.get("completed"):
            log(f"{name}: already done, kept")
            return done
    os.makedirs(out, exist_ok=True)
    remove_run_outputs(out)
    cmd = [args.fe_demo, args.scene, "--output", out] + sum([["--set", o] for o in overrides], [])
    with open(os.path.join(out, "fe-demo.log"), "w") as err:
        code = subprocess.call(cmd, stdout=err, stderr=err)
    result = json.load(open(run_json)) if os.path.exists(run_json) else {"completed": False}
    if code == 0:
        write_atomically(stamp, inputs)
    result["exit_code"] = code
    log(f"{name}: exit {code}, R_f springback {result.get('R_f_springback')}")
    return result


def pressure_box(run_dir):
    """Pressures of the strip-pad contact points at the end of loading (5th percentile to max)."""
    stages = sorted(f for f in os.listdir(run_dir) if f.startswith("contact_stage_"))
    p = []
    with open(os.path.join(run_dir, stages[-1])) as f:
        header = f.readline().strip().split(",")
        for line in f:
            row = dict(zip(header, line.strip().split(",")))
            if row["pair"] == "deformable" and row["active"] == "1" and float(row["pressure"]) > 0:
                p.append(float(row["pressure"]))
    p.sort()
    return p[int(0.05 * (len(p) - 1))], p[-1]


def fit_scene_law(args, p_min, p_max, roughness, modulus, log):
    """Sweep the statistical model over the reached pressure box around the pad's R_a and E and fit
    a power law (docs/sweep.md): the law is then valid where this scene evaluates it."""
    folder = os.path.join(args.output, "scene_law")
    law = os.path.join(folder, "scene_law.json")
    os.makedirs(folder, exist_ok=True)
    config = json.load(open(os.path.join(ROOT, "friction_law", "sweeps", "table_7_1.json")))
    config["description"] = f"pressure box reached by the scene ({p_min:.3g}-{p_max:.3g} Pa), R_a and E of the pad +-10 %"
    config["pressure"] = {"min": p_min, "max": p_max, "count": 6}
    config["roughness"] = {"min": 0.9 * roughness, "max": 1.1 * roughness, "count": 2}
    config["modulus"] = {"min": 0.9 * modulus, "max": 1.1 * modulus, "count": 2}
    config["surfaces_per_point"] = 2
    # The scene law keeps the model and surfaces it was made with (statistical model, 1 um pixel,
    # beta/dx = 4, common shapes), not the chapter 7 configuration that table_7_1.json now holds.
    config["model"] = "statistical"
    config["independent_surfaces"] = False
    config["surface"] = {"grid_points": 128, "spacing": 1e-6, "correlation_over_spacing": 4}
    cfg = os.path.join(folder, "sweep.json")
    text = json.dumps(config, indent=2) + "\n"
    results = os.path.join(folder, "sweep_results.csv")
    # Finished sweep points are kept only for the same sweep: a new pressure box starts afresh.
    if os.path.exists(results) and (not os.path.exists(cfg) or open(cfg).read() != text):
        os.remove(results)
    write_atomically(cfg, text)
    log(f"scene law: sweep over p = {p_min:.3g}..{p_max:.3g} Pa")
    subprocess.check_call([args.friction_law, "sweep", "--config", cfg, "--results", results, "--quiet"],
                          stdout=subprocess.DEVNULL)
    # --include-invalid: at the scene's pressures (p_n of the order of E) most rows lie past the
    # statistical model's validity (small, separate summit contacts); the fit counts them in its
    # valid_rows, and the law stays the one the comparison has always used (docs/fe-demo.md,
    # known limits) until a model valid there replaces it.
    subprocess.check_call([args.friction_law, "fit", "--results", results, "--output", law, "--name", "scene_law",
                           "--source", cfg, "--include-invalid"], stdout=subprocess.DEVNULL)
    return law


def plot_profiles(args, names):
    png = os.path.join(args.output, "profiles.png")
    lines = []
    # One colour per model: its loaded profile solid and titled, its springback profile dashed.
    for colour, n in enumerate(names, start=1):
        for kind, style in (("loaded", f"lines lc {colour} lw 1.5 title '{n}'"), ("springback", f"lines lc {colour} lw 1.5 dt 2 notitle")):
            f = os.path.join(args.output, n, f"profile_{kind}.csv")
            if os.path.exists(f):
                lines.append(f"'{f}' skip 1 using ($1*1e3):($2*1e3) with {style}")
    if not lines:
        return
    script = (f"set terminal pngcairo noenhanced size 800,800 font 'DejaVu Sans,10'\nset output '{png}.tmp'\n"
              "set datafile separator ','\nset size ratio -1\nset xlabel 'x [mm]'\nset ylabel 'y [mm]'\n"
              "set key inside bottom right box opaque\nset grid\nset title 'Strip mid-line: loaded (solid) and after springback (dashed)'\n"
              "plot " + ", ".join(lines) + "\n")
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.replace(png + ".tmp", png)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("--output")
    ap.add_argument("--fe-demo", default=os.path.join(ROOT, "build", "bin", "fe-demo"))
    ap.add_argument("--friction-law", default=os.path.join(ROOT, "build", "bin", "static-friction"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--set", action="append", default=[], help="scene override passed to every run")
    ap.add_argument("--roughness", type=float, default=0.3e-6, help="R_a of the pad's metal counterface [m]")
    ap.add_argument("--modulus", type=float, default=13.56e6, help="E of the pad rubber [Pa]")
    args = ap.parse_args()
    scene_name = os.path.splitext(os.path.basename(args.scene))[0]
    args.output = args.output or os.path.join("results", scene_name)
    os.makedirs(args.output, exist_ok=True)
    t0 = time.time()
    finished = 0

    def log(msg):
        print(f"[compare {time.time() - t0:6.0f} s] {msg}", file=sys.stderr, flush=True)

    # The models with a fixed law start at once, the Coulomb run first: its pressures set the
    # scene law's box, which is fitted while the others run; the two scene-law models follow.
    results = {}
    fixed = model_list(None)
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(run_model, args, *m, log): m[0] for m in fixed}
        coulomb = next(f for f, name in futures.items() if name == "coulomb_0.3")
        coulomb.result()
        fitted = None
        try:
            p_min, p_max = pressure_box(os.path.join(args.output, "coulomb_0.3"))
            fitted = fit_scene_law(args, p_min, p_max, args.roughness, args.modulus, log)
        except (OSError, ValueError, IndexError, subprocess.CalledProcessError) as e:
            log(f"scene law not fitted: {e}")
        for m in model_list(fitted)[len(fixed):]:
            futures[pool.submit(run_model, args, *m, log)] = m[0]
        for fut in concurrent.futures.as_completed(futures):
            results[futures[fut]] = fut.result()
            finished += 1
            elapsed = time.time() - t0
            log(f"{finished}/{len(futures)} models done, ETA {elapsed / finished * (len(futures) - finished):.0f} s")
    order = [m[0] for m in model_list(fitted)]
    keys = ["name", "R_f_loaded", "R_f_springback", "p_max", "p_mean", "mu_mean", "out_of_range", "newton_iterations", "wall_time"]
    summary = {"scene": scene_name, "units": {"R_f": "m", "p": "Pa", "wall_time": "s"}, "models": []}
    for n in order:
        r = results[n]
        entry = {k: r.get(k) for k in keys}
        entry["name"] = n
        entry["completed"] = bool(r.get("completed"))
        entry["max_penetration_ratio"] = r.get("max_penetration_ratio")
        summary["models"].append(entry)
    write_atomically(os.path.join(args.output, "summary.json"), json.dumps(summary, indent=2) + "\n")
    fmt = lambda v, s=1.0, d=3: "—" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v * s:.{d}f}"
    print(f"{'model':24s} {'R_f loaded':>11s} {'R_f spring':>11s} {'p_max':>8s} {'p_mean':>8s} {'mu_mean':>8s} {'out':>5s} {'Newton':>7s} {'time':>7s}")
    print(f"{'':24s} {'[mm]':>11s} {'[mm]':>11s} {'[MPa]':>8s} {'[MPa]':>8s} {'[-]':>8s} {'':>5s} {'':>7s} {'[s]':>7s}")
    for e in summary["models"]:
        print(f"{e['name']:24s} {fmt(e['R_f_loaded'], 1e3, 2):>11s} {fmt(e['R_f_springback'], 1e3, 2):>11s} "
              f"{fmt(e['p_max'], 1e-6, 2):>8s} {fmt(e['p_mean'], 1e-6, 2):>8s} {fmt(e['mu_mean'], 1, 3):>8s} "
              f"{e['out_of_range'] if e['out_of_range'] is not None else '—':>5} {e['newton_iterations'] or 0:>7d} {fmt(e['wall_time'], 1, 0):>7s}"
              + ("" if e["completed"] else "  (stopped)"))
    plot_profiles(args, order)
    # Stopped models are reported in the table and summary.json (completed: false); the exit
    # status is for failures of the comparison itself.
    return 0


if __name__ == "__main__":
    sys.exit(main())
