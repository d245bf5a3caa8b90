"""One fe-demo output directory as data: history.csv, contact_<label>.csv and run.json.

Every CSV value is turned into a float except the contact pair's name, so the scripts compute
with numbers and never with strings. The scene's parameters come from run.json's "scene" entry
(every key after the --set overrides), so a post-processor uses the G, nu, R and law of the run
it reads, not a copy of the scene file that can drift from it.
"""
import csv
import json
import os


def _numbers(row):
    out = {}
    for key, value in row.items():
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    return out


def read_csv(path):
    with open(path, newline="") as f:
        return [_numbers(row) for row in csv.DictReader(f)]


def pair(text):
    """A ParameterHandler list "a, b" as two floats."""
    a, b = (float(v) for v in text.split(","))
    return a, b


def id_list(text):
    return [int(v) for v in text.split(",") if v.strip()]


class Run:
    def __init__(self, directory):
        self.directory = directory
        run_json = os.path.join(directory, "run.json")
        if not os.path.exists(run_json):
            raise SystemExit(f"{directory}: no run.json (did fe-demo run into this directory?)")
        with open(run_json) as f:
            self.summary = json.load(f)
        if not self.summary.get("completed", False):
            raise SystemExit(f"{directory}: the run did not complete: {self.summary.get('message', '')}")
        if "scene" not in self.summary:
            raise SystemExit(f"{directory}: run.json has no scene parameters (fe-demo too old)")
        self.history = read_csv(os.path.join(directory, "history.csv"))

    def parameter(self, path):
        """A scene value by its ParameterHandler path, e.g. "Pad/shear modulus" (a string)."""
        node = self.summary["scene"]
        for part in path.split("/"):
            node = node[part]
        return node

    def number(self, path):
        return float(self.parameter(path))

    def contact_points(self, step, pair_name="rigid", label=None):
        """The contact Gauss points after converged step `step` (needs Output/every = 1),
        or of the table contact_<label>.csv (e.g. label "stage_2", written at every stage end)."""
        path = os.path.join(self.directory, f"contact_{label or f'step_{step}'}.csv")
        if not os.path.exists(path):
            raise SystemExit(f"{path} missing: run the scene with Output/every = 1")
        return [p for p in read_csv(path) if p["pair"] == pair_name]

    def contact_length(self, points):
        """Reference length [m] of the faces the points lie on: each face has one point per
        contact quadrature point, each carrying the face's length as element_size."""
        nq = int(self.parameter("Discretisation/contact quadrature points"))
        return sum(p["element_size"] for p in points) / nq

    def stage(self, index):
        return [h for h in self.history if int(h["stage"]) == index]
