#!/usr/bin/env bash
# Parts with halos in memory: `jetridge ridges` on a Bézier grid of (N+1)^2 vertices with
# --parts 1, 8, 64; wall time, peak resident memory, and the ridge polylines compared byte
# for byte with one part.
#   bash bench/parts.sh [BUILD_DIR] [N]          (default: build 999, 1M vertices)
set -euo pipefail
build=${1:-build}; n=${2:-999}
j="$build/bin/jetridge"
dir=$(mktemp -d "${TMPDIR:-/tmp}/jetridge-parts-XXXXXX"); trap 'rm -rf "$dir"' EXIT
"$j" generate bezier -n "$n" -o "$dir/b.ply" >/dev/null
echo "# load: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores, $(( (n + 1) * (n + 1) )) vertices"
printf "%-6s %9s %11s %s\n" parts seconds peak_MB same
for k in 1 8 64; do
  /usr/bin/time -f "%e %M" -o "$dir/time" nice "$j" ridges -q "$dir/b.ply" -o "$dir/r$k.vtk" --parts "$k"
  read -r s kb < "$dir/time"
  same=""; [ "$k" -gt 1 ] && { cmp -s "$dir/r1.vtk" "$dir/r$k.vtk" && same=yes || same=NO; }
  printf "%-6s %9.1f %11.0f %s\n" "$k" "$s" "$(echo "$kb / 1024" | bc -l)" "$same"
done
