#!/usr/bin/env bash
# Out of core against in memory: `jetridge curvature` on Bézier grids written as binary
# PLY by the streaming generator, at each size N (vertices (N+1)^2), once in memory and once
# with --memory; wall time, microseconds per vertex, peak resident memory (GNU time),
# and a byte-for-byte comparison of the two CSV files.
#   bash bench/out_of_core.sh [BUILD_DIR] [MEMORY] [N ...]      (default: build 1G 999 3161)
# COMMAND=ridges: `jetridge ridges` instead, the VTK polylines compared.
set -euo pipefail
build=${1:-build}; memory=${2:-1G}; shift 2 || true
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(999 3161)
j="$build/bin/jetridge"
dir=$(mktemp -d "${TMPDIR:-/tmp}/jetridge-ooc-XXXXXX"); trap 'rm -rf "$dir"' EXIT
command=${COMMAND:-curvature}
ext=csv; [ "$command" = ridges ] && ext=vtk
echo "# $command, load: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores, --memory $memory"
printf "%-10s %-12s %9s %9s %11s %s\n" vertices mode seconds us/vertex peak_MB same
for n in "${sizes[@]}"; do
  "$j" generate bezier -n "$n" -o "$dir/b.ply" >/dev/null
  v=$(( (n + 1) * (n + 1) ))
  for mode in memory out-of-core; do
    extra=(); [ "$mode" = out-of-core ] && extra=(--memory "$memory")
    out="$dir/$mode.$ext"
    /usr/bin/time -f "%e %M" -o "$dir/time" nice "$j" "$command" -q "$dir/b.ply" -o "$out" "${extra[@]}"
    read -r s kb < "$dir/time"
    same=""; [ "$mode" = out-of-core ] && { cmp -s "$dir/memory.$ext" "$out" && same=yes || same=NO; }
    printf "%-10s %-12s %9.1f %9.2f %11.0f %s\n" "$v" "$mode" "$s" "$(echo "$s * 1000000 / $v" | bc -l)" \
      "$(echo "$kb / 1024" | bc -l)" "$same"
  done
  rm -f "$dir"/*."$ext" "$dir/b.ply"
done
