#!/bin/sh
# test_rounding.sh -- the reproducibility contract on make paper's own Table 1
# runs.  experiments/rounding-sensitivity/runs.tsv holds every Table 1 run
# (selection, principled, calibrated, the exact-Jacobian Elman-LM) under
# several OpenBLAS core types.  When it holds the kernels make paper ran with
# (the results' provenance lines: OpenBLAS version and core type), every run of
# make paper must equal its committed twin to the last printed digit, stop
# reason and epoch count included.  Otherwise the contract of tolerance.tsv
# applies: a rounding-robust run within `run` of the committed run of every
# core type, a drifting one within `drift`; a rounding-dependent class by its
# seed statistics (each Table 1 seed mean within `mean_se` standard errors of
# every committed core type's mean) and its stop reasons (each one among those
# the committed runs of that class reach); and every Table 1 status and claim
# as under every committed core type.  Also: the committed runs themselves
# satisfy the contract (rounding-sensitivity report's summary).
set -u
B=${B:-build}
RS=experiments/rounding-sensitivity
RUNS=$RS/runs.tsv
. tools/contract.sh
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
[ -f "$RUNS" ] || { echo "FAIL rounding_runs_committed ($RUNS missing: run make rounding)"; exit 1; }
[ -f results/rounding-sensitivity.tsv ] || { echo "FAIL rounding_report_built (make paper builds it)"; exit 1; }

# The committed runs satisfy the contract they state.
holds=$(awk -F'\t' '$1 == "summary" { print $16 }' results/rounding-sensitivity.tsv)
bad=$(awk -F'\t' '($1 == "entry" && ($11 + 0 > $13 + 0)) || (($1 == "claim" || $1 == "selection") && $16 == "no") || ($1 == "entry" && $16 == "no") { printf "%s:%s:%s ", $2, $3, $4 }' results/rounding-sensitivity.tsv)
if [ "$holds" = yes ]; then echo "PASS rounding_committed_runs_satisfy_the_contract cores=$(awk -F'\t' '!/^#/ { print $1 }' "$RUNS" | sort -u | tr '\n' ' ')"
else echo "FAIL rounding_committed_runs_satisfy_the_contract holds=$holds beyond=[$bad]"; fi
ncores=$(awk -F'\t' '!/^#/ { print $1 }' "$RUNS" | sort -u | wc -l)
[ "$ncores" -ge 3 ] && echo "PASS rounding_three_core_types_or_more n=$ncores" || echo "FAIL rounding_three_core_types_or_more n=$ncores"

# make paper's runs as rows of the committed file's kind (collect checks that
# every file records one core type, the one asked for).
kern=$(prov_kernels results/table1-model-comparison.tsv)
core=${kern#*/}
seeds=$(awk -F'\t' '!/^#/ && $2 == "principled" && $3 == "BP" { print $4 }' "$RUNS" | sort -un | paste -sd, -)
if ! "$B/exp/rounding-sensitivity" collect "$T/paper.tsv" "$core" "$seeds" \
        select=results/select-hyperparameters-chosen.txt \
        principled:BP=results/models/bp/seed-@-metrics.tsv \
        principled:Elman-LM=results/models/elman/static-seed-@-metrics.tsv \
        principled:NARX-R=results/models/narx-r/seed-@-metrics.tsv \
        calibrated:BP=results/calibrated/BP/seed-@-metrics.tsv \
        calibrated:Elman-LM=results/calibrated/Elman-LM/seed-@-metrics.tsv \
        calibrated:NARX-R=results/calibrated/NARX-R/seed-@-metrics.tsv 2> "$T/err"; then
    echo "FAIL rounding_collect_make_paper_runs $(head -c 300 "$T/err")"; exit 0
fi
"$B/exp/rounding-sensitivity" collect "$T/exact.tsv" "$core" 1 \
    extra:Elman-LM-exact=results/models/elman/exact-seed-@-metrics.tsv 2>> "$T/err" &&
    grep -v '^#' "$T/exact.tsv" >> "$T/paper.tsv"
kver=$(sed -n 's/^# openblas_version: //p' "$RUNS" | head -n 1)
have=no
[ "${kern%/*}" = "$kver" ] && awk -F'\t' -v c="$core" '!/^#/ && $1 == c { f = 1 } END { exit !f }' "$RUNS" && have=yes

if [ "$have" = yes ]; then
    # Bit for bit against the committed runs of the same kernels.
    awk -F'\t' -v c="$core" 'FNR == NR { if (!/^#/ && $1 == c) w[$2 FS $3 FS $4] = $0; next }
        !/^#/ { k = $2 FS $3 FS $4; n++
            if (!(k in w)) { printf "FAIL rounding_same_kernels_%s_%s_seed_%s (no committed run under %s)\n", $2, $3, $4, c; bad++; next }
            if (w[k] != $0) { printf "FAIL rounding_same_kernels_%s_%s_seed_%s got=[%s] want=[%s]\n", $2, $3, $4, $0, w[k]; bad++ } }
        END { printf "%s rounding_make_paper_runs_bit_identical_to_committed n=%d differ=%d kernels=%s\n", bad ? "FAIL" : "PASS", n, bad, c }' \
        "$RUNS" "$T/paper.tsv"
