#!/usr/bin/env bash
# The main job on the embedded example: set up, build, then mesh the thesis's
# (4,4) Bezier surface, estimate its differential quantities, write
# jetridge-demo/{bezier.off,bezier-curvature.csv,bezier-curvature.ply} and a summary;
# then its ridges and umbilics (ch. 5): bezier-ridges.{vtk,json,png}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/jetridge demo -o jetridge-demo "$@"  # curvature, then ridges and umbilics
