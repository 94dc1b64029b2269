#!/bin/sh
# test_calibrated.sh -- the CALIBRATED reading's committed files against what
# make paper computes, under the reproducibility contract (tools/contract.sh,
# experiments/rounding-sensitivity/tolerance.tsv): the chosen settings share one
# data reading; the search's per-seed results of the chosen settings (seeds
# 1-5, committed in search.tsv) equal make paper's pcsim + pcfit runs of those
# seeds; make paper's exact-Jacobian Elman-LM run (Figure 6) is the committed
# nw-exact run of experiments/elman-starts; and a sample of the committed
# Elman start runs (runs.tsv) is re-run through pcfit and compared.
# "Equal" is to the last printed digit when the committed file and the rebuilt
# run record the same OpenBLAS version and core type (their provenance lines);
# otherwise within the tolerance of the run's class, and a rounding-dependent
# run is held to what is stable about it.  A mismatch on the same kernels means
# a code change moved the numbers: rerun `make calibrate` and commit its
# outputs.
set -u
export OPENBLAS_NUM_THREADS=1
B=${B:-build}
PCFIT=${PCFIT:-$B/bin/pcfit}
CH=experiments/calibrate-to-paper/chosen.tsv
SE=experiments/calibrate-to-paper/search.tsv
RUNS=experiments/elman-starts/runs.tsv
RSRUNS=experiments/rounding-sensitivity/runs.tsv
. tools/contract.sh
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
for f in "$CH" "$SE" "$RUNS" "$CONTRACT_TOL"; do
    [ -f "$f" ] || { echo "FAIL calibrated_file_exists $f"; exit 1; }
done
metrics() { awk -F'\t' '$1 ~ /^(train_rmse|test_rmse|train_r|test_r)$/ { v[$1] = $2 } END { print v["train_rmse"], v["test_rmse"], v["train_r"], v["test_r"] }' "$1" 2>/dev/null; }
run_tol=$(contract_tol run) && drift_tol=$(contract_tol drift) ||
    { echo "FAIL contract_tolerances_stated ($CONTRACT_TOL)"; exit 1; }
