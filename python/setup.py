"""Builds the pure-Python package and, when it can find libstatic_friction.so and the shipped law
files, bundles copies inside the package (static_friction/_lib/, static_friction/_laws/), so the
installed package needs nothing else.

Where the library is looked for, first match wins:
  1. the environment variable STATIC_FRICTION_LIBRARY (a path to libstatic_friction.so.N);
  2. this folder installed in a prefix: <prefix>/share/static_friction/python -> <prefix>/lib*/;
  3. this folder in the source tree: <tree>/python -> <tree>/build/lib/.
The law files come from <prefix>/share/static_friction/laws or <tree>/friction_law/laws.
Without a match the package is installed alone and loads the library by its soname at import time
(the Debian package puts it on the loader's path)."""
import glob
import os
import shutil

from setuptools import setup
from setuptools.command.build_py import build_py

# Where this folder really lives (make_venv.sh builds from a copy and says where the original is).
HERE = os.environ.get("STATIC_FRICTION_PYTHON_DIR", os.path.dirname(os.path.abspath(__file__)))
SONAME_PATTERN = "libstatic_friction.so.[0-9]"


PREFIX = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
TREE = os.path.normpath(os.path.join(HERE, ".."))


def find_library():
    explicit = os.environ.get("STATIC_FRICTION_LIBRARY")
    if explicit:
        if not os.path.isfile(explicit):
            raise SystemExit(f"STATIC_FRICTION_LIBRARY = {explicit}: no such file")
        return explicit
    for pattern in (os.path.join(PREFIX, "lib*", SONAME_PATTERN),
                    os.path.join(PREFIX, "lib*", "*", SONAME_PATTERN),
                    os.path.join(TREE, "build", "lib", SONAME_PATTERN)):
        found = sorted(glob.glob(pattern))
        if found:
            return found[-1]
    return None


def find_laws():
    for candidate in (os.path.join(PREFIX, "share", "static_friction", "laws"),
                      os.path.join(TREE, "friction_law", "laws")):
        if os.path.isdir(candidate):
            return candidate
    return None


class BuildPyWithLibrary(build_py):
    def run(self):
        super().run()
        package = os.path.join(self.build_lib, "static_friction")
        library = find_library()
        if library is not None:
            os.makedirs(os.path.join(package, "_lib"), exist_ok=True)
            # Copied under its soname, the name the package loads (the link is resolved).
            shutil.copyfile(os.path.realpath(library), os.path.join(package, "_lib", os.path.basename(library)))
        laws = find_laws()
        if laws is not None:
            shutil.copytree(laws, os.path.join(package, "_laws"), dirs_exist_ok=True)


setup(cmdclass={"build_py": BuildPyWithLibrary})