else
    committed=$(awk -F'\t' '!/^#/ { print $1 }' "$RUNS" | sort -u | tr '\n' ',' | sed 's/,$//')
    run_tol=$(contract_tol run); drift_tol=$(contract_tol drift); mse=$(contract_tol mean_se)
    awk -F'\t' '$1 == "class" { print $2 "\t" $3 }' "$CONTRACT_TOL" > "$T/classes"
    awk -F'\t' -v rt="$run_tol" -v dt="$drift_tol" -v mse="$mse" -v kern="$kern" -v committed="$committed" '
        FILENAME == ARGV[1] { cls[$1] = $2; next }
        FILENAME == ARGV[2] { if (/^#/) next
            g = $2 ":" $3; cores[$1] = 1; stops[g FS $6] = 1
            for (k = 1; k <= 4; k++) { v[$1 FS g FS $4 FS k] = $(6 + k); s1[$1 FS g FS k] += $(6 + k); s2[$1 FS g FS k] += $(6 + k) ^ 2 }
            ns[$1 FS g]++; sel[$1] = ($3 == "selection") ? $6 : sel[$1]; next }
        !/^#/ { g = $2 ":" $3
            if ($3 == "selection") { for (c in cores) if (sel[c] != $6) { printf "FAIL rounding_selection_as_committed got=%s want=%s (%s)\n", $6, sel[c], c; bad++ }
                                     nsel++; next }
            kind = cls[g]; mine[g]++
            for (k = 1; k <= 4; k++) { m1[g FS k] += $(6 + k); got[g FS $4 FS k] = $(6 + k) }
            if (kind == "rounding-dependent") { if (!((g FS $6) in stops)) { printf "FAIL rounding_stop_reason_among_committed %s seed %s stop=%s\n", g, $4, $6; bad++ } ; nstop++ ; next }
            t = kind == "rounding-robust" ? rt : kind == "drifting" ? dt : -1
            if (t < 0) { printf "FAIL rounding_class_stated %s\n", g; bad++; next }
            for (c in cores) for (k = 1; k <= 4; k++) { d = $(6 + k) - v[c FS g FS $4 FS k]; if (d < 0) d = -d
                if (d > dmax[kind]) dmax[kind] = d
                if (d > t) { printf "FAIL rounding_run_within_%s_tolerance %s seed %s metric %d got=%s want=%s (%s) tol=%g\n", kind, g, $4, k, $(6 + k), v[c FS g FS $4 FS k], c, t; bad++ } }
            nrun++ }
        END {
            # Seed means of the rounding-dependent classes (all 20 seeds: not the exact row, one seed only).
            for (g in mine) { if (cls[g] != "rounding-dependent" || mine[g] < 2) continue
                for (c in cores) for (k = 1; k <= 4; k++) { n = ns[c FS g]; mu = s1[c FS g FS k] / n
                    sd = sqrt((s2[c FS g FS k] - n * mu * mu) / (n - 1)); se = sd * sqrt(2 / n)
                    d = m1[g FS k] / mine[g] - mu; if (d < 0) d = -d
                    r = se > 0 ? d / se : 0; if (r > rmax) rmax = r
                    if (d > mse * se) { printf "FAIL rounding_dependent_seed_mean_within_%g_se %s metric %d diff=%g se=%g (%s)\n", mse, g, k, d, se, c; bad++ } ; nmean++ } }
            printf "%s rounding_make_paper_runs_under_the_contract kernels=%s committed=%s robust_runs=%d stop_reasons=%d seed_means=%d selection=%d beyond=%d max_robust=%.2g max_drifting=%.2g max_mean_se=%.2f\n",
                bad ? "FAIL" : "PASS", kern, committed, nrun, nstop, nmean, nsel, bad, dmax["rounding-robust"], dmax["drifting"], rmax }' \
        "$T/classes" "$RUNS" "$T/paper.tsv"
fi

# Every Table 1 status of make paper's build (any kernels) is the committed
# runs' status under every core type.
awk -F'\t' 'FNR == NR { if ($1 == "entry" && $7 != "NA") { split($17, s, ","); for (i in s) if (s[i] != s[1]) mixed[$2 FS $3 FS $4] = 1; st[$2 FS $3 FS $4] = s[1] } ; next }
    /^#/ || $1 == "model" || $1 == "claim" || $3 == "NA" { next }
    { for (col = 0; col < 2; col++) { k = (col ? "calibrated" : "principled") FS $1 FS $2; if (!(k in st)) continue
        mine = col ? $14 : $10; sub(/:.*/, "", mine); n++
        if (mine != st[k] || (k in mixed)) { printf "FAIL rounding_table1_status_as_committed %s got=%s committed=%s\n", k, mine, st[k]; bad++ } } }
    END { printf "%s rounding_table1_statuses_as_under_every_committed_core_type n=%d differ=%d\n", (bad || n != 24) ? "FAIL" : "PASS", n, bad }' \
    results/rounding-sensitivity.tsv results/table1-model-comparison.tsv

# The README states the contract's tolerances as tolerance.tsv does.
for k in run drift mean_se; do
    want=$(contract_tol "$k")
    got=$(sed -n "s/.*\`$k\` = \([0-9][0-9.e+-]*\).*/\1/p" README.md | head -n 1)
    if [ -n "$got" ] && awk -v a="$got" -v b="$want" 'BEGIN { exit !(a + 0 == b + 0) }'; then
        echo "PASS rounding_readme_states_tolerance_$k got=$got want=$want"
    else
        echo "FAIL rounding_readme_states_tolerance_$k got='$got' want=$want (README, \"Checking a rebuild\")"
    fi
done
