"""The CalculiX cross-check's deck generator and mid-line reader (fe_demo/crosscheck) without ccx:
the demo's release written step for step, the step end times, and which printed block becomes
which profile (ctest -R FeCrosscheck)."""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
CROSSCHECK = os.path.join(HERE, "..", "..", "fe_demo", "crosscheck")
COARSE_MESH = os.path.join(HERE, "..", "..", "meshes", "strip_bending_coarse.msh")
sys.path.insert(0, CROSSCHECK)
import calculix_deck  # noqa: E402
import ccx_midline  # noqa: E402


def write_deck(folder, *options):
    args = calculix_deck.parse(["--output", folder, "--mesh", COARSE_MESH] + list(options))
    calculix_deck.write_deck(args, folder)
    with open(os.path.join(folder, "deck.inp")) as f:
        return f.read()


def steps_of(deck):
    """The text of each *STEP ... *END STEP block."""
    return re.findall(r"\*STEP,.*?\*END STEP", deck, flags=re.S)


def release_penalties(deck):
    """The strip-pad penalty [MPa/mm] each release step sets."""
    pattern = r"\*CHANGE SURFACE BEHAVIOR, INTERACTION=STRIP_PAD\n\*SURFACE BEHAVIOR[^\n]*\n([^,]+),"
    return [float(v) for v in re.findall(pattern, deck)]


