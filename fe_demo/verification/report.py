"""verification.json of a scene and the exit status of its post-processor.

measured, expected and relative_error are objects keyed by quantity (one key for most scenes,
a and p0 for Hertz) so that every scene's file is read the same way; passed is true when every
quantity's |relative_error| is within the tolerance.
"""
import argparse
import json
import os
import sys


def relative_error(measured, expected):
    return (measured - expected) / expected


def write(path, scene, measured, expected, tolerance, details=None, units=None, failure=None):
    errors = {k: relative_error(measured[k], expected[k]) for k in expected}
    passed = failure is None and all(abs(e) <= tolerance for e in errors.values())
    doc = {
        "scene": scene,
        "measured": measured,
        "expected": expected,
        "relative_error": errors,
        "tolerance": tolerance,
        "passed": passed,
        "units": units or {},
        "details": details or {},
    }
    if failure is not None:
        doc["failure"] = failure
    with open(path + ".tmp", "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")
    os.replace(path + ".tmp", path)
    for k in expected:
        print(f"{scene}: {k} measured {measured[k]:.6g}, expected {expected[k]:.6g}, "
              f"error {100 * errors[k]:+.2f} % (tolerance {100 * tolerance:.1f} %)")
    if failure is not None:
        print(f"{scene}: {failure}")
    print(f"{scene}: {'PASSED' if passed else 'FAILED'} ({path})")
    return passed


def exit_with(passed):
    sys.exit(0 if passed else 1)


def argument_parser(doc, scene, tolerance):
    """The options every post-processor takes; a scene adds its own to the parser returned."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--report", help="verification.json to write (default RUN_DIR/verification.json)")
    ap.add_argument("--figure", help=f"PNG to write (default RUN_DIR/{scene}.png)")
    ap.add_argument("--tolerance", type=float, default=tolerance)
    return ap
