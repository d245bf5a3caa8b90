"""The Python bindings against the C API (capi_points, a C program over friction_law.h) and the
command-line tool, bit for bit, and their error paths. Run by CTest (tests/install/CMakeLists.txt)
with STATIC_FRICTION_CLI and CAPI_POINTS set; python -m unittest from any directory."""
import csv
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import static_friction as sf

CLI = os.environ["STATIC_FRICTION_CLI"]
CAPI_POINTS = os.environ["CAPI_POINTS"]
R_A, E = 0.3e-6, 13.56e6
PRESSURES = [1e3, 2.5e4, 1e5, 3.7e5, 1e6]
FIELDS = ("mu_s", "tau_s", "delta_l", "dmu_dp", "dtau_dp", "ddelta_dp")


def law_path(name):
    return os.path.join(sf.laws_dir(), name)


def run(*args):
    return subprocess.run([str(a) for a in args], check=True, capture_output=True, text=True).stdout


def capi(*args):
    return [line.split() for line in run(CAPI_POINTS, *args).splitlines()]


class EvaluationMatchesCapiAndCli(unittest.TestCase):
    def test_every_field_is_the_c_api_value(self):
        for name in ("deladi2006_mu.json", "deladi2006_Fs_pn_Ra.json", "table7_1_bem.json", "coulomb_0.3.json"):
            values = sf.Law(law_path(name)).evaluate(PRESSURES, R_A, E)
            for i, row in enumerate(capi("eval", law_path(name), R_A, E, *PRESSURES)):
                for k, field in enumerate(FIELDS):
                    self.assertEqual(values[field][i], float.fromhex(row[k]), f"{name} {field} at {PRESSURES[i]}")
                self.assertEqual(values["in_range"][i], int(row[6]))
                self.assertEqual(values["status"][i], int(row[7]))

    def test_every_field_is_the_cli_eval_value(self):
        name = law_path("deladi2006_Fs_pn_Ra.json")
        law = sf.Law(name)
        for p in PRESSURES + [2e6]:  # 2e6 Pa lies outside the box: clamped by the law file's policy
            cli = json.loads(run(CLI, "eval", "--law", name, "--p", repr(p), "--Ra", repr(R_A), "--E", repr(E), "--json"))
            values = law.evaluate(p, R_A, E)
            for field in FIELDS:
                self.assertEqual(values[field][0], cli[field], f"{field} at p = {p}")
            self.assertEqual(bool(values["in_range"][0]), cli["in_range"])

    def test_array_calls_are_the_scalar_calls_with_per_point_roughness(self):
        law = sf.Law(law_path("table7_1_bem.json"))
        roughness = np.array([3e-7, 6e-7, 9e-7, 1.2e-6, 5e-7])
        together = law.evaluate(PRESSURES, roughness, E)
        for i, p in enumerate(PRESSURES):
            alone = law.evaluate(p, roughness[i], E)
            for field in FIELDS:
                self.assertEqual(together[field][i], alone[field][0])
        self.assertTrue(np.all(np.diff(together["tau_s"][:4]) != 0.0))


