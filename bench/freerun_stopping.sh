#!/bin/sh
# freerun_stopping.sh -- the evidence behind pcfit's free-run early-stopping
# default.  For a fast and a slowly varying record of the measured-data test
# system (tests/sysid-system.awk; slow: -v hold=100, a random input level held
# for 100 samples), seeds 1..5 (estimation record seed s, 2000 samples; an
# independent validation record seed 100+s, 1000 samples) and two NARX sizes
# (small: the measured-data defaults, delays 1:2 and 10 hidden, 61
# parameters; large: taps u(t)..u(t-10), y(t-1)..y(t-10), 10 hidden, 231
# parameters), with --freerun-epochs 1000, it runs free-run training with
# early stopping at patience 6 (MATLAB's max_fail), 20 and 50, and without
# early stopping, and prints one line per run
#   RECORD MODEL SEED SETTING EPOCHS VALIDATION_FREERUN_RMSE
# then the median of each RECORD, MODEL and SETTING over the seeds.  Not part
# of make bench (a few minutes); run it as sh bench/freerun_stopping.sh.
set -eu
PCFIT=${PCFIT:-${B:-build}/bin/pcfit}
export OPENBLAS_NUM_THREADS=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
row() { sed -n "s/^$1	//p" "$2"; }
for rec in fast slow; do
    hold=0; [ $rec = slow ] && hold=100
    for s in 1 2 3 4 5; do
        awk -v seed=$s -v n=2000 -v hold=$hold -f tests/sysid-system.awk > "$tmp/e.csv"
        awk -v seed=$((100 + s)) -v n=1000 -v hold=$hold -f tests/sysid-system.awk > "$tmp/v.csv"
        for model in small large; do
            m=""; [ $model = large ] && m="--input-delay 0 --in-delays 10 --fb-delays 10"
            for set in patience6 patience20 patience50 off; do
                case $set in
                off) o="--freerun-early-stopping off" ;;
                *) o="--freerun-patience ${set#patience}" ;;
                esac
                "$PCFIT" --model narx $m --hidden 10 --freerun-epochs 1000 $o --estimation "$tmp/e.csv" \
                    --validation "$tmp/v.csv" > "$tmp/out.txt"
                printf '%s\t%s\t%s\t%s\t%s\t%s\n' $rec $model $s $set \
                    "$(row freerun_training_epochs "$tmp/out.txt")" "$(row validation_freerun_rmse "$tmp/out.txt")"
            done
        done
    done
done | tee "$tmp/all.tsv"
echo "# median over the 5 seeds: RECORD MODEL SETTING EPOCHS VALIDATION_FREERUN_RMSE"
med() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
for rec in fast slow; do
    for model in small large; do
        for set in patience6 patience20 patience50 off; do
            sel() { awk -F'\t' -v r=$rec -v m=$model -v s=$set -v c=$1 '$1 == r && $2 == m && $4 == s { print $c }' "$tmp/all.tsv"; }
            printf '%s\t%s\t%s\t%s\t%s\n' $rec $model $set "$(sel 5 | med)" "$(sel 6 | med)"
        done
    done
done
