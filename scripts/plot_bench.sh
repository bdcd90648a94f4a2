#!/usr/bin/env bash
# Times `jetridge polysurf plot` (the certified plot, thesis §7.8) on the thesis's two surfaces:
# the (4,4) Bezier patch at 1024x1024 (Fig. 6.2) and the degree-5 surface h' at 512x512 (Fig. 7.7),
# on 1 and 2 threads, REPS runs each (default 3). Prints the median run (by wall time): its wall and
# CPU (user + sys) seconds of the whole command (reading, P with the modular self-check, the plot,
# the JSON; no PNG), P's share, and the plot's stages (summed over threads) from the JSON; then the
# fastest run's wall and CPU seconds.
#   scripts/plot_bench.sh [BUILD_DIR] [REPS]
set -euo pipefail
build=${1:-build}
reps=${2:-3}
cli="$build/bin/jetridge"
src=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
format='%-22s %5s %7s %6s %6s %6s | %6s %6s %6s %6s %6s %6s %6s | %s\n'
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
# shellcheck disable=SC2059
printf "$format" surface n threads wall cpu P restr sqfree isol locate signr colour plot "fastest wall cpu"
for spec in "bezier44_height.surf 1024" "degree5_height.surf 512"; do
  set -- $spec
  for threads in 1 2; do
    rows=()
    for ((k = 0; k < reps; ++k)); do
      TIMEFORMAT='%R %U %S'
      t=$( { time "$cli" polysurf plot "$src/examples/$1" -n "$2" --threads "$threads" --json "$tmp/p.json" \
               >/dev/null 2>/dev/null; } 2>&1 )
      read -r wall user sys <<<"$t"
      stages=$(python3 -c "
import json; s = json.load(open('$tmp/p.json'))['seconds']
print(' '.join('%.3f' % s[k] for k in ['ridge_curve', 'restriction', 'square_free', 'isolation', 'location',
                                       'sign_restriction', 'colouring', 'plot_wall']))")
      rows+=("$wall $(python3 -c "print('%.2f' % ($user + $sys))") $stages")
    done
    median=$(printf '%s\n' "${rows[@]}" | sort -n | sed -n "$(( (reps + 1) / 2 ))p")
    fastest=$(printf '%s\n' "${rows[@]}" | sort -n | head -1 | cut -d' ' -f1-2)
    read -r wall cpu P restr sqf iso loc signr col plot <<<"$median"
    # shellcheck disable=SC2059
    printf "$format" "$1" "$2" "$threads" "$wall" "$cpu" "$P" "$restr" "$sqf" "$iso" "$loc" "$signr" "$col" "$plot" \
      "$fastest"
  done
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
