"""The open inputs of Table 7.1: how the fitted laws of eq. 7.1-7.4 move with each input the thesis
does not fix (issue 16, item 1). Run through scripts/open_inputs_study.sh.

For one input at a time, every variant of it is swept with `static-friction sweep` on a small grid
(p_n 1e3-1e6 Pa x4, R_a 0.3-1.2 um x3, E 6.75-27 MPa x3, 2 surfaces per point, the 256 x 256
maps at 1 um, beta/dx = 4, of the Table 7.1 sweep before its open inputs were fixed) by each contact model it
acts on, and fitted with `static-friction fit`. The sweeps resume from their results files. Written per
input to the data folder: <input>.md (the table), <model>.dat (the numbers for the figure), and to
the figure folder open_inputs_<input>.png. All data in SI units; the tables and figures convert for
reading only.
"""
import copy
import json
import os
import subprocess
import sys

# The base configuration: Table 7.1 material and layer, a grid small enough for a few minutes per input.
BASE = {
    "pressure": {"min": 1e3, "max": 1e6, "count": 4},
    "roughness": {"min": 0.3e-6, "max": 1.2e-6, "count": 3},
    "modulus": {"min": 6.75e6, "max": 27e6, "count": 3},
    "surfaces_per_point": 2,
    "seed": 7,
    "surface": {"grid_points": 256, "spacing": 1e-6, "correlation_over_spacing": 4},
    "nominal_area": 6.6e-8,
    "time": 2.0,
    "poisson_ratio": 0.5,
    "material": {"g1": 9e6, "g2": 1e8, "eta1": 1e9},
    "layer": {"h": 3e-7, "g3": 1e7, "eta2": 1e6},
    "loading": {"c1": 1e-5, "c2": 1.0},
    "displacement_rate": 5e-8,
}
P_REF, RA_REF, E_REF = 1e5, 0.6e-6, 13.5e6
MAP_MODELS = ["deterministic", "bem"]
ALL_MODELS = ["statistical"] + MAP_MODELS


def surface(n, dx, beta_over_dx):
    return {"surface": {"grid_points": n, "spacing": dx, "correlation_over_spacing": beta_over_dx}}


