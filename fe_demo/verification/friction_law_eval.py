"""The law of a run evaluated at a point, through the project's own command-line tool
(`static-friction eval --json`), so that the closed form of a verification uses the same law
code as the solver and no second implementation of the law formulas can drift from it.
"""
import json
import os
import subprocess

_HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_EXE = os.path.normpath(os.path.join(_HERE, "..", "..", "build", "bin", "static-friction"))


def executable(given=None):
    exe = given or os.environ.get("FRICTION_LAW_EXE") or DEFAULT_EXE
    if not os.path.exists(exe):
        raise SystemExit(f"friction-law not found at {exe}: build it (target friction-law) or pass --friction-law")
    return exe


def evaluate(law_file, p, R_a, E, exe=None):
    """mu_s, tau_s [Pa], delta_l [m] and the rest of eval's JSON at p [Pa], R_a [m], E [Pa]."""
    cmd = [executable(exe), "eval", "--json", "--law", law_file, "--p", repr(p), "--Ra", repr(R_a), "--E", repr(E)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({out.returncode}): {out.stderr.strip()}")
    return json.loads(out.stdout)