class StickSlipMatchesCapi(unittest.TestCase):
    def test_a_stick_to_slip_sequence_is_the_c_api_sequence(self):
        name = law_path("deladi2006_Fs_pn_Ra.json")
        law = sf.Law(name)
        p = 1e5
        delta_l = law.evaluate(p, R_A, E)["delta_l"][0]
        increments = [0.25 * delta_l] * 6 + [-0.5 * delta_l]
        reference = capi("stick_slip", name, R_A, E, p, *[repr(d) for d in increments])
        state = sf.initial_state(1)
        for du, row in zip(increments, reference):
            r = law.stick_slip([p], [du], state, R_a=R_A, E=E)
            expected = [float.fromhex(x) for x in row[:7]]
            got = [r["traction"][0, 0], r["dtau_dgamma"][0, 0], r["plastic_slip"][0, 0], r["mu_s"][0],
                   r["traction_limit"][0], r["state"]["elastic_slip"][0, 0], r["state"]["dissipation"][0]]
            self.assertEqual(got, expected)
            self.assertEqual(r["branch"][0], int(row[7]))
            state = r["state"]
        branches = [sf.BRANCHES[int(row[7])] for row in reference]
        self.assertEqual(branches, ["stick"] * 4 + ["slip"] * 2 + ["stick"])

    def test_slip_traction_is_tau_s_and_stick_stiffness_tau_s_over_delta_l(self):
        law = sf.Law(law_path("deladi2006_Fs_pn_Ra.json"))
        p = np.array(PRESSURES)
        e = law.evaluate(p, R_A, E)
        stick = law.stick_slip(p, 0.5 * e["delta_l"], R_a=R_A, E=E)
        slip = law.stick_slip(p, 3.0 * e["delta_l"], R_a=R_A, E=E)
        np.testing.assert_array_equal(stick["dtau_dgamma"][:, 0], e["tau_s"] / e["delta_l"])
        np.testing.assert_array_equal(slip["traction"][:, 0], e["tau_s"])
        np.testing.assert_array_equal(slip["branch"], 1)


class TableMatchesCli(unittest.TestCase):
    def test_the_table_is_the_cli_table(self):
        name = law_path("table7_1_statistical.json")
        with tempfile.TemporaryDirectory() as tmp:
            cli_csv, py_csv = os.path.join(tmp, "cli.csv"), os.path.join(tmp, "py.csv")
            run(CLI, "table", "--law", name, "--p-min", "1e3", "--p-max", "1e6", "--n-p", "31", "--output", cli_csv)
            table = sf.Law(name).table(1e3, 1e6, 31)
            sf.write_table_csv(py_csv, table)
            with open(cli_csv) as a, open(py_csv) as b:
                cli_rows, py_rows = list(csv.reader(a)), list(csv.reader(b))
        self.assertEqual(cli_rows[0], py_rows[0])
        self.assertEqual(len(cli_rows), 32)
        for cli_row, py_row in zip(cli_rows[1:], py_rows[1:]):
            self.assertEqual([float(x) for x in cli_row], [float(x) for x in py_row])
        self.assertEqual(table["p_n"][10], 1e4)  # the decade grid hits the decades exactly


class ErrorsCarryTheCapiMessage(unittest.TestCase):
    def test_a_broken_law_string_raises_with_the_field_named(self):
        with self.assertRaises(sf.FrictionLawError) as raised:
            sf.Law(text='{"schema": "static-friction-law", "kind": "coulomb"}', origin="inline law")
        self.assertEqual(raised.exception.status_name, "law file error")
        self.assertIn("inline law", str(raised.exception))

    def test_a_missing_file_names_the_file(self):
        with self.assertRaises(sf.FrictionLawError) as raised:
            sf.Law("/nonexistent/law.json")
        self.assertIn("/nonexistent/law.json", str(raised.exception))

    def test_a_point_outside_the_box_under_the_error_policy_names_the_point(self):
        law = sf.Law(law_path("deladi2006_mu.json"))
        with self.assertRaises(sf.FrictionLawError) as raised:
            law.evaluate([1e5, 5e6], R_A, E, policy="error")
        self.assertEqual(raised.exception.status_name, "out of range")
        self.assertIn("point 1", str(raised.exception))
        self.assertIn("5000000.0", str(raised.exception))
        unchecked = law.evaluate([1e5, 5e6], R_A, E, policy="error", check=False)
        self.assertEqual(list(unchecked["status"]), [0, -1])

    def test_invalid_contact_settings_raise(self):
        law = sf.Law(law_path("deladi2006_mu.json"))
        with self.assertRaises(sf.FrictionLawError) as raised:
            law.stick_slip([1e5], [1e-7], R_a=R_A, E=E, dynamic_ratio=1.5)
        self.assertIn("dynamic_ratio = 1.5", str(raised.exception))
        with self.assertRaises(ValueError):
            law.evaluate([1e5], R_A, E, policy="nearest")


if __name__ == "__main__":
    unittest.main()
