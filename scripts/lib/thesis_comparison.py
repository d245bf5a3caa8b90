"""The fitted eq. 7.1-7.4 of one sweep side by side with the thesis's: coefficient (in the thesis's
units, R_a in um and E in MPa), exponents, and the law's value at the reference point and at the
four corners of its box, with the ratio fit/thesis. Prints a Markdown table.

usage: thesis_comparison.py FIT.json   (the JSON of `static-friction fit --E-ref 13.5e6 --Ra-ref 0.6e-6`)
"""
import json
import sys

P_REF, RA_REF, E_REF = 1e5, 0.6e-6, 13.5e6
P_BOX, RA_BOX, E_BOX = (1e3, 1e6), (0.3e-6, 1.2e-6), (6.75e6, 54e6)
# key, title, second variable, its unit in the thesis's equation [m or Pa], thesis C, a_p, second exponent
LAWS = [
    ("F_s_pRa", "F_s(p_n, R_a), eq. 7.1 [N]", "b_Ra", 1e-6, 1e-10, 1.28, -1.4),
    ("delta_l_pRa", "δ_l(p_n, R_a), eq. 7.2 [m]", "b_Ra", 1e-6, 5e-10, 0.55, -0.45),
    ("F_s_pE", "F_s(p_n, E), eq. 7.3 [N]", "c_E", 1e6, 4e-7, 1.07, -2.0),
    ("delta_l_pE", "δ_l(p_n, E), eq. 7.4 [m]", "c_E", 1e6, 4e-6, 0.22, -2.0),
]


def main(path):
    fit = json.load(open(path))
    print("| law | | C (thesis units) | a (p_n) | b or c | at p_n = 1e5 Pa | "
          "corners (p_n, R_a or E): (1e3, low) | (1e3, high) | (1e6, low) | (1e6, high) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for key, title, second, unit, c_th, a_th, x_th in LAWS:
        f = fit[key]
        c_fit = f["C"] * unit ** f[second]  # the same law with x in um or MPa
        x_ref, box = (RA_REF, RA_BOX) if second == "b_Ra" else (E_REF, E_BOX)
        ours = lambda p, x: c_fit * p ** f["a_p"] * (x / unit) ** f[second]
        thesis = lambda p, x: c_th * p ** a_th * (x / unit) ** x_th
        points = [(P_REF, x_ref)] + [(p, x) for p in P_BOX for x in box]
        cells = ["%.2g (×%.2f)" % (ours(p, x), ours(p, x) / thesis(p, x)) for p, x in points]
        print("| %s | fit | %.3g | %.2f | %.2f | %s |" % (title, c_fit, f["a_p"], f[second], " | ".join(cells)))
        print("| | thesis | %g | %.2f | %.2f | %s |" % (c_th, a_th, x_th,
                                                   " | ".join("%.2g" % thesis(p, x) for p, x in points)))


if __name__ == "__main__":
    main(sys.argv[1])
