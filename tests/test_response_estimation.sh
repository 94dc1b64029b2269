#!/bin/sh
# test_response_estimation.sh -- experiments/response-estimation: its records
# are pcsim's (the paper's and the second configuration, several lengths,
# amplitudes and noise levels; a shorter record of a seed is the start of a
# longer one); the summary holds every cell of the grid with its seeds; and
# each target of targets.tsv is met, or, for one marked "not met: REASON",
# still not met (so that the mark cannot go stale).  Needs the results (make
# check builds them).
set -u
export OPENBLAS_NUM_THREADS=1
B=${B:-build}
EXP=$B/exp/response-estimation
PCSIM=$B/bin/pcsim
OTHER=experiments/response-estimation/other.par
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT

# ---- the records against pcsim ----
# same CONFIG LEN SEED AMP NOISE PCSIM_ARGS...: the force and the noisy force
# agree to 1e-9 relative (both printed with 10 significant digits; the
# experiment adds the increment to the run without irregularity, pcsim
# integrates the whole, which rounds differently in the last bits)
same() {
    cfg=$1 len=$2 seed=$3 amp=$4 noise=$5; shift 5
    "$EXP" record "$cfg" "$len" "$seed" "$amp" "$noise" "$T/e.tsv" || { echo "FAIL response_record_$cfg-$len-$seed (record failed)"; return; }
    "$PCSIM" --duration "$len" --seed "$seed" --irregularity-amplitude "$amp" --noise "$noise" "$@" -o "$T/p.tsv"
    got=$(awk -F'\t' 'FNR == 1 { f++ } /^#/ { next } f == 1 { n++; u[n] = $2; a[n] = $3; b[n] = $4 }
        f == 2 { m++; for (k = 3; k <= 4; k++) { x = (k == 3 ? a[m] : b[m]); d = x - $k; if (d < 0) d = -d; r = d / ($k < 0 ? -$k : $k); if (r > w) w = r }
                 if (u[m] != $2) bad++ }
        END { printf "%d %d %d %.2e", n, m, bad, w }' "$T/e.tsv" "$T/p.tsv")
    set -- $got
    if [ "$1" -eq "$2" ] && [ "$1" -gt 0 ] && [ "$3" -eq 0 ] && awk -v w="$4" 'BEGIN { exit !(w <= 1e-9) }'; then
        echo "PASS response_record_equals_pcsim_$(basename "$cfg" .par)_${len}s_seed$seed max_rel=$4 tol=1e-9"
    else
        echo "FAIL response_record_equals_pcsim_$(basename "$cfg" .par)_${len}s_seed$seed rows=$1/$2 u_differ=$3 max_rel=$4"
    fi
}
same paper 20 1 0.5 0.05
same paper 100 7 10 0.01
same "$OTHER" 20 3 2 0.05 --params "$OTHER"
# a shorter record of a seed is the start of a longer one
"$EXP" record paper 100 3 0.5 0.05 "$T/long.tsv"
"$EXP" record paper 20 3 0.5 0.05 "$T/short.tsv"
if head -n 2001 "$T/long.tsv" | cmp -s - "$T/short.tsv"; then echo "PASS response_record_prefix_of_longer"
else echo "FAIL response_record_prefix_of_longer"; fi

# ---- the grid ----
S=results/response-estimation.tsv
TG=results/response-estimation-targets.tsv
if [ ! -f "$S" ] || [ ! -f "$TG" ]; then echo "FAIL response_estimation_results_exist"; exit 1; fi
awk -F'\t' '
/^#/ { next }
{ key = $1 " " $2 " " $3 " " $4; n[key " " $5] = $6 }
END {
    split("20 100 600", L, " "); split("0 0.01 0.05", N, " "); split("0.5 2 10", A, " "); split("fir-ls tc oe choice", E, " ")
    missing = 0; few = 0
    for (i = 1; i <= 3; i++) for (j = 1; j <= 3; j++) for (k = 1; k <= 3; k++) for (e = 1; e <= 4; e++) {
        key = "paper " L[i] " " N[j] " " A[k] " " E[e]
        if (!(key in n)) missing++
        else if (n[key] < 25) few++
    }
    printf "%s response_grid_complete missing=%d\n", missing ? "FAIL" : "PASS", missing
    printf "%s response_grid_seeds_per_cell_at_least_25 cells_below=%d\n", few ? "FAIL" : "PASS", few
    p = n["paper 20 0.05 0.5 choice"]
    printf "%s response_paper_cell_seeds got=%d want=100\n", p == 100 ? "PASS" : "FAIL", p
}' "$S"

# ---- the targets: met, or marked "not met" and not met ----
awk -F'\t' '
/^#/ { next }
{
    name = $1; met = $8; want = $9
    if (want == "met")
        printf "%s response_target_%s got=%s (%s) bound=%s\n", (met == "yes" ? "PASS" : "FAIL"), name, $5, $4, $3
    else if (want ~ /^not met/)
        printf "%s response_target_%s expected_not_met got=%s bound=%s (FAIL means the mark is stale)\n", (met == "no" ? "PASS" : "FAIL"), name, $5, $3
    else
        printf "FAIL response_target_%s expected column %s\n", name, want
}' "$TG"
# ---- the reasons of the "not met" marks, against the run ----
# v CONFIG LEN NOISE AMP ESTIMATOR COLUMN: a value of the summary
v() { awk -F'\t' -v c="$1" -v l="$2" -v n="$3" -v a="$4" -v e="$5" -v k="$6" '!/^#/ { sub(/ +$/, "", $1) } !/^#/ && $1 == c && $2 == l && $3 == n && $4 == a && $5 == e { print $k }' "$S"; }
claim() { if awk "BEGIN { exit !($2) }"; then echo "PASS response_reason_$1"; else echo "FAIL response_reason_$1 ($2)"; fi; }
# other_paper_cell, other_100s_5pct: one pole in every (most) record(s); TC errs more than OE at 20 s
claim other_20s_one_pole "$(v other 20 0.05 0.5 oe 21) == $(v other 20 0.05 0.5 oe 6)"
claim other_100s_one_pole_most "$(v other 100 0.05 0.5 oe 21) * 2 > $(v other 100 0.05 0.5 oe 6)"
claim other_20s_tc_errs_more "$(v other 20 0.05 0.5 tc 7) > $(v other 20 0.05 0.5 oe 7)"
# other_20s_noise_free: without the start the bound is met, the fixed 2 s errs 1.5 times as much
claim other_noise_free_without_start_meets "$(v other 20 0 0.5 choice-ss 7) <= 0.02"
claim other_noise_free_fixed_warmup_half_again "$(v other 20 0 0.5 choice-w2 7) >= 1.4 * $(v other 20 0 0.5 choice 7)"
# other_coverage_100s: every miss has the truth above the interval
claim other_coverage_misses_above "$(v other 100 0.05 0.5 choice 24) == $(v other 100 0.05 0.5 choice 6) - $(v other 100 0.05 0.5 choice 13) && $(v other 100 0.05 0.5 choice 23) < 0"
# the report's table: 2 configurations x 6 cells
tr=$(grep -v '^%' results/response-estimation-table.tex | grep -c '&')
if [ "$tr" -eq 12 ] && grep -q '^\\midrule$' results/response-estimation-table.tex; then echo "PASS response_table_rows n=$tr"; else echo "FAIL response_table_rows got=$tr want=12"; fi

nt=$(grep -vc '^#' experiments/response-estimation/targets.tsv)
nr=$(grep -vc '^#' "$TG")
if [ "$nt" -eq "$nr" ] && [ "$nt" -ge 20 ]; then echo "PASS response_targets_all_evaluated n=$nr"; else echo "FAIL response_targets_all_evaluated targets=$nt results=$nr"; fi
