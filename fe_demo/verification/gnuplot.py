"""A PNG figure through gnuplot (matplotlib is not installed on the build machines).

The caller gives the gnuplot commands and named data tables; each table is written to a
whitespace-separated file in a scratch directory and referenced in the commands as DATA:name
(a token that gnuplot's own syntax, with its braces, $ and % signs, does not use).
"""
import os
import shutil
import subprocess
import tempfile


def _terminal():
    """pngcairo (antialiased) where gnuplot has it, the libgd png terminal otherwise."""
    listing = subprocess.run(["gnuplot", "-e", "set terminal"], capture_output=True, text=True)
    return "pngcairo" if "pngcairo" in listing.stdout + listing.stderr else "png"


def plot(png, commands, tables, size=(900, 600)):
    """True when the PNG was written; a missing or failing gnuplot is reported, not raised:
    the figure illustrates the verification, the numbers in verification.json decide it."""
    if shutil.which("gnuplot") is None:
        print("gnuplot not found: no figure written")
        return False
    with tempfile.TemporaryDirectory() as scratch:
        paths = {}
        for name, rows in tables.items():
            path = os.path.join(scratch, name + ".dat")
            with open(path, "w") as f:
                for row in rows:
                    f.write(" ".join(repr(float(v)) for v in row) + "\n")
                if not rows:  # gnuplot refuses an empty file; a NaN row plots nothing
                    f.write("NaN NaN NaN\n")
            paths[name] = "'" + path + "'"
        for name in sorted(paths, key=len, reverse=True):  # DATA:ab before DATA:a
            commands = commands.replace("DATA:" + name, paths[name])
        script = (f"set terminal {_terminal()} size {size[0]},{size[1]} enhanced font 'Sans,11'\n"
                  f"set output '{os.path.abspath(png)}'\n"
                  "set grid\nset key top right\n" + commands + "\nset output\n")
        result = subprocess.run(["gnuplot"], input=script, text=True, capture_output=True)
        if result.returncode != 0:
            print("gnuplot failed:\n" + result.stderr)
            return False
    return True