# Every input: its axis title, whether the axis is numeric (log-scaled) or a list of labels, the
# models it acts on, and its variants as (label, x, changes to BASE).
INPUTS = {
    "model": ("contact model", False, ALL_MODELS,
              [("model", 0, {})]),
    "correlation": ("correlation length {/Symbol b} [{/Symbol m}m] (Δx = 1 {/Symbol m}m, 256^2 map)", True, ALL_MODELS,
                    [("β = %g µm" % b, b, surface(256, 1e-6, b)) for b in (2, 4, 8, 16)]),
    "loading_rate": ("tangential displacement rate d{/Symbol d}_t/dt [m/s]", True, MAP_MODELS,
                     [("%g m/s" % c, c, {"displacement_rate": c}) for c in (5e-9, 5e-8, 5e-7, 5e-6)]),
    "time": ("time t since the normal load [s]", True, ALL_MODELS,
             [("t = %g s" % t, t, {"time": t}) for t in (0.2, 2.0, 20.0, 200.0)]),
    "spacing": ("grid spacing Δx [{/Symbol m}m] ({/Symbol b} = 4 {/Symbol m}m, 256 {/Symbol m}m map)", True, ALL_MODELS,
                [("Δx = %g µm (%d², β/Δx = %g)" % (dx * 1e6, n, 4e-6 / dx), dx * 1e6, surface(n, dx, 4e-6 / dx))
                 for n, dx in ((512, 0.5e-6), (256, 1e-6), (128, 2e-6))]),
    "map_size": ("map side L [{/Symbol m}m] (Δx = 1 {/Symbol m}m, {/Symbol b} = 4 {/Symbol m}m)", True, ALL_MODELS,
                 [("%d² (L = %d µm)" % (n, n), n, surface(n, 1e-6, 4)) for n in (64, 128, 256, 512)]),
    "surfaces": ("random surfaces per grid point", True, ALL_MODELS,
                 [("%d per point" % k, k, {"surfaces_per_point": k}) for k in (1, 2, 4, 8)]),
    "surface_draws": ("surfaces per grid point: common shapes or a new surface for every task", False, ALL_MODELS,
                      [("%s, %d per point" % ("new surface per task" if new else "common shapes", k), 0,
                        {"surfaces_per_point": k, "independent_surfaces": new})
                       for new, k in ((False, 4), (True, 4), (True, 8))]),
    "roughness_range": ("range of the swept roughness R_a", False, ALL_MODELS,
                        [("R_a = %.2g-%.2g µm (%d values)" % (lo * 1e6, hi * 1e6, n), 0,
                          {"roughness": {"min": lo, "max": hi, "count": n}})
                         for lo, hi, n in ((0.6e-6 / 2 ** 0.5, 0.6e-6 * 2 ** 0.5, 3), (0.3e-6, 1.2e-6, 3),
                                           (0.15e-6, 2.4e-6, 5))]),
    "modulus_range": ("range of the swept modulus E", False, ALL_MODELS,
                      [("E = %g-%g MPa (%d values)" % (lo / 1e6, hi / 1e6, n), 0,
                        {"modulus": {"min": lo, "max": hi, "count": n}})
                       for lo, hi, n in ((6.75e6, 27e6, 3), (6.75e6, 54e6, 4), (3.375e6, 54e6, 5))]),
    "single_asperity_loading": ("single-asperity loading F_t = c_1 t^{c_2} (statistical model)", False, ["statistical"],
                                [("c1 = %g N/s^c2, c2 = %g" % (c1, c2), 0, {"loading": {"c1": c1, "c2": c2}})
                                 for c1, c2 in ((1e-6, 1.0), (1e-5, 1.0), (1e-4, 1.0), (1e-5, 0.5), (1e-5, 2.0))]),
}

# The thesis's laws at the reference point and their exponents (eq. 7.1-7.4; R_a in um, E in MPa).
THESIS = {"F_s_ref": 1e-10 * P_REF ** 1.28 * (RA_REF * 1e6) ** -1.4,
          "delta_l_ref": 5e-10 * P_REF ** 0.55 * (RA_REF * 1e6) ** -0.45,
          "F_s_pRa_a_p": 1.28, "F_s_pRa_b_Ra": -1.4, "delta_l_pRa_a_p": 0.55, "delta_l_pRa_b_Ra": -0.45,
          "F_s_pE_a_p": 1.07, "F_s_pE_c_E": -2.0, "delta_l_pE_a_p": 0.22, "delta_l_pE_c_E": -2.0}
EXPONENTS = ["F_s_pRa_a_p", "F_s_pRa_b_Ra", "F_s_pE_a_p", "F_s_pE_c_E",
             "delta_l_pRa_a_p", "delta_l_pRa_b_Ra", "delta_l_pE_a_p", "delta_l_pE_c_E"]


def merged(base, changes):
    config = copy.deepcopy(base)
    for key, value in changes.items():
        config[key] = copy.deepcopy(value)
    return config


