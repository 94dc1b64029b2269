#!/bin/sh
# bench_pcfit.sh -- wall-clock of pcfit on the measured-data test system
# (tests/sysid-system.awk: 2000 estimation samples), and the comparison with
# SysIdentPy on a measured record.  The fastest of REPEATS runs is kept (the
# least disturbed on a shared machine).
#   pcfit_freerun_train_wall     NARX with 10 input and 10 output delays and 10
#                                hidden nodes: the series-parallel fit (eqs.
#                                9-12, 500 epochs), then free-run
#                                Levenberg-Marquardt until it stops by itself
#                                (early stopping on the last 20 % of the
#                                record, patience 50; epoch cap 1000).  Target:
#                                under 5 s on the 2-core machine.
#   pcfit_freerun_train_epochs   free-run LM epochs to the stop
#   pcfit_starts5_wall           --starts 5 with the measured-data defaults
#                                (delays 1:2, 10 hidden), each start with its
#                                free-run training (cap 1000 epochs)
#   pcfit_poly_search_wall       pcfit search --model poly over its default grid
#                                (96 configurations: dead time 0,1; input delays
#                                0,1,2,4; feedback delays 1,2,3,4; degree 1,2,3),
#                                FROLS on the first 80 % of the record, the
#                                winner refitted
#   pcfit_poly_search_configurations  the configurations searched
# The peer comparison (SysIdentPy is not on Debian, so against its published
# result): FROLS on the buck converter record of tests/data/buck with
# SysIdentPy's settings, against the terms and error reduction ratios
# SysIdentPy publishes for it (tests/data/buck/sysidentpy-frols.tsv):
#   pcfit_sysidentpy_frols_same_terms      terms chosen as SysIdentPy, in its order
#   pcfit_sysidentpy_frols_same_err        ERRs equal to SysIdentPy's printed 4 digits
#   pcfit_sysidentpy_frols_err_max_reldiff largest relative difference of an ERR
#                                          from SysIdentPy's printed value
set -eu
PCFIT=${PCFIT:-${B:-build}/bin/pcfit}
REPEATS=3
export OPENBLAS_NUM_THREADS=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk -v seed=1 -v n=2000 -f tests/sysid-system.awk > "$tmp/est.csv"
now() { date +%s.%N; }
# fastest NAME CMD...: the best wall time of REPEATS runs of CMD (stdout to $tmp/NAME.txt)
fastest() {
    name=$1; shift
    best=
    for r in $(seq $REPEATS); do
        t0=$(now)
        "$@" > "$tmp/$name.txt"
        t1=$(now)
        w=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
        if [ -z "$best" ] || awk -v a="$w" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$w; fi
    done
    echo "bench $name $best s"
}
fastest pcfit_freerun_train_wall "$PCFIT" --model narx --input u --output y --input-delay 0 --in-delays 10 \
    --fb-delays 10 --hidden 10 --freerun-epochs 1000 --estimation "$tmp/est.csv"
echo "bench pcfit_freerun_train_epochs $(sed -n 's/^freerun_training_epochs	//p' "$tmp/pcfit_freerun_train_wall.txt") 1"
fastest pcfit_starts5_wall "$PCFIT" --model narx --freerun-epochs 1000 --starts 5 --estimation "$tmp/est.csv"
fastest pcfit_poly_search_wall "$PCFIT" search --model poly --estimation "$tmp/est.csv"
echo "bench pcfit_poly_search_configurations $(sed -n 's/^search_configurations	//p' "$tmp/pcfit_poly_search_wall.txt") 1"
# the peer comparison
D=tests/data/buck
"$PCFIT" --model poly --input input --output y --scale none --input-delay 1 --in-delays 1 --fb-delays 2 \
    --degree 2 --terms aic --max-terms 8 --estimation "$D/buck_id.csv" > "$tmp/buck.txt"
awk -F'\t' '/^# [0-9]+\t/ { sub(/^# /, "", $1); printf "%s\t%s\t%.17g\n", $1, $2, $3 }' "$tmp/buck.txt" > "$tmp/ours"
grep -v '^#' "$D/sysidentpy-frols.tsv" > "$tmp/theirs"
paste "$tmp/ours" "$tmp/theirs" | awk -F'\t' -v n="$(wc -l < "$tmp/theirs")" '
    { if ($1 == $4 && $2 == $5) same++; if (sprintf("%.3E", $3) == $6) err++
      d = ($3 - $6) / $6; if (d < 0) d = -d; if (d > m) m = d }
    END { printf "bench pcfit_sysidentpy_frols_same_terms %d of_%d\n", same, n
          printf "bench pcfit_sysidentpy_frols_same_err %d of_%d\n", err, n
          printf "bench pcfit_sysidentpy_frols_err_max_reldiff %.2g 1\n", m }'
