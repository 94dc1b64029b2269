#!/bin/sh
# verify.sh -- make verify: compare every result file of a rebuild with the
# checksum list and the reference results of an archive made by make dist,
# under the reproducibility contract (README, "Checking a rebuild"):
#   - the same OpenBLAS version and core type as the archive's results: every
#     file must be bit identical (its checksum, without the "# commit:" line);
#   - other kernels: a file may differ where the contract allows
#     (experiments/rounding-sensitivity/tolerance.tsv): every number of a file
#     of a rounding-robust run within `run` (as TOL * (1 + |x|)), of a
#     drifting one within `drift`; files of rounding-dependent runs, and those
#     derived from them, are not compared number by number; Table 1 must keep
#     every status and claim, its seed means within the tolerance of each
#     row's class; no file may differ in its words.
# Usage: verify.sh REFERENCE [RESULTS_DIR]
#   REFERENCE: an archive NAME.tar.gz made by make dist, or a directory holding
#   results.sha256 and results/ (an unpacked archive's dist/);
#   RESULTS_DIR: the rebuild's results/ (default results).
# Prints one line per file that is not bit identical and a verdict; exit
# status 0 when the rebuild satisfies the contract, 1 otherwise.
set -u
ref=${1:?usage: verify.sh REFERENCE [RESULTS_DIR]}
res=${2:-results}
. tools/contract.sh
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
case $ref in
*.tar.gz)
    [ -f "$ref" ] || { echo "verify: no archive $ref"; exit 1; }
    mkdir -p "$T/ref"
    tar -xzf "$ref" -C "$T/ref" --wildcards '*/dist/*' || { echo "verify: $ref: not an archive of make dist"; exit 1; }
    echo "verify: archive $ref"
    ref=$(ls -d "$T"/ref/*/dist | head -n 1) ;;
esac
list=$ref/results.sha256
[ -f "$list" ] || { echo "verify: no $list (an archive made by make dist holds it)"; exit 1; }
hdr() { sed -n "s/^# $1: //p" "$list" | head -n 1; }
rkern="$(hdr openblas_version)/$(hdr openblas_core)"
echo "verify: reference: version $(hdr version), commit $(hdr commit), OpenBLAS $rkern, $(grep -vc '^#' "$list") result files"
# The rebuild's kernels: its result files must all say the same.
find "$res" -type f ! -name '*.tmp' | LC_ALL=C sort > "$T/files"
tr '\n' '\0' < "$T/files" | xargs -0 awk '
    FNR == 1 { if (f != "" && prov) print o "/" k; f = FILENAME; prov = $0 ~ /^# program: /; o = k = "" }
    prov && /^# openblas_version: / { o = $3 } prov && /^# openblas_core: / { k = $3 }
    END { if (f != "" && prov) print o "/" k }' > "$T/k"
nk=$(sort -u "$T/k" | wc -l)
nkern=$(sort -u "$T/k" | head -n 1)
if [ "$nk" -ne 1 ]; then echo "verify: the rebuild mixes OpenBLAS kernels ($(sort -u "$T/k" | tr '\n' ' ')): rebuild with make paper"; exit 1; fi
same=no; [ "$nkern" = "$rkern" ] && same=yes
here=$(sh tools/commit.sh)
echo "verify: rebuild:   $res, commit $here, OpenBLAS $nkern"
[ "${here%-dirty}" = "$(hdr commit)" ] && [ "$here" = "${here%-dirty}" ] ||
    echo "verify: note: this tree is $here, the archive's is $(hdr commit): a rebuild of other source need not match"
run_tol=$(contract_tol run); drift_tol=$(contract_tol drift); mse=$(contract_tol mean_se)
# The class of a result file: its "files" row in tolerance.tsv (the longest
# prefix, or PREFIX*SUFFIX), rounding-robust when none names it.
awk -F'\t' '$1 == "files" { print $2 "\t" $3 }' "$CONTRACT_TOL" > "$T/prefixes"
awk -F'\t' '$1 == "class" { print $2 "\t" $3 }' "$CONTRACT_TOL" > "$T/classes"
# The rebuild's checksums of the listed files (one process), joined with the
# list: identical files need nothing more.
grep -v '^#' "$list" > "$T/want"
n=$(wc -l < "$T/want")
cut -c67- "$T/want" | while read -r path; do
    [ -f "$res/${path#results/}" ] && printf '%s\n' "$res/${path#results/}"
done > "$T/present"
perl tools/checksums.pl - < "$T/present" | sed "s|  $res/|  results/|" > "$T/got"
awk 'FNR == NR { g[$2] = $1; next } !($2 in g) { print "missing", $2; next } g[$2] != $1 { print "differs", $2 }' \
    "$T/got" "$T/want" > "$T/todo"
nmiss=$(grep -c '^missing' "$T/todo" || :)
nid=$((n - $(wc -l < "$T/todo")))
grep '^missing' "$T/todo" | while read -r what path; do echo "  missing    $path"; done
grep '^differs' "$T/todo" | while read -r what path; do echo "$path"; done > "$T/differ"
# Each differing file: its class, then one batch comparison (tools/compare.awk)
# with the class's tolerance: rounding-dependent and Table 1 files with none
# (their words must still agree only for Table 1, checked below with its numbers).
awk -F'\t' -v same="$same" -v rt="$run_tol" -v dt="$drift_tol" -v ref="$ref" -v res="$res" '
    FILENAME == ARGV[1] { c[$1] = $2; next }
    FILENAME == ARGV[2] { pre[$1] = $2; next }
    { p = $0; best = 0; g = ""
      for (q in pre) {
          # a prefix, or with one "*" a prefix and a suffix (seed-*-curve.tsv)
          a = q; b = ""
          if ((s = index(q, "*")) > 0) { a = substr(q, 1, s - 1); b = substr(q, s + 1) }
          hit = index(p, a) == 1 && (b == "" || (length(p) >= length(a) + length(b) && substr(p, length(p) - length(b) + 1) == b))
          if (hit && length(q) > best) { best = length(q); g = pre[q] }
      }
      k = g == "" ? "rounding-robust" : (g in c) ? c[g] : g
      if (k == "build") { print "B\t" p; next }
      if (same == "yes") { print "S\t" p; next }
      t = k == "rounding-dependent" || k == "table1" ? 1e300 : k == "drifting" ? dt : rt
      r = p; sub(/^results\//, "", r)
      printf "C\t%s\t%s/%s\t%g\t%g\t%s|%s\n", ref "/" p, res, r, t, t, p, k }' \
    "$T/classes" "$T/prefixes" "$T/differ" > "$T/jobs"
grep '^C' "$T/jobs" | cut -f2- | awk -v batch=1 -f tools/compare.awk > "$T/cmp"
{
    sed -n 's/^B\t\(.*\)/  build      \1 (the build'"'"'s own description: not compared)/p' "$T/jobs"
    sed -n 's/^S\t\(.*\)/  differs    \1 (the same kernels: bits should match)/p' "$T/jobs"
    awk -F'\t' -v rt="$run_tol" -v dt="$drift_tol" '{ split($1, pk, "|"); p = pk[1]; k = pk[2]; st = $2
        t = k == "drifting" ? dt : rt
        if (k == "rounding-dependent")
            printf "  dependent  %s (a rounding-dependent run, or derived from one: compared by the seed statistics; largest difference %s, %s)\n", p, $3, st
        else if (k == "table1")
            printf "  %s %s (%s)\n", st == "text" ? "BEYOND    " : "table1    ", p, st == "text" ? "its words differ: " $7 : "numbers differ, words the same: Table 1 is checked below"
        else if (st == "same")
            printf "  samedata   %s\n", p
        else if (st == "within")
            printf "  within     %s (%s, tolerance %s; largest difference %s)\n", p, k, t, $3
        else
            printf "  BEYOND     %s (%s, tolerance %s: %s, %s)\n", p, k, t, st, $7 }' "$T/cmp"
} > "$T/report"
grep -v '^  samedata ' "$T/report"
nsame=$(grep -c '^  samedata ' "$T/report" || :)
nbad=$(grep -c '^  \(BEYOND\|differs\) ' "$T/report" || :)
nwithin=$(grep -c '^  \(within\|table1\) ' "$T/report" || :)
ndep=$(grep -c '^  dependent ' "$T/report" || :)
nbuild=$(grep -c '^  build ' "$T/report" || :)
note=; [ "$nbuild" -gt 0 ] && note=" ($nbuild not compared: the build's own description)"
if [ "$same" = yes ]; then
    if [ "$nbad" -eq 0 ] && [ "$nmiss" -eq 0 ]; then
        echo "verify: bit identical: $nid of $n result files$note (OpenBLAS $nkern, as the archive's)"; exit 0
    fi
    echo "verify: NOT bit identical although the kernels are the archive's ($nkern): $nbad differ, $nmiss missing, $nid identical"; exit 1
fi
# Table 1 across kernels: statuses and claims identical, seed means within
# the tolerance of each row's class.
t1=table1-model-comparison.tsv
tab=$(awk -F'\t' -v rt="$run_tol" -v dt="$drift_tol" -v mse="$mse" '
    FNR == NR { if ($1 == "class") cls[$2] = $3; next }
    FILENAME == ARGV[2] { if (/^#/ || $1 == "model") next; key = $1 FS $2; rs[key] = $10; rcs[key] = $14; rm[key] = $5; rsd[key] = $6; rn[key] = $9; rcm[key] = $11; rcsd[key] = $12; next }
    /^#/ || $1 == "model" { next }
    { key = $1 FS $2; n++
      if (!(key in rs)) { printf "row %s %s missing; ", $1, $2; bad++; next }
      if ($10 != rs[key] || $14 != rcs[key]) { printf "status of %s %s: %s / %s -> %s / %s; ", $1, $2, rs[key], rcs[key], $10, $14; bad++ }
      if ($1 == "claim") next
      for (col = 0; col < 2; col++) {
          if (col && $11 == "NA") continue
          c = cls[(col ? "calibrated:" : "principled:") $1]; if (c == "") c = "rounding-robust"
          se = (col ? rcsd[key] : rsd[key]) * sqrt(2 / rn[key])
          t = c == "rounding-robust" ? rt : c == "drifting" ? dt : mse * se
          t += 1e-6   # the table prints 6 decimals
          d = (col ? $11 - rcm[key] : $5 - rm[key]); if (d < 0) d = -d
          if (d > t) { printf "mean of %s %s%s moved %g > %g (%s); ", $1, $2, col ? " (calibrated)" : "", d, t, c; bad++ } } }
    END { if (!n) { printf "no rows; "; bad++ } ; exit bad > 0 }' "$CONTRACT_TOL" "$ref/results/$t1" "$res/$t1" 2>&1)
t1ok=$?
if [ "$nbad" -eq 0 ] && [ "$nmiss" -eq 0 ] && [ "$t1ok" -eq 0 ]; then
    echo "verify: the kernels differ (archive $rkern, rebuild $nkern): bits match only for the same OpenBLAS version and core type"
    echo "verify: within the stated tolerance, conclusions unchanged: of $n result files $nid identical, $nsame with the same numbers (only their provenance names other kernels), $nwithin within tolerance, $ndep of rounding-dependent runs$note; Table 1's statuses and claims the same, its means within tolerance"
    exit 0
fi
echo "verify: the kernels differ (archive $rkern, rebuild $nkern): NOT within the stated tolerance: $nbad beyond, $nmiss missing${tab:+; Table 1: $tab}"
exit 1