def write_atomic(path, text):
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def run_variant(exe, folder, tag, config, threads):
    """Sweep (resuming) and fit one variant; returns the fit JSON with the reference values added."""
    config_path = os.path.join(folder, tag + ".json")
    results = os.path.join(folder, tag + ".csv")
    fit_path = os.path.join(folder, "fit_" + tag + ".json")
    write_atomic(config_path, json.dumps(config, indent=1) + "\n")
    subprocess.run([exe, "sweep", "--config", config_path, "--results", results, "--threads", str(threads),
                    "--quiet"], check=True, stdout=subprocess.DEVNULL)
    # --include-invalid, as the Table 7.1 fits of docs/validation.md; valid_rows counts the others.
    fit = subprocess.run([exe, "fit", "--results", results, "--json", "--include-invalid",
                          "--E-ref", repr(E_REF), "--Ra-ref", repr(RA_REF)],
                         check=True, capture_output=True, text=True).stdout
    write_atomic(fit_path, fit)
    f = json.loads(fit)
    f["F_s_ref"] = f["F_s_pRa_C"] * P_REF ** f["F_s_pRa_a_p"] * RA_REF ** f["F_s_pRa_b_Ra"]
    f["delta_l_ref"] = f["delta_l_pRa_C"] * P_REF ** f["delta_l_pRa_a_p"] * RA_REF ** f["delta_l_pRa_b_Ra"]
    return f


def plain(title):
    """A gnuplot axis title as plain text for the tables."""
    for markup, text in (("{/Symbol b}", "β"), ("{/Symbol m}", "µ"), ("{/Symbol d}", "δ"), ("c_1 t^{c_2}", "c1 t^c2")):
        title = title.replace(markup, text)
    return title


def exponent(x):
    return ("%.2f" % x).replace("-0.00", "0.00")


def pair(f, a, b):
    return "%s / %s" % (exponent(f[a]), exponent(f[b]))


def table(title, rows):
    lines = ["| %s | model | valid rows | F_s(ref) eq. 7.1 fit [N] | 7.1: a_p / b_Ra | 7.3: a_p / c_E | "
             "δ_l(ref) eq. 7.2 fit [m] | 7.2: a_p / b_Ra | 7.4: a_p / c_E |" % title,
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for label, model, f in rows:
        valid = "%d of %d" % (f["valid_rows"], f["rows"]) if "rows" in f else "–"
        lines.append("| %s | %s | %s | %.2g | %s | %s | %.2g | %s | %s |" % (
            label, model, valid, f["F_s_ref"], pair(f, "F_s_pRa_a_p", "F_s_pRa_b_Ra"),
            pair(f, "F_s_pE_a_p", "F_s_pE_c_E"), f["delta_l_ref"],
            pair(f, "delta_l_pRa_a_p", "delta_l_pRa_b_Ra"), pair(f, "delta_l_pE_a_p", "delta_l_pE_c_E")))
    return "\n".join(lines) + "\n"


def figure(folder, figures, name, axis, numeric, models, variants, terminal):
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]
    points = {"statistical": 7, "deterministic": 5, "bem": 9}
    dashes = {"statistical": 1, "deterministic": 1, "bem": 2}
    files = {m: os.path.join(folder, m + ".dat") for m in models}
    if numeric:
        tics = ", ".join("'%g' %r" % (v[1], v[1]) for v in variants)
        xaxis = "set logscale x; set autoscale xfix; set offsets graph 0.08, graph 0.08, 0, 0; " \
                "set xtics (%s); set xlabel '%s'" % (tics, axis)
    else:
        labels = models if name == "model" else [v[0] for v in variants]
        tics = ", ".join("'%s' %d" % (l.replace("²", "^2").replace("µ", "u"), i) for i, l in enumerate(labels))
        xaxis = "set xrange [-0.5:%g]; set xtics (%s) rotate by -20; set xlabel '%s'" % (len(labels) - 0.5, tics, axis)

    def series(cols, names, thesis):
        """One line per model and column, and the thesis's values as dotted lines of the same colour."""
        parts = []
        for m in models:
            for k, (col, title) in enumerate(zip(cols, names)):
                parts.append("'%s' using 1:%d with linespoints pt %d ps 1.3 dt %d lc rgb '%s' title '%s, %s'" % (
                    files[m], col, points[m], dashes[m], colours[k], title, m))
        for k, key in enumerate(thesis):
            parts.append("%g with lines lw 2 dt 3 lc rgb '%s' title '%s'" % (
                THESIS[key], colours[k], "thesis (dotted)" if k == 0 else ""))
        return ", ".join(parts)

    # Columns of <model>.dat: x F_s_ref delta_l_ref, then the eight exponents in EXPONENTS order.
    script = """
set terminal %s size 1500,950 enhanced font ",10"
set output "%s"
set grid; set key outside right top box font ",8"; set datafile commentschars "#"
set multiplot layout 2,2 title "How the fitted eq. 7.1-7.4 move with the %s (p_n 1e3-1e6 Pa, R_a 0.3-1.2 {/Symbol m}m, E 6.75-27 MPa)"
%s
set logscale y; set format y '10^{%%T}'; set ylabel 'F_s at p_n = 1e5 Pa, R_a = 0.6 {/Symbol m}m [N]'
set title 'F_s at the reference point (eq. 7.1 fit)'
plot %s
set ylabel '{/Symbol d}_l at the reference point [m]'; set title '{/Symbol d}_l at the reference point (eq. 7.2 fit)'
plot %s
unset logscale y; set format y '%%g'; set ylabel 'exponent'
set title 'F_s exponents (thesis: 1.28, -1.4; 1.07, -2)'
plot %s
set title '{/Symbol d}_l exponents (thesis: 0.55, -0.45; 0.22, -2)'
plot %s
unset multiplot
""" % (terminal, os.path.join(figures, ".open_inputs_%s.tmp.png" % name), axis.split(" (")[0], xaxis,
       series([2], ["F_s"], ["F_s_ref"]), series([3], ["{/Symbol d}_l"], ["delta_l_ref"]),
       series([4, 5, 6, 7], ["7.1 a_p", "7.1 b_{Ra}", "7.3 a_p", "7.3 c_E"], EXPONENTS[:4]),
       series([8, 9, 10, 11], ["7.2 a_p", "7.2 b_{Ra}", "7.4 a_p", "7.4 c_E"], EXPONENTS[4:]))
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.replace(os.path.join(figures, ".open_inputs_%s.tmp.png" % name),
               os.path.join(figures, "open_inputs_%s.png" % name))


