#!/usr/bin/env bash
# libFuzzer runs of the readers and the surface parser (tests/fuzz): builds build-fuzz with
# clang (ASan + UBSan + coverage), replays every kept regression input, then fuzzes each harness
# for SECONDS (default 20) from its seed corpus and dictionary, or until RUNS executions when
# given (whichever comes first). A crash, a broken invariant, a timeout (> 10 s per input) or an
# out-of-memory (> 2 GB) fails the run, the input in BUILD/crashes/.
#   bash scripts/fuzz.sh [SECONDS [RUNS]]
# FUZZ_TARGETS="off ply" fuzzes only those; FUZZ_CORPUS=DIR keeps the grown corpora and the logs
# in DIR/<target> (default: a temporary directory, removed at the end); FUZZ_SANITIZE=undefined
# builds build-fuzz-undefined with UBSan alone (the long runs: no ASan, more executions per second).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-20}
RUNS=${2:--1}
TARGETS=${FUZZ_TARGETS:-off obj ply stl xyz surface}
SANITIZE=${FUZZ_SANITIZE:-address,undefined}
BUILD=build-fuzz
[ "$SANITIZE" = address,undefined ] || BUILD=build-fuzz-${SANITIZE//,/-}
CXX_FUZZ=${CXX_FUZZ:-clang++-14}
if ! command -v "$CXX_FUZZ" >/dev/null; then
  echo "fuzz.sh: $CXX_FUZZ not found (apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi
LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S tests/fuzz -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER="$CXX_FUZZ" -DFUZZ_SANITIZERS="$SANITIZE" \
  "${LAUNCHER[@]}" >/dev/null
cmake --build "$BUILD" --parallel "$(nproc)"
# The harnesses write each input to a file: in memory when /dev/shm is there.
shm=/dev/shm; [ -d "$shm" ] && [ -w "$shm" ] || shm=${TMPDIR:-/tmp}
work=$(mktemp -d "$shm/jetridge-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
corpora=${FUZZ_CORPUS:-$work}
mkdir -p "$BUILD/crashes" "$corpora"
export FUZZ_TMPDIR="$work"
# OpenMesh's reader registry is a process-lifetime singleton: leaks are checked in the test suite.
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for target in $TARGETS; do
  bin=$BUILD/fuzz_read_$target
  [ "$target" = surface ] && bin=$BUILD/fuzz_surface
  regressions=tests/fuzz/regressions/$target
  if [ -d "$regressions" ]; then
    "$bin" -rss_limit_mb=2048 -timeout=10 "$regressions"/* >"$work/replay.log" 2>&1 ||
      { cat "$work/replay.log" >&2; echo "fuzz.sh: a kept regression input of $target fails again" >&2; exit 1; }
  fi
  mkdir -p "$corpora/$target"
  cp tests/fuzz/corpus/$target/* "$corpora/$target/"
  start=$(date +%s)
  "$bin" -max_total_time="$SECONDS_EACH" -runs="$RUNS" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
    -dict=tests/fuzz/$target.dict -artifact_prefix="$BUILD/crashes/$target-" -print_final_stats=1 \
    "$corpora/$target" >"$work/$target.log" 2>&1 ||
    { tail -40 "$work/$target.log" >&2; echo "fuzz.sh: $target: see $BUILD/crashes/" >&2; exit 1; }
  [ -n "${FUZZ_CORPUS:-}" ] && cp "$work/$target.log" "$corpora/$target.log"
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$target.log" | grep -o '[0-9]*$')
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]* corp: [0-9]*/[0-9]*[a-zA-Z]*' "$work/$target.log" | tail -1)
  echo "fuzz $target: $runs executions in $(($(date +%s) - start)) s ($cov), no failure"
done
