#!/usr/bin/env bash
# Set up, build, and run the whole test suite (GoogleTest through CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
# A short fuzz run of every reader and of the surface parser (docs/robustness.md).
bash scripts/fuzz.sh 20
# The Python package's tests (python/tests), on the build tree's package, with Debian's Python.
/usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests
# The whole suite again under ASan + UBSan + LeakSanitizer, in build-asan (docs/robustness.md): part
# of CI. JETRIDGE_SANITIZE=0 bash scripts/test.sh skips it (bash scripts/sanitize.sh runs it alone).
if [ "${JETRIDGE_SANITIZE:-1}" != 0 ]; then
  bash scripts/sanitize.sh
fi