class SoftenedRelease(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.deck = write_deck(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_one_step_per_release_step_after_the_loading(self):
        self.assertEqual(len(steps_of(self.deck)), 1 + 16)
        with open(os.path.join(self.tmp.name, "deck.json")) as f:
            settings = json.load(f)
        self.assertEqual(settings["loaded_time"], 1.0)
        self.assertEqual(settings["release_end_time"], 17.0)

    def test_penalties_fall_as_the_demos_over_eight_decades(self):
        penalties = release_penalties(self.deck)
        self.assertEqual(len(penalties), 16)
        full = 5e12 * 1e-9  # Pa/m -> MPa/mm
        for k, value in enumerate(penalties[:-1], start=1):
            s = 1 - k / 16
            # Six significant digits in the deck.
            self.assertAlmostEqual(value / full, (10 ** (8 * s) - 1) / (10 ** 8 - 1), delta=1e-5 * value / full)
        self.assertTrue(all(a > b for a, b in zip(penalties, penalties[1:])))
        self.assertAlmostEqual(penalties[-1] / full, 1e-12, delta=1e-15)  # ccx needs a positive slope

    def test_first_release_step_freezes_the_pad_and_takes_friction_off(self):
        first = steps_of(self.deck)[1]
        self.assertIn("*BOUNDARY, FIXED\nPADN, 1, 2\nPIN, 2, 2", first)
        self.assertEqual(len(re.findall(r"\*CHANGE FRICTION, INTERACTION=STRIP_(PAD|PUNCH)\n\*FRICTION\n1e-4,", first)), 2)
        for later in steps_of(self.deck)[2:]:
            self.assertNotIn("*CHANGE FRICTION", later)
            self.assertNotIn("PADN", later)
        pad_nodes = re.search(r"\*NSET, NSET=PADN\n(.*?)\n\*", self.deck, flags=re.S).group(1)
        self.assertGreater(len(pad_nodes.replace("\n", ",").split(",")), 100)


class StifferStickAfterFirstStroke(unittest.TestCase):
    def test_second_loading_step_changes_the_slopes(self):
        with tempfile.TemporaryDirectory() as tmp:
            deck = write_deck(tmp, "--stick-pressure-after", "20e6", "--first-stroke", "1e-3")
            steps = steps_of(deck)
            self.assertEqual(len(steps), 2 + 16)
            self.assertIn("PUNCHN, 2, 2, -1\n", steps[0])
            # mu p / delta_min = 0.3 * 20 MPa / 2.5e-3 mm and 0.1 * 20 MPa / 2.5e-3 mm
            self.assertIn("*CHANGE FRICTION, INTERACTION=STRIP_PAD\n*FRICTION\n0.3, 2400\n", steps[1])
            self.assertIn("*CHANGE FRICTION, INTERACTION=STRIP_PUNCH\n*FRICTION\n0.1, 800\n", steps[1])
            self.assertIn("PUNCHN, 2, 2, -28\n", steps[1])
            with open(os.path.join(tmp, "deck.json")) as f:
                settings = json.load(f)
            self.assertEqual((settings["loaded_time"], settings["release_end_time"]), (2.0, 18.0))


class ConstantStickLaws(unittest.TestCase):
    def test_the_demos_stick_stiffness_is_the_decks_constant_slope(self):
        args = calculix_deck.parse(["--output", "unused"])
        for mu in (0.3, 0.1):
            path = os.path.join(CROSSCHECK, "laws", "coulomb_%g_constant_stick.json" % mu)
            with open(path) as f:
                law = json.load(f)
            tau, delta = law["tau_s"], law["delta_l"]
            self.assertEqual(tau["exponents"], {"p_n": 1.0, "R_a": 0.0, "E": 0.0})
            self.assertEqual(delta["exponents"], {"p_n": 1.0, "R_a": 0.0, "E": 0.0})
            self.assertEqual(tau["coefficient"], mu)
            # tau_s / delta_l [Pa/m] against the deck's *FRICTION slope [MPa/mm]
            self.assertAlmostEqual(tau["coefficient"] / delta["coefficient"] * 1e-9,
                                   calculix_deck.stick_slope(args, mu), delta=1e-9 * calculix_deck.stick_slope(args, mu))
            self.assertEqual(law["out_of_range"], "extrapolate")


class BadOptions(unittest.TestCase):
    def run_generator(self, *options):
        with tempfile.TemporaryDirectory() as tmp:
            return subprocess.run([sys.executable, os.path.join(CROSSCHECK, "calculix_deck.py"), "--output", tmp,
                                   "--mesh", COARSE_MESH] + list(options), capture_output=True, text=True)

    def test_named_parameter_value_and_range_with_a_nonzero_exit(self):
        for options, name in ((["--release-steps", "0"], "--release-steps"),
                              (["--stick-pressure-after", "2e7", "--first-stroke", "0.03"], "--first-stroke"),
                              (["--pad-friction", "-0.1"], "--pad-friction")):
            out = self.run_generator(*options)
            self.assertEqual(out.returncode, 2, options)
            self.assertIn(name, out.stderr)


class MidlineBlocks(unittest.TestCase):
    @staticmethod
    def write_run(folder, blocks):
        """A run folder as calculix_deck.py and ccx leave it: mid-line nodes 7 and 9, the step end
        times of a 16-step release, and a *NODE PRINT block (node 7 moved by `shift` in x, node 9
        by -`shift` in y, mm) at each (time, shift) of `blocks`."""
        with open(os.path.join(folder, "midline.csv"), "w") as f:
            f.write("node,X,Y\n7,0.001,0.00035\n9,0.002,0.00035\n")
        with open(os.path.join(folder, "deck.json"), "w") as f:
            json.dump({"loaded_time": 1.0, "release_end_time": 17.0}, f)
        with open(os.path.join(folder, "deck.dat"), "w") as f:
            for time, shift in blocks:
                f.write(" displacements (vx,vy,vz) for set MIDLINE and time  %g\n\n" % time)
                f.write("         7  %g  0.0  0.0\n         9  0.0  %g  0.0\n" % (shift, -shift))

    def test_profiles_from_the_blocks_at_the_loaded_and_the_release_end_times(self):
        with tempfile.TemporaryDirectory() as tmp:
            self.write_run(tmp, ((0.5, 9.0), (1.0, 1.0), (9.0, 9.0), (17.0, 2.0)))
            self.assertEqual(ccx_midline.extract(tmp), {"loaded": 1.0, "springback": 17.0})
            with open(os.path.join(tmp, "profile_loaded.csv")) as f:
                loaded = f.read().split()
            with open(os.path.join(tmp, "profile_springback.csv")) as f:
                released = f.read().split()
            self.assertEqual(loaded, ["x,y", "0.002,0.00035", "0.002,-0.00065"])  # mm displacements
            self.assertEqual(released, ["x,y", "0.003,0.00035", "0.002,-0.00165"])

    def test_an_unfinished_release_gives_no_springback_profile(self):
        with tempfile.TemporaryDirectory() as tmp:
            self.write_run(tmp, ((1.0, 0.0), (9.0, 0.0)))
            self.assertEqual(ccx_midline.extract(tmp), {"loaded": 1.0, "springback": None})


if __name__ == "__main__":
    unittest.main()
