#!/usr/bin/env bash
# Installs every Debian package jetridge needs to build, test and benchmark, and the viewer's npm packages.
# Idempotent: only what is missing is installed.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config ccache
  libeigen3-dev libtbb-dev libopenmesh-dev libnanoflann-dev libcli11-dev
  nlohmann-json3-dev libfmt-dev libpng-dev libgtest-dev libgmock-dev libbenchmark-dev
  libgmp-dev libmpfr-dev libmpfi-dev libflint-dev libflint-arb-dev  # MPFI: CGAL's algebraic kernel (topology cross-check)
  libcgal-dev libcgal-demo
  libmeshoptimizer-dev  # the viewer's coarse copy of a large mesh (src/view/lod.cpp)
  singular  # benchmarks only (polysurf_bench, study_singular.sh): Singular, for comparison
  chromium chromium-driver python3-selenium python3-pil  # the viewer's browser test (tests/viewer/)
  python3-dev python3-pybind11 python3-numpy python3-setuptools python3-wheel python3-pip python3-venv  # Python package
  python3-pytest python3-meshio python3-open3d python3-matplotlib  # its tests: interop and the tutorial
  clang-14 libclang-rt-14-dev  # libFuzzer and the sanitizers' runtimes (scripts/fuzz.sh)
)
# The viewer's script is bundled with npm packages (viewer/package-lock.json): node and npm,
# from Debian when the machine has none.
command -v npm >/dev/null || PKGS+=(nodejs npm)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# The viewer's npm packages (three.js, esbuild, fflate), exactly as locked, for every build of it
# (build/, build-asan/); offline once installed.
cd "$(dirname "$0")/.."
if [ ! -d viewer/node_modules ] || [ viewer/package-lock.json -nt viewer/node_modules ]; then
  (cd viewer && npm ci --no-audit --no-fund --loglevel=error) && touch viewer/node_modules
fi
