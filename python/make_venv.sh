#!/usr/bin/env bash
# Makes a fresh virtual environment and installs the bindings into it from a copy of SOURCE
# (pip builds in place; the copy keeps the source tree or prefix clean):
#   python/make_venv.sh PYTHON SOURCE VENV
# PYTHON is Debian's /usr/bin/python3: NumPy and matplotlib come from its packages
# (--system-site-packages), and the package from SOURCE only (--no-index, no download).
set -euo pipefail
python=$1 source=$2 venv=$3
rm -rf "$venv" "$venv.src"
mkdir -p "$(dirname "$venv")"
cp -r "$source" "$venv.src"
"$python" -m venv --system-site-packages "$venv"
STATIC_FRICTION_PYTHON_DIR=$(realpath "$source") \
  "$venv/bin/pip" install --quiet --no-build-isolation --no-index "$venv.src"
rm -rf "$venv.src"
"$venv/bin/python" -c 'import static_friction as sf; print("static_friction bindings, C API ABI", sf.ABI_VERSION, "laws in", sf.laws_dir())'
