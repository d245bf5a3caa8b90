#!/usr/bin/env bash
# Builds the Debian packages into build/packages/ (after scripts/build.sh):
#   static-friction_<version>_amd64.deb       the plugin, headers, CMake/pkg-config files, laws,
#                                              Python bindings, docs (libc6, libstdc++6, libgcc-s1)
#   static-friction-cli_<version>_amd64.deb   the static-friction tool (adds GSL and FFTW)
# Install on Debian 12 with: apt install ./build/packages/static-friction_*.deb
set -euo pipefail
cd "$(dirname "$0")/.."
[[ -f build/CPackConfig.cmake ]] || { echo "package: run scripts/build.sh first" >&2; exit 1; }
cmake --build build -j2 --target static_friction_plugin friction_law_runtime friction-law
mkdir -p build/packages
(cd build/packages && cpack --config ../CPackConfig.cmake -G DEB >/dev/null)
for deb in build/packages/*.deb; do
  echo "$deb: $(dpkg-deb -f "$deb" Package) $(dpkg-deb -f "$deb" Version), Depends: $(dpkg-deb -f "$deb" Depends)"
done
