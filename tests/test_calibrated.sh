#!/bin/sh
# test_calibrated.sh -- the CALIBRATED reading's committed files against what
# make paper computes: the chosen settings share one data reading; the search's
# per-seed results of the chosen settings (seeds 1-5, committed in search.tsv)
# equal make paper's pcsim + pcfit runs of those seeds to the last printed
# digit; and a sample of the committed Elman start runs (runs.tsv) is re-run
# through pcfit and compared.  A mismatch means a code change moved the
# numbers: rerun `make calibrate` and commit its outputs.
set -u
export OPENBLAS_NUM_THREADS=1
B=${B:-build}
PCFIT=${PCFIT:-$B/bin/pcfit}
CH=experiments/calibrate-to-paper/chosen.tsv
SE=experiments/calibrate-to-paper/search.tsv
RUNS=experiments/elman-starts/runs.tsv
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
for f in "$CH" "$SE" "$RUNS"; do
    [ -f "$f" ] || { echo "FAIL calibrated_file_exists $f"; exit 1; }
done
n=$(awk -F'\t' '!/^#/ && $1 != "model" { print $2 }' "$CH" | sort -u | wc -l)
m=$(awk -F'\t' '!/^#/ && $1 != "model"' "$CH" | wc -l)
if [ "$m" -eq 3 ] && [ "$n" -eq 1 ]; then echo "PASS calibrated_three_models_one_data_reading"
else echo "FAIL calibrated_three_models_one_data_reading models=$m readings=$n"; fi
# The search's seed rows of the chosen settings against make paper's runs.
awk -F'\t' '$1 == "seed"' "$SE" > "$T/seeds"
if [ ! -s "$T/seeds" ]; then echo "FAIL calibrated_search_has_seed_rows"; fi
while IFS="$(printf '\t')" read -r kind model level form opts seed trr ter tr te; do
    f=results/calibrated/$model/seed-$seed-metrics.tsv
    if [ ! -f "$f" ]; then echo "FAIL calibrated_confirm_$model seed=$seed ($f missing)"; continue; fi
    got=$(awk -F'\t' '$1 ~ /^(train_rmse|test_rmse|train_r|test_r)$/ { v[$1] = $2 } END { print v["train_rmse"], v["test_rmse"], v["train_r"], v["test_r"] }' "$f")
    want="$trr $ter $tr $te"
    if [ "$got" = "$want" ]; then echo "PASS calibrated_confirm_${model}_seed_$seed"
    else echo "FAIL calibrated_confirm_${model}_seed_$seed got=[$got] want=[$want] (rerun make calibrate?)"; fi
done < "$T/seeds"
# The committed nw-exact run of the canonical seed is the computation of
# make paper's exact-Jacobian Elman-LM (Figure 6's dashed curve).
line=$(awk -F'\t' '$1 == "nw-exact" && $2 == "u" && $3 == "1"' "$RUNS" | cut -f7-10 | tr '\t' ' ')
f=results/models/elman/exact-seed-1-metrics.tsv
got=$(awk -F'\t' '$1 ~ /^(train_rmse|test_rmse|train_r|test_r)$/ { v[$1] = $2 } END { print v["train_rmse"], v["test_rmse"], v["train_r"], v["test_r"] }' "$f" 2>/dev/null)
if [ -n "$line" ] && [ "$got" = "$line" ]; then echo "PASS elman_starts_nw_exact_equals_fig06_exact_seed_1"
else echo "FAIL elman_starts_nw_exact_equals_fig06_exact_seed_1 got=[$got] want=[$line]"; fi
# A sample of the committed Elman start runs, re-run through pcfit.
for sample in "oscillator-ls-exact u 1" "nw-static zero 2"; do
    set -- $sample
    line=$(awk -F'\t' -v s="$1" -v i="$2" -v n="$3" '$1 == s && $2 == i && $3 == n' "$RUNS")
    if [ -z "$line" ]; then echo "FAIL elman_starts_rerun_$1_$2_seed_$3 (no such run)"; continue; fi
    opts=$(printf '%s\n' "$line" | cut -f4)
    want=$(printf '%s\n' "$line" | cut -f7-10 | tr '\t' ' ')
    # shellcheck disable=SC2086
    "$PCFIT" $opts --seed "$3" "results/records/seed-$3.tsv" > "$T/out" 2> "$T/err"
    got=$(awk -F'\t' '$1 ~ /^(train_rmse|test_rmse|train_r|test_r)$/ { v[$1] = $2 } END { print v["train_rmse"], v["test_rmse"], v["train_r"], v["test_r"] }' "$T/out")
    if [ "$got" = "$want" ]; then echo "PASS elman_starts_rerun_$1_$2_seed_$3"
    else echo "FAIL elman_starts_rerun_$1_$2_seed_$3 got=[$got] want=[$want] $(head -c 200 "$T/err")"; fi
done