# compare NAME CLASS KERNELS_WANT KERNELS_GOT "WANT" "GOT": one PASS/FAIL line.
compare() {
    if [ "$3" = "$4" ]; then
        if [ "$6" = "$5" ]; then echo "PASS $1 bit-identical ($4)"
        else echo "FAIL $1 got=[$6] want=[$5] kernels=$4 (the same kernels: rerun make calibrate?)"; fi
        return
    fi
    case $2 in
    rounding-robust) tol=$run_tol ;;
    drifting) tol=$drift_tol ;;
    *) echo "FAIL $1 class '$2' has no single-run tolerance"; return ;;
    esac
    if d=$(contract_within "$tol" "$5" "$6"); then
        echo "PASS $1 within the $2 tolerance maxdiff=$d tol=$tol (committed $3, rebuilt $4)"
    else
        echo "FAIL $1 got=[$6] want=[$5] maxdiff=$d tol=$tol ($2; committed $3, rebuilt $4)"
    fi
}
# within_pool NAME "M1 M2 M3 M4" POOL WHERE: a rounding-dependent run on other
# kernels is one more draw of the distribution its committed runs show (POOL:
# their four metrics, one run a line): each metric within 4 sample sd of the
# pool's mean (20 or more runs; beyond 4 sd lies well under 0.1 % of any
# distribution with a finite fourth moment that looks like these).
within_pool() {
    out=$(awk -v g="$2" '{ for (k = 1; k <= 4; k++) { s[k] += $k; q[k] += $k * $k } n++ }
        END { split(g, x, " "); bad = n < 20
            for (k = 1; k <= 4; k++) { m = s[k] / n; sd = sqrt((q[k] - n * m * m) / (n - 1))
                printf "%.4g+-4*%.3g ", m, sd; d = x[k] - m; if (d < 0) d = -d; if (d > 4 * sd) bad = 1 }
            printf "(n=%d)", n; exit bad }' "$3")
    if [ $? -eq 0 ]; then echo "PASS $1 got=[$2] want=[$out] (rounding-dependent; $4)"
    else echo "FAIL $1 got=[$2] want=[$out] (rounding-dependent; $4)"; fi
}
n=$(awk -F'\t' '!/^#/ && $1 != "model" { print $2 }' "$CH" | sort -u | wc -l)
m=$(awk -F'\t' '!/^#/ && $1 != "model"' "$CH" | wc -l)
if [ "$m" -eq 3 ] && [ "$n" -eq 1 ]; then echo "PASS calibrated_three_models_one_data_reading"
else echo "FAIL calibrated_three_models_one_data_reading models=$m readings=$n"; fi

# The search's seed rows of the chosen settings against make paper's runs.
kse=$(prov_kernels "$SE")
awk -F'\t' '$1 == "seed"' "$SE" > "$T/seeds"
if [ ! -s "$T/seeds" ]; then echo "FAIL calibrated_search_has_seed_rows"; fi
while IFS="$(printf '\t')" read -r kind model level form opts seed trr ter tr te; do
    f=results/calibrated/$model/seed-$seed-metrics.tsv
    if [ ! -f "$f" ]; then echo "FAIL calibrated_confirm_$model seed=$seed ($f missing)"; continue; fi
    compare "calibrated_confirm_${model}_seed_$seed" "$(contract_class "calibrated:$model")" \
        "$kse" "$(prov_kernels "$f")" "$trr $ter $tr $te" "$(metrics "$f")"
done < "$T/seeds"

# make paper's exact-Jacobian Elman-LM run of the canonical seed (Figure 6's
# dashed curve) is the committed nw-exact run: the same computation.  On other
# kernels the committed run cannot be matched (the run is rounding-dependent),
# so the identity is shown on this machine's kernels instead (the committed
# row's pcfit options re-run here give Figure 6's run bit for bit), and the
# run is held to what is stable about it: its stop reason is one the committed
# nw-exact runs reach, and its metrics lie within the distribution of the
# committed exact-Jacobian runs (elman-starts' and rounding-sensitivity's).
kruns=$(prov_kernels "$RUNS")
f=results/models/elman/exact-seed-1-metrics.tsv
kf=$(prov_kernels "$f")
got=$(metrics "$f")
row=$(awk -F'\t' '$1 == "nw-exact" && $2 == "u" && $3 == "1"' "$RUNS")
want=$(printf '%s\n' "$row" | cut -f7-10 | tr '\t' ' ')
if [ -z "$row" ] || [ ! -f "$f" ]; then
    echo "FAIL elman_starts_nw_exact_equals_fig06_exact_seed_1 (no committed row or no $f)"
elif [ "$kruns" = "$kf" ]; then
    compare elman_starts_nw_exact_equals_fig06_exact_seed_1 rounding-dependent "$kruns" "$kf" "$want" "$got"
else
    opts=$(printf '%s\n' "$row" | cut -f4)
    # The re-run uses the kernels Figure 6's run recorded, whatever the environment says.
    # shellcheck disable=SC2086
    OPENBLAS_CORETYPE=${kf#*/} "$PCFIT" $opts --seed 1 results/records/seed-1.tsv > "$T/exact" 2> "$T/err"
    kn=$(prov_kernels "$T/exact")
    if [ "$kn" != "$kf" ]; then
        echo "FAIL elman_starts_nw_exact_equals_fig06_exact_seed_1 Figure 6's run recorded $kf, OPENBLAS_CORETYPE=${kf#*/} ran $kn"
    else
        compare elman_starts_nw_exact_equals_fig06_exact_seed_1_rerun_here rounding-dependent "$kn" "$kf" "$(metrics "$T/exact")" "$got"
    fi
    stop=$(sed -n 's/^# lm: .*, stop: //p' "$f")
    if awk -F'\t' -v s="$stop" '$1 == "nw-exact" && $2 == "u" && $6 == s { ok = 1 } END { exit !ok }' "$RUNS"; then
        echo "PASS elman_starts_nw_exact_seed_1_stop_reason_among_committed stop='$stop' (rounding-dependent; committed $kruns, rebuilt $kf)"
    else
        echo "FAIL elman_starts_nw_exact_seed_1_stop_reason_among_committed stop='$stop' (none of the committed nw-exact runs stops so)"
    fi
    { awk -F'\t' '$1 == "nw-exact" && $2 == "u" { print $7, $8, $9, $10 }' "$RUNS"
      awk -F'\t' '!/^#/ && $3 == "Elman-LM-exact" { print $7, $8, $9, $10 }' "$RSRUNS" 2> /dev/null; } > "$T/pool"
    within_pool elman_starts_nw_exact_seed_1_within_the_committed_distribution "$got" "$T/pool" "committed $kruns, rebuilt $kf"
fi

# A sample of the committed Elman start runs, re-run through pcfit.  The class
# of each start: tolerance.tsv (elman-starts:START); a rounding-dependent run
# re-run on other kernels is held to the distribution of the committed runs of
# its start and input over the seeds.
pin=${kruns#*/}
[ "$kruns" = unknown ] && pin=${kf#*/}
for sample in "oscillator-ls-exact u 1" "nw-static zero 2"; do
    set -- $sample
    name=elman_starts_rerun_$1_$2_seed_$3
    line=$(awk -F'\t' -v s="$1" -v i="$2" -v n="$3" '$1 == s && $2 == i && $3 == n' "$RUNS")
    if [ -z "$line" ]; then echo "FAIL $name (no such run)"; continue; fi
    opts=$(printf '%s\n' "$line" | cut -f4)
    want=$(printf '%s\n' "$line" | cut -f7-10 | tr '\t' ' ')
    # The re-run uses the committed run's kernels when it records them (and this
    # CPU has them: OpenBLAS falls back to its own choice otherwise, which the
    # output's provenance then says), the kernels of results/ when it does not.
    # shellcheck disable=SC2086
    OPENBLAS_CORETYPE=$pin "$PCFIT" $opts --seed "$3" "results/records/seed-$3.tsv" > "$T/out" 2> "$T/err"
    got=$(metrics "$T/out")
    kn=$(prov_kernels "$T/out")
    cls=$(contract_class "elman-starts:$1")
    if [ "$kn" = "$kruns" ] || [ "$cls" != rounding-dependent ]; then
        compare "$name" "$cls" "$kruns" "$kn" "$want" "$got"
        continue
    fi
    awk -F'\t' -v s="$1" -v i="$2" '$1 == s && $2 == i { print $7, $8, $9, $10 }' "$RUNS" > "$T/pool"
    within_pool "${name}_within_the_committed_distribution" "$got" "$T/pool" "committed $kruns, rebuilt $kn"
done
