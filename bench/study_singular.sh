#!/usr/bin/env bash
# Singular's Gröbner bases on the study-point systems of a surface (thesis §7.3.2, §7.7.3, Table 7.1),
# against jetridge's subresultant route (src/polysurf/bivariate_solve.*, study_points.cpp).
#
#   bench/study_singular.sh [-s SURFACE] [-t SECONDS] [-o RESULTS.tsv] [JOB ...]
#
# The polynomials (A-D, B, C, a, b, a', b', P, P_u) are jetridge's own, written by build/bench/study_singular
# (cmake --build build --target study_singular). Each JOB is one Singular process (`Singular -q`, nice), run one
# after the other, each under `timeout SECONDS` (default 1200); a job prints one line per stage as it finishes
# (wall and CPU seconds from Singular's rtimer/timer, and the count), so a job killed by the limit keeps the
# stages it finished. RESULTS.tsv (default build/study_singular/results.tsv) gets one row per stage:
#   job  stage  wall_s  cpu_s  count  note
# and a row "job  process  wall  user+sys  exit" from /usr/bin/time (exit 124 = the time limit).
#
# Jobs (default: all, in this order):
#   Su_dp Su_lp Su_slimgb Su_modstd  S_u = <A-D, B, C> over Q: std in dp / std in lp / slimgb / modStd in dp; vdim
#   Sp_dp Sp_slimgb Sp_modstd  S_p = <a, b, a', b'> over Q: std / slimgb / modStd in dp; vdim
#   Sc_dp Sc_slimgb Sc_modstd  S_c = <P, P_u> over Q: std / slimgb / modStd (modstd.lib, setcores(1)) in dp; vdim
#   Su_p Sp_p Sc_p             the same systems over Z/p, p = 2147483647 (std, dp), with the distinct and localized
#                              counts: radical; sat(I, S_u) (elim.lib) and for S_c then sat(., <a, b, a', b'>)
# vdim of a standard basis is the number of complex solutions with multiplicity. The distinct ones are vdim of
# the radical, by Seidenberg's lemma for these zero-dimensional ideals: I + <sqfree(f_u), sqfree(f_v)>, f_x the
# generator of I ∩ K[x] (finduni on the reduced basis; sqfree(f) = f / gcd(f, f')). Over Q, finduni and
# zeroRadical did not finish on the (4,4) patch in minutes even for S_u (the univariate eliminants have degree
# 160..3570 and huge coefficients), so radicals and saturations are run over Z/p only: the same counts as over Q
# for all but finitely many p (not a proof; jetridge's exact counts are).
set -euo pipefail
cd "$(dirname "$0")/.."
SURFACE=examples/bezier44_height.surf
LIMIT=1200
OUT=build/study_singular/results.tsv
SINGULAR=${SINGULAR:-/usr/bin/Singular}
while getopts "s:t:o:" opt; do
  case $opt in
    s) SURFACE=$OPTARG ;;
    t) LIMIT=$OPTARG ;;
    o) OUT=$OPTARG ;;
    *) sed -n 2,25p "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
JOBS=("$@")
[ ${#JOBS[@]} -eq 0 ] && JOBS=(Su_dp Su_lp Su_slimgb Su_modstd Su_p Sp_p Sc_p Sp_dp Sp_slimgb Sp_modstd Sc_dp Sc_slimgb Sc_modstd)

DIR=$(dirname "$OUT")/work
mkdir -p "$DIR"
POLYS=$DIR/polys.sing
if [ ! -x build/bench/study_singular ]; then
  echo "study_singular.sh: build/bench/study_singular missing (cmake --build build --target study_singular)" >&2
  exit 1
fi
nice build/bench/study_singular "$SURFACE" -o "$POLYS"
[ -f "$OUT" ] || printf 'job\tstage\twall_s\tcpu_s\tcount\tnote\n' >"$OUT"

# Singular helpers, shared by every job. stage(name, t0, c0, count, note) appends one line to the log file.
preamble() { # $1 = ring line, $2 = log file
  cat <<SING
system("--ticks-per-sec", 1000);
LIB "elim.lib"; LIB "modstd.lib";
setcores(1);
$1
execute(read("$POLYS"));
int t0; int c0;
proc stage(string name, int w0, int cc0, def n, string note)
{
  write(":a $2", name + "|" + string(rtimer - w0) + "|" + string(timer - cc0) + "|" + string(n) + "|" + note);
}
// Seidenberg: the radical of a zero-dimensional ideal G (a reduced standard basis).
proc rad0(ideal G)
{
  ideal F = finduni(G);
  poly f1 = F[1] / gcd(F[1], diff(F[1], var(1)));
  poly f2 = F[2] / gcd(F[2], diff(F[2], var(2)));
  ideal R = G, f1, f2;
  return(std(R));
}
option(redSB);
SING
}

# The stages of each job (Singular code; I is the system, G its basis).
job_body() {
  local gb="std(I)" sys
  case $1 in
    *_slimgb) gb="slimgb(I)" ;;
    *_modstd) gb="modStd(I)" ;;
  esac
  case $1 in
    Su_*) sys="T, B, C" ;;
    Sp_*) sys="a, b, ap, bp" ;;
    Sc_*) sys="P, Pu" ;;
  esac
  case $1 in
    Su_dp|Su_lp|Su_slimgb|Su_modstd|Sp_dp|Sp_slimgb|Sp_modstd|Sc_dp|Sc_slimgb|Sc_modstd|Su_p|Sp_p|Sc_p) ;;
    *) echo "unknown job $1" >&2; return 1 ;;
  esac
  cat <<SING