def study(exe, data, figures, name, threads, terminal):
    axis, numeric, models, variants = INPUTS[name]
    folder = os.path.join(data, name)
    os.makedirs(folder, exist_ok=True)
    rows, columns = [], {m: [] for m in models}
    for i, (label, x, changes) in enumerate(variants):
        for m in models:
            tag = "%s_%d" % (m, i)
            print("open_inputs_study: %s: %s, %s model" % (name, label, m), file=sys.stderr, flush=True)
            f = run_variant(exe, folder, tag, merged(BASE, dict(changes, model=m)), threads)
            rows.append((m if name == "model" else label, m, f))
            xs = models.index(m) if name == "model" else (x if numeric else i)
            columns[m].append([xs, f["F_s_ref"], f["delta_l_ref"]] + [f[k] for k in EXPONENTS])
    for m in models:
        text = "# x F_s_ref[N] delta_l_ref[m] " + " ".join(EXPONENTS) + "\n"
        text += "".join(" ".join(repr(v) for v in row) + "\n" for row in columns[m])
        write_atomic(os.path.join(folder, m + ".dat"), text)
    rows.append(("thesis (Table 7.1, eq. 7.1-7.4)", "–", THESIS))
    md = table(plain(axis.split(" (")[0]), rows)
    write_atomic(os.path.join(data, name + ".md"), md)
    print(md)
    figure(folder, figures, name, axis, numeric, models, variants, terminal)


def main():
    exe, data, figures, threads, terminal = sys.argv[1:6]
    names = sys.argv[6:] or list(INPUTS)
    for name in names:
        if name not in INPUTS:
            sys.exit("open_inputs_study: unknown input '%s'; valid: %s" % (name, ", ".join(INPUTS)))
    for name in names:
        study(exe, data, figures, name, int(threads), terminal)


if __name__ == "__main__":
    main()
