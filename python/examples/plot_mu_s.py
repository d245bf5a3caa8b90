"""mu_s(p_n) of two shipped laws at R_a = 0.3 um, E = 13.56 MPa: the friction coefficient of the
thesis's FE run (section 7.2) and the project's fit to the statistical-model sweep of Table 7.1.
Writes a PNG (default mu_s_of_p.png).

    python plot_mu_s.py [output.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)
import numpy as np  # noqa: E402

import static_friction as sf  # noqa: E402

R_a, E = 0.3e-6, 13.56e6
LAWS = {"deladi2006_mu.json": r"$\mu_s = 0.0082\,p_n^{0.28}$, thesis 7.2 (deladi2006_mu)",
        "table7_1_statistical.json": "fit to the statistical sweep, Table 7.1 (table7_1_statistical)"}


def main(output):
    p = np.geomspace(1e3, 1e6, 61)
    fig, ax = plt.subplots(figsize=(6, 4))
    for file, label in LAWS.items():
        law = sf.Law(os.path.join(sf.laws_dir(), file))
        ax.plot(p, law.evaluate(p, R_a, E)["mu_s"], label=label)
    ax.set_xscale("log")
    ax.set_xlabel("nominal pressure $p_n$ [Pa]")
    ax.set_ylabel(r"static friction coefficient $\mu_s$ [-]")
    ax.set_title(r"$R_a$ = 0.3 µm, $E$ = 13.56 MPa")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_ylim(0.0, 0.55)  # room for the legend above the curves
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print(f"wrote {output}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "mu_s_of_p.png")
