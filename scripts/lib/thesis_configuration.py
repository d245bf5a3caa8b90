"""The evidence behind friction_law/sweeps/table_7_1.json; run by scripts/thesis_configuration_study.sh.

usage: thesis_configuration.py EXE DATA_DIR THREADS [surfaces|alternatives|tolerances]...
"""
import copy
import json
import math
import os
import statistics
import subprocess
import sys

CONFIG = "friction_law/sweeps/table_7_1.json"
P_REF, RA_REF, E_REF = 1e5, 0.6e-6, 13.5e6
# §3.4.2: 441.1 x 340 um^2 measured with 304 x 228 pixels.
PIXELS, PIXEL = (304, 228), (441.1e-6 / 304, 340e-6 / 228)
# Table 3.5 (R_q) and 3.6 (summit radius, summit density) of the two surfaces within R_a 0.3-1.2 um.
MEASURED = {"polyurethane 80 Shore A": (1.441e-6, 0.6e-6, 3.96e10), "aluminium alloy": (0.481e-6, 3.1e-6, 2.27e10)}
FITS = [("F_s_pRa", "b_Ra"), ("F_s_pE", "c_E"), ("delta_l_pRa", "b_Ra"), ("delta_l_pE", "c_E")]


def run(*args):
    return subprocess.run([str(a) for a in args], check=True, capture_output=True, text=True).stdout


def surfaces(exe, data):
    """Summit density and summit radius x R_q (independent of R_q) against beta/dx."""
    print("| beta/dx | summit density [1/m^2] | summit radius x R_q [um^2] |")
    print("| --- | --- | --- |")
    for ratio in (1, 1.1, 1.5, 2, 4):
        density, radius = [], []
        for seed in (1, 2, 3):
            path = os.path.join(data, "surface.gsf")
            run(exe, "surface", "generate", "--nx", PIXELS[0], "--ny", PIXELS[1], "--dx", PIXEL[0], "--dy", PIXEL[1],
                "--Rq", 1e-6, "--beta-x", ratio * PIXEL[0], "--beta-y", ratio * PIXEL[1], "--seed", seed,
                "--output", path)
            a = json.loads(run(exe, "surface", "analyze", path, "--json"))
            density.append(a["summit_density"])
            radius.append(a["summit_radius"] * a["Rq"] * 1e12)
        print("| %g | %.3g (%.3g-%.3g) | %.3f (%.3f-%.3f) |" % (ratio, statistics.mean(density), min(density),
              max(density), statistics.mean(radius), min(radius), max(radius)))
    for name, (rq, radius, density) in MEASURED.items():
        print("| measured, %s | %.3g | %.3f |" % (name, density, radius * rq * 1e12))


def sweep_and_fit(exe, data, name, config, threads):
    path = os.path.join(data, name)
    with open(path + ".json", "w") as f:
        json.dump(config, f)
    run(exe, "sweep", "--config", path + ".json", "--results", path + ".csv", "--threads", threads, "--quiet")
    return json.loads(run(exe, "fit", "--results", path + ".csv", "--E-ref", E_REF, "--Ra-ref", RA_REF, "--json",
                          "--include-invalid"))


def at_reference(fit, key, second):
    f = fit[key]
    return f["C"] * P_REF ** f["a_p"] * (RA_REF if second == "b_Ra" else E_REF) ** f[second]


def alternatives(exe, data, threads):
    """Fitted exponents and the rate-free F_s/delta_l at the reference point of each admissible choice."""
    base = json.load(open(CONFIG))
    print("| model, beta/dx | eq. 7.1 a_p / b_Ra | eq. 7.2 a_p / b_Ra | eq. 7.3 a_p / c_E | eq. 7.4 a_p / c_E "
          "| F_s/delta_l at the reference point [N/m] |")
    print("| --- | --- | --- | --- | --- | --- |")
    for model, ratio in [("deterministic", 1), ("deterministic", 1.1), ("deterministic", 2), ("deterministic", 4),
                         ("bem", 1.1), ("statistical", 1.1)]:
        config = copy.deepcopy(base)
        config["model"], config["surface"]["correlation_over_spacing"] = model, ratio
        fit = sweep_and_fit(exe, data, "%s_%g" % (model, ratio), config, threads)
        cells = ["%.2f / %.2f" % (fit[k]["a_p"], fit[k][s]) for k, s in
                 [("F_s_pRa", "b_Ra"), ("delta_l_pRa", "b_Ra"), ("F_s_pE", "c_E"), ("delta_l_pE", "c_E")]]
        ratio_fs_dl = at_reference(fit, "F_s_pRa", "b_Ra") / at_reference(fit, "delta_l_pRa", "b_Ra")
        print("| %s, %g | %s | %.0f |" % (model, ratio, " | ".join(cells), ratio_fs_dl))
    print("| thesis | 1.28 / -1.40 | 0.55 / -0.45 | 1.07 / -2.00 | 0.22 / -2.00 | %.0f |" %
          ((1e-10 * P_REF ** 1.28 * 0.6 ** -1.4) / (5e-10 * P_REF ** 0.55 * 0.6 ** -0.45)))


def reduced(config, seed):
    """The reduction of tests/reproduction/table_7_1_reproduction_test.cpp, with another seed."""
    c = copy.deepcopy(config)
    c["pressure"]["count"], c["roughness"]["count"], c["surfaces_per_point"], c["seed"] = 4, 3, 2, seed
    return c


def quantities(fit):
    out = {}
    for key, second in FITS:
        out[key + " at the reference point"] = at_reference(fit, key, second)
        out[key + " a_p"] = fit[key]["a_p"]
        out[key + " " + second] = fit[key][second]
    return out


def tolerances(exe, data, threads):
    """Reduced minus full over 12 seeds; tolerance = |mean| + 3 sd (relative for values, absolute for exponents)."""
    config = json.load(open(CONFIG))
    full = quantities(sweep_and_fit(exe, data, "full", config, threads))
    runs = [quantities(sweep_and_fit(exe, data, "reduced_seed%d" % s, reduced(config, s), threads))
            for s in range(1, 13)]
    print("| quantity | full sweep | reduced - full: mean | sd | largest | |mean| + 3 sd |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, value in full.items():
        relative = name.endswith("point")
        d = [(r[name] / value - 1) if relative else (r[name] - value) for r in runs]
        tol = abs(statistics.mean(d)) + 3 * statistics.stdev(d)
        print("| %s | %.4g | %+.3f | %.3f | %.3f | %.3f |" % (name, value, statistics.mean(d), statistics.stdev(d),
                                                             max(abs(x) for x in d), tol))


def main():
    exe, data, threads = sys.argv[1], sys.argv[2], sys.argv[3]
    parts = sys.argv[4:] or ["surfaces", "alternatives", "tolerances"]
    os.makedirs(data, exist_ok=True)
    for part in parts:
        print("\n### %s\n" % part)
        if part == "surfaces":
            surfaces(exe, data)
        elif part == "alternatives":
            alternatives(exe, data, threads)
        elif part == "tolerances":
            tolerances(exe, data, threads)
        else:
            sys.exit("unknown part '%s' (surfaces, alternatives, tolerances)" % part)


if __name__ == "__main__":
    main()
