#!/usr/bin/env python3
"""The CalculiX cross-check of the forming demo's default scene (docs/fe-demo-calculix.md).

For each case: the deck (calculix_deck.py), one ccx run (OMP_NUM_THREADS=1, log in the case's
folder), the strip mid-line in the demo's profile format (ccx_midline.py), and R_f loaded and
after springback by the demo's own measurement (build/bin/fe-demo-measure). The demo's runs of
the same scene are measured by the same tool. One case at a time; a case whose run finished
with the same deck settings is kept, so an interrupted study resumes. Writes
results/crosscheck/summary.json and summary.csv.

    nohup python3 fe_demo/crosscheck/study.py > results/crosscheck/study.log 2>&1 &
    python3 fe_demo/crosscheck/study.py --cases coulomb_0.3,coulomb_0.1 --steps 56

Not a CI test: one CalculiX case takes 10-20 minutes on this machine.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import calculix_deck  # noqa: E402
import ccx_midline  # noqa: E402

# Each case changes one thing against the baseline of its friction coefficient.
CASES = {
    "coulomb_0.3": [],
    "coulomb_0.3_stroke_25": ["--stroke", "25e-3"],
    # At 0.5 mm increments ccx stops at 68 % of the stroke (too many cut-backs); at 0.25 mm it runs.
    "coulomb_0.1_stroke_25": ["--pad-friction", "0.1", "--stroke", "25e-3", "--steps", "112"],
    "coulomb_0.3_stroke_25_remove_tools": ["--stroke", "25e-3", "--release", "remove-tools"],
    "coulomb_0.3_stroke_25_separate_tools": ["--stroke", "25e-3", "--release", "separate-tools", "--release-increment", "0.02"],
    "coulomb_0.1": ["--pad-friction", "0.1"],
    "coulomb_0.3_strip_CPE8R": ["--strip-element", "CPE8R"],
    "coulomb_0.3_node_to_surface": ["--contact", "node"],
    "coulomb_0.3_stick_x10": ["--stick-pressure", "20e6"],
    # The stick slope matched to the demo's at the scene's mean pressure once contact has formed.
    "coulomb_0.3_stroke_25_stick_20MPa": ["--stroke", "25e-3", "--stick-pressure-after", "20e6"],
    # Matched at 6.32 MPa: 10^0.5 times stiffer than the default, 10^0.5 softer than the demo's at 20 MPa.
    "coulomb_0.3_stroke_25_stick_6MPa": ["--stroke", "25e-3", "--stick-pressure", "6.32e6"],
    "coulomb_0.1_stroke_25_stick_20MPa": ["--pad-friction", "0.1", "--stroke", "25e-3", "--stick-pressure-after", "20e6"],
    "coulomb_0.3_stroke_25_separate_frictionless": ["--stroke", "25e-3", "--release", "separate-frictionless"],
    "coulomb_0.3_pad_CPE8": ["--pad-element", "CPE8"],
    "coulomb_0.3_steps_112": ["--steps", "112"],
    "coulomb_0.3_pad_CPE8_steps_112": ["--pad-element", "CPE8", "--steps", "112"],
    "coulomb_0.3_steps_224": ["--steps", "224"],
    "coulomb_0.3_stroke_25_steps_112": ["--stroke", "25e-3", "--steps", "112"],
    # Where the increment dependence sits: the strip-pad pair frictionless (the punch keeps 0.1).
    "frictionless_stroke_25": ["--pad-friction", "0", "--stroke", "25e-3"],
    "frictionless_stroke_25_steps_112": ["--pad-friction", "0", "--stroke", "25e-3", "--steps", "112"],
    "coulomb_0.3_stroke_25_pad_CPE8": ["--stroke", "25e-3", "--pad-element", "CPE8"],
}
# The demo's runs (--set overrides, paths relative to the repository root): the two baselines and
# the demo's side of the controlled comparisons: a stick spring as soft as CalculiX's at 20 MPa
# (delta_min x 10 on both pairs), and the release in 4 steps instead of 16.
LAW = "Deformable contact/Friction/law=friction_law/laws/"
SOFT_STICK = ["Deformable contact/Friction/delta_min=2.5e-5", "Rigid contact/Friction/delta_min=2.5e-5"]
STROKE_25 = ["Loading/Stage 1/tool displacement=0, -25e-3", "Loading/Stage 1/steps=100"]
DEMO_CASES = {
    "coulomb_0.3": [LAW + "coulomb_0.3.json"],
    "coulomb_0.1": [LAW + "coulomb_0.1_metal.json"],
    "coulomb_0.3_delta_min_x10": [LAW + "coulomb_0.3.json"] + SOFT_STICK,
    "coulomb_0.1_delta_min_x10": [LAW + "coulomb_0.1_metal.json"] + SOFT_STICK,
    "coulomb_0.3_release_steps_4": [LAW + "coulomb_0.3.json", "Loading/release steps=4"],
    "coulomb_0.3_stroke_25": [LAW + "coulomb_0.3.json"] + STROKE_25,
    "coulomb_0.1_stroke_25": [LAW + "coulomb_0.1_metal.json"] + STROKE_25,
    "coulomb_0.3_stroke_25_delta_min_x10": [LAW + "coulomb_0.3.json"] + STROKE_25 + SOFT_STICK,
}
DEMO_CASES["frictionless_stroke_25"] = ["Deformable contact/Friction/law=none"] + STROKE_25
DEMO_CASES["coulomb_0.1_stroke_25_delta_min_x10"] = DEMO_CASES["coulomb_0.1_stroke_25"] + SOFT_STICK
# The deck's constant stick slope (0.3 x 2 MPa / 2.5 um) matched at the contact's highest and lowest
# pressure, 28 and 10 MPa, instead of 20 MPa: delta_min = 35 and 12.5 um.
for delta_min in ("3.5e-5", "1.25e-5"):
    DEMO_CASES["coulomb_0.3_delta_min_" + delta_min] = DEMO_CASES["coulomb_0.3"] + [
        "Deformable contact/Friction/delta_min=" + delta_min, "Rigid contact/Friction/delta_min=" + delta_min]
# The deck's friction regularisation in the demo: Coulomb with a stick spring of CalculiX's constant
# stiffness (fe_demo/crosscheck/laws: delta_l proportional to p_n) on both pairs, delta_min 0.25 um
# so that the floor acts only below 0.2 MPa.
CONSTANT_STICK = "fe_demo/crosscheck/laws/coulomb_%s_constant_stick.json"
for pad_mu, stroke in (("0.3", []), ("0.3", STROKE_25), ("0.1", STROKE_25)):
    name = "coulomb_%s%s_constant_stick" % (pad_mu, "_stroke_25" if stroke else "")
    DEMO_CASES[name] = ["Deformable contact/Friction/law=" + CONSTANT_STICK % pad_mu,
                        "Rigid contact/Friction/law=" + CONSTANT_STICK % "0.1",
                        "Deformable contact/Friction/delta_min=2.5e-7", "Rigid contact/Friction/delta_min=2.5e-7"] + stroke
DEMO_CASES["coulomb_0.3_constant_stick_steps_224"] = DEMO_CASES["coulomb_0.3_constant_stick"] + ["Loading/Stage 1/steps=224"]
# The pad's volumetric term at the Gauss points (as CalculiX's fully integrated CPE8) instead of on
# the element mean of J.
DEMO_CASES["coulomb_0.3_constant_stick_pad_full_integration"] = DEMO_CASES["coulomb_0.3_constant_stick"] + [
    "Pad/mean dilatation=false"]
# The demo's dependence on its stick spring: delta_min on both pairs from 0.079 to 7.9 um at the
# 25 mm stroke (2.5 and 25 um are the cases above).
for delta_min in ("7.9e-8", "2.5e-7", "7.9e-7", "7.9e-6"):
    DEMO_CASES["coulomb_0.3_stroke_25_delta_min_" + delta_min] = DEMO_CASES["coulomb_0.3_stroke_25"] + [
        "Deformable contact/Friction/delta_min=" + delta_min, "Rigid contact/Friction/delta_min=" + delta_min]


def measure(run_dir, tool):
    out = subprocess.run([tool, run_dir], capture_output=True, text=True)
    if out.returncode != 0:
        return {"measure_error": out.stderr.strip()}
    return json.loads(out.stdout)


def ccx_finished(run_dir):
    """ccx.log is renamed from ccx.log.part when ccx has ended, converged or not: either is kept."""
    return os.path.exists(os.path.join(run_dir, "ccx.log"))


def run_ccx_case(name, extra, args):
    run_dir = os.path.join(args.results, "ccx", name)
    deck_args = calculix_deck.parse(["--output", run_dir, "--steps", str(args.steps)] + extra)
    wanted = {k: v for k, v in vars(deck_args).items() if k != "output"}
    settings = os.path.join(run_dir, "deck.json")
    # Options added to the deck later take their defaults in a run that predates them.
    defaults = {k: v for k, v in vars(calculix_deck.parse(["--output", run_dir])).items() if k != "output"}
    # deck.json also holds values derived from the options (the step end times): compare the options.
    saved = dict(defaults, **json.load(open(settings))) if os.path.exists(settings) else {}
    kept = ccx_finished(run_dir) and {k: saved.get(k) for k in wanted} == wanted
    if not kept:
        os.makedirs(run_dir, exist_ok=True)
        for f in ("profile_loaded.csv", "profile_springback.csv", "ccx.log"):
            if os.path.exists(os.path.join(run_dir, f)):
                os.remove(os.path.join(run_dir, f))
        calculix_deck.write_deck(deck_args, run_dir)
        print("%s: ccx running in %s" % (name, run_dir), flush=True)
        start = time.time()
        env = dict(os.environ, OMP_NUM_THREADS="1")
        with open(os.path.join(run_dir, "ccx.log.part"), "w") as log:
            code = subprocess.call(["ccx", "-i", "deck"], stdout=log, stderr=subprocess.STDOUT, env=env, cwd=run_dir)
        os.replace(os.path.join(run_dir, "ccx.log.part"), os.path.join(run_dir, "ccx.log"))
        with open(os.path.join(run_dir, "wall_time"), "w") as f:
            f.write("%.1f\n" % (time.time() - start))
        with open(os.path.join(run_dir, "exit_code"), "w") as f:
            f.write("%d\n" % code)
        print("%s: ccx exit %d after %.0f s" % (name, code, time.time() - start), flush=True)
    reached = ccx_midline.extract(run_dir)
    result = {"code": "CalculiX 2.20", "case": name, "deck_options": extra, "reached_time": reached}
    result.update(measure(run_dir, args.tool) if reached["loaded"] else {"measure_error": "loading not finished"})
    wall = os.path.join(run_dir, "wall_time")
    result["wall_time"] = float(open(wall).read()) if os.path.exists(wall) else None
    log = open(os.path.join(run_dir, "ccx.log")).read() if os.path.exists(os.path.join(run_dir, "ccx.log")) else ""
    code_file = os.path.join(run_dir, "exit_code")
    result["ccx_exit_code"] = int(open(code_file).read()) if os.path.exists(code_file) else None
    result["completed"] = reached["springback"] is not None and "*ERROR" not in log and result["ccx_exit_code"] in (0, None)
    return result


def run_demo_case(name, args):
    run_dir = os.path.join(args.results, "demo_" + name)
    if not os.path.exists(os.path.join(run_dir, "run.json")):
        print("%s: fe-demo running in %s" % (name, run_dir), flush=True)
        command = [os.path.join(ROOT, "build", "bin", "fe-demo"), os.path.join(ROOT, "fe_demo", "scenes", "strip_bending.prm"),
                   "--output", run_dir]
        for override in DEMO_CASES[name]:
            command += ["--set", override]
        with open(run_dir + ".log", "w") as log:
            subprocess.call(command, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT)
    own = json.load(open(os.path.join(run_dir, "run.json")))
    if not os.path.exists(os.path.join(run_dir, "profile_loaded.csv")):
        return {"code": "fe-demo", "case": name, "completed": False, "measure_error": own.get("message")}
    result = {"code": "fe-demo", "case": name, "overrides": DEMO_CASES[name]}
    result.update(measure(run_dir, args.tool))
    # The tool must give the demo's own numbers from the demo's profile files.
    result["run_json_R_f_loaded"] = own["R_f_loaded"]
    result["run_json_R_f_springback"] = own["R_f_springback"]
    result["completed"] = own["completed"]
    result["wall_time"] = own.get("wall_time")
    return result


def write_summary(results, path_base):
    with open(path_base + ".json.tmp", "w") as f:
        json.dump(results, f, indent=1)
    os.replace(path_base + ".json.tmp", path_base + ".json")
    keys = ["code", "case", "R_f_loaded", "R_f_springback", "R_f_springback_reselected_arc", "completed", "wall_time"]
    with open(path_base + ".csv.tmp", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys + ["arc_first_node", "arc_last_node"])
        for r in results:
            arc = r.get("R_f_arc") or {}
            w.writerow([r.get(k) for k in keys] + [arc.get("first_node"), arc.get("last_node")])
    os.replace(path_base + ".csv.tmp", path_base + ".csv")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cases", default=",".join(CASES), help="comma-separated, from: " + ", ".join(CASES))
    p.add_argument("--steps", type=int, default=56,
                   help="nominal loading increments of the CalculiX runs (largest increment 28 mm / steps) [56]")
    p.add_argument("--results", default=os.path.join(ROOT, "results", "crosscheck"))
    p.add_argument("--tool", default=os.path.join(ROOT, "build", "bin", "fe-demo-measure"))
    p.add_argument("--no-demo", action="store_true", help="do not run or measure the demo")
    args = p.parse_args()
    names = [c for c in args.cases.split(",") if c]
    unknown = [c for c in names if c not in CASES]
    if unknown:
        sys.exit("study: unknown case(s) %s; valid: %s" % (", ".join(unknown), ", ".join(CASES)))
    if not os.path.exists(args.tool):
        sys.exit("study: %s missing; build it: cmake --build build --target fe-demo-measure" % args.tool)
    results = []
    if not args.no_demo:
        for name in DEMO_CASES:
            results.append(run_demo_case(name, args))
            write_summary(results, os.path.join(args.results, "summary"))
    for name in names:
        results.append(run_ccx_case(name, CASES[name], args))
        write_summary(results, os.path.join(args.results, "summary"))
    print(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