ideal I = $sys;
t0 = rtimer; c0 = timer; ideal G = $gb; stage("basis", t0, c0, vdim(G), "vdim, with multiplicity; " + string(size(G)) + " elements");
SING
  [[ $1 == *_p ]] || return 0
  cat <<SING
t0 = rtimer; c0 = timer; ideal Gr = rad0(G); stage("radical", t0, c0, vdim(Gr), "distinct");
SING
  [[ $1 == Su_p ]] && return 0
  cat <<SING
ideal U = std(ideal(T, B, C));
t0 = rtimer; c0 = timer; list L = sat(G, U); ideal Gs = L[1];
stage("sat_Su", t0, c0, vdim(Gs), "vdim of sat(I, S_u), exponent " + string(L[2]));
t0 = rtimer; c0 = timer; ideal Gsr = rad0(Gs); stage("sat_Su_radical", t0, c0, vdim(Gsr), "distinct");
SING
  [[ $1 == Sp_p ]] && return 0
  cat <<SING
ideal Pp = std(ideal(a, b, ap, bp));
t0 = rtimer; c0 = timer; list L2 = sat(Gs, Pp); ideal Gss = L2[1];
stage("sat_Su_Sp", t0, c0, vdim(Gss), "vdim of sat(sat(I, S_u), <a,b,a',b'>), exponent " + string(L2[2]));
t0 = rtimer; c0 = timer; ideal Gssr = rad0(Gss); stage("sat_Su_Sp_radical", t0, c0, vdim(Gssr), "distinct");
SING
}

for job in "${JOBS[@]}"; do
  ring="ring r = 0,(u,v),dp;"
  case $job in
    *_lp) ring="ring r = 0,(u,v),lp;" ;;
    *_p) ring="ring r = 2147483647,(u,v),dp;" ;;
  esac
  log=$DIR/$job.log
  : >"$log"
  { preamble "$ring" "$log"; job_body "$job"; echo "quit;"; } >"$DIR/$job.sing"
  echo "study_singular.sh: $job (limit $LIMIT s, load $(cut -d' ' -f1 /proc/loadavg)) ..." >&2
  set +e
  /usr/bin/time -f "%e %U %S" -o "$DIR/$job.time" timeout "$LIMIT" nice "$SINGULAR" -q "$DIR/$job.sing" \
    >"$DIR/$job.out" 2>&1
  rc=$?
  set -e
  # Singular's timers are in ms (--ticks-per-sec 1000; CPU in steps of 10 ms).
  awk -F'|' -v job="$job" '{ printf "%s\t%s\t%.2f\t%.2f\t%s\t%s\n", job, $1, $2 / 1000, $3 / 1000, $4, $5 }' "$log" |
    tee -a "$OUT" >&2
  # /usr/bin/time writes "Command exited with non-zero status N" first when the command failed.
  read -r wall user sys < <(tail -n 1 "$DIR/$job.time")
  note="exit $rc"
  [ $rc -eq 124 ] && note="time limit $LIMIT s reached"
  printf '%s\tprocess\t%s\t%s\t\t%s\n' "$job" "$wall" "$(awk -v a="$user" -v b="$sys" 'BEGIN { printf "%.2f", a + b }')" "$note" | tee -a "$OUT" >&2
  [ $rc -ne 0 ] && [ $rc -ne 124 ] && tail -n 5 "$DIR/$job.out" >&2
done
echo "study_singular.sh: results in $OUT" >&2
