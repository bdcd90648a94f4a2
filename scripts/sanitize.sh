#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer, LeakSanitizer on:
# builds build-asan (CMAKE_BUILD_TYPE=Sanitize, GCC, ccache shared with build/) and runs ctest there.
# Any report (a leak, a bad access, undefined behaviour) fails its test. docs/robustness.md.
#   bash scripts/sanitize.sh [ctest arguments, e.g. -R io_]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
LAUNCHER=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# No benchmarks and no Python module: neither is part of the suite's tests (the module would need
# the ASan runtime preloaded into Python).
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DJETRIDGE_BUILD_BENCH=OFF -DJETRIDGE_BUILD_PYTHON=OFF \
  "${LAUNCHER[@]}" >/dev/null
cmake --build build-asan --parallel "$(nproc)"
supp=$PWD/tests/sanitizers
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0:check_initialization_order=1
export LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp
# Sanitized programs are slower: the bad-input catalogue allows each run 4 times as long.
export JETRIDGE_SANITIZED=1
# Not run here, each for a reason (all of them run in the normal suite):
# - cli_memory.*: runs the CLI under `ulimit -v`, and ASan cannot start there (it reserves terabytes
#   of address space for its shadow memory);
# - viewer_browser: the page is checked in Chromium, which is not instrumented; the sanitized CLI
#   writes the same pages in the render and cli tests and in robustness_bad_inputs;
# - RidgeTopology.ThesisBezierPatchFigure74: 5 minutes on one core without sanitizers, most of it
#   FLINT's (not instrumented); its code runs here in StudyPoints.* and the other RidgeTopology tests;
# - PointCloudRidges.BlendSampleSixLemonsOrMonstarsAndTwoStars: its blend sample depends on the
#   floating-point code (Eigen's vector width: -O1 here, -O3 -march=native in build/), and here the
#   reconstructed surface shows 7 of the 8 umbilics; the other PointCloudRidges tests run.
# - OutOfCore.RidgesSameAsInMemoryOnFandiskAndArmadillo: two CGAL scans through ridges in memory and
#   with 1, 7 and 64 parts, minutes without sanitizers; the same code runs here on the Bezier grid and
#   an ellipsoid (OutOfCore.RidgesSameAsInMemoryOnTheBezierGridAndAnEllipsoid) and in RidgesByParts.*.
EXCLUDE='^(cli_memory\.|viewer_browser$|RidgeTopology\.ThesisBezierPatchFigure74$|PointCloudRidges\.BlendSampleSixLemonsOrMonstarsAndTwoStars$|OutOfCore\.RidgesSameAsInMemoryOnFandiskAndArmadillo$)'
ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" -E "$EXCLUDE" "$@"
