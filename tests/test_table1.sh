#!/bin/sh
# test_table1.sh -- Table 1 against the paper: every entry's seed mean within
# its tolerance, or, for an entry marked as an expected deviation, outside it
# (so the mark cannot go stale), on the principled and the calibrated columns,
# the calibrated one also on the seeds its search never saw alone; the paper's
# qualitative orderings; at least 20 seeds; the canonical record equal to the seed record it stands for.
# Needs results/table1-model-comparison.tsv (make check builds it).
set -u
PAPER=experiments/table1-model-comparison/paper-table1.tsv
TAB=results/table1-model-comparison.tsv
if [ ! -f "$TAB" ]; then echo "FAIL table1_results_exist ($TAB missing)"; exit 1; fi
awk -F'\t' -v paper="$PAPER" '
BEGIN {
    while ((getline line < paper) > 0) {
        if (line ~ /^#/ || line == "") continue
        split(line, f, "\t")
        key = f[1] SUBSEP f[2]
        P[key] = f[3]; T[key] = f[4]; X[key] = f[5]; CX[key] = f[7]; order[++n] = key
    }
}
/^#/ || $1 == "model" { next }
{ key = $1 SUBSEP $2; seen[key] = 1; mean[key] = $5; nseeds[key] = $9; status[key] = $10
  cmean[key] = $11; cn[key] = $13; cstatus[key] = $14; umean[key] = $15; un[key] = $16; ustatus[key] = $17 }
END {
    for (i = 1; i <= n; i++) {
        key = order[i]; split(key, k, SUBSEP)
        name = "table1_" k[1] "_" k[2]
        if (T[key] == "NA" && k[1] != "claim") continue   # annotation, not a Table 1 entry
        if (!(key in seen)) { print "FAIL " name " missing from the table"; continue }
        if (k[1] == "claim") {
            holds = (status[key] == "reproduced")
            if (X[key] == "no")
                print (holds ? "PASS " : "FAIL ") name " claim holds on the seed means"
            else
                print (!holds ? "PASS " : "FAIL ") name " expected deviation: claim does not hold (mark stale if FAIL)"
            choldsc = (cstatus[key] == "reproduced")
            if (CX[key] == "no")
                print (choldsc ? "PASS " : "FAIL ") name "_calibrated claim holds on the calibrated seed means"
            else
                print (!choldsc ? "PASS " : "FAIL ") name "_calibrated expected deviation: claim does not hold (mark stale if FAIL)"
            continue
        }
        d = mean[key] - P[key]; if (d < 0) d = -d
        within = (d <= T[key] + 0)
        if (X[key] == "no")
            printf "%s %s got=%.4f want=%.4f tol=%s\n", (within ? "PASS" : "FAIL"), name, mean[key], P[key], T[key]
        else
            printf "%s %s expected_deviation got=%.4f paper=%.4f tol=%s (outside; FAIL means the mark is stale)\n", (!within ? "PASS" : "FAIL"), name, mean[key], P[key], T[key]
        st_ok = within ? (status[key] == "reproduced") : (status[key] ~ /^not reproduced/)
        print (st_ok ? "PASS " : "FAIL ") name "_status_column " status[key]
        if (k[1] != "claim")
            printf "%s %s_n_seeds got=%d want>=20\n", (nseeds[key] >= 20 ? "PASS" : "FAIL"), name, nseeds[key]
        # The calibrated reading of the same entry.
        cd = cmean[key] - P[key]; if (cd < 0) cd = -cd
        cwithin = (cd <= T[key] + 0)
        if (CX[key] == "no")
            printf "%s %s_calibrated got=%.4f want=%.4f tol=%s\n", (cwithin ? "PASS" : "FAIL"), name, cmean[key], P[key], T[key]
        else
            printf "%s %s_calibrated expected_deviation got=%.4f paper=%.4f tol=%s (outside; FAIL means the mark is stale)\n", (!cwithin ? "PASS" : "FAIL"), name, cmean[key], P[key], T[key]
        cst_ok = cwithin ? (cstatus[key] == "reproduced") : (cstatus[key] ~ /^not reproduced/)
        print (cst_ok ? "PASS " : "FAIL ") name "_calibrated_status_column " cstatus[key]
        printf "%s %s_calibrated_n_seeds got=%d want>=20\n", (cn[key] >= 20 ? "PASS" : "FAIL"), name, cn[key]
        # ... and on the seeds the calibration search never saw, alone: the
        # same expectation as on all the seeds (a setting fitted to the search
        # seeds must hold on the others).
        ud = umean[key] - P[key]; if (ud < 0) ud = -ud
        uwithin = (ud <= T[key] + 0)
        if (CX[key] == "no")
            printf "%s %s_calibrated_unsearched got=%.4f want=%.4f tol=%s n=%d\n", (uwithin ? "PASS" : "FAIL"), name, umean[key], P[key], T[key], un[key]
        else
            printf "%s %s_calibrated_unsearched expected_deviation got=%.4f paper=%.4f tol=%s n=%d (FAIL means the mark is stale)\n", (!uwithin ? "PASS" : "FAIL"), name, umean[key], P[key], T[key], un[key]
        ust_ok = uwithin ? (ustatus[key] == "reproduced") : (ustatus[key] ~ /^not reproduced/)
        print (ust_ok ? "PASS " : "FAIL ") name "_calibrated_unsearched_status_column " ustatus[key]
        printf "%s %s_calibrated_unsearched_n_seeds got=%d want>=15\n", (un[key] >= 15 ? "PASS" : "FAIL"), name, un[key]
    }
}' "$TAB"
# Extra rows are present for every metric.
for m in Elman-LM-exact NARX-R-freerun harmonic-time Elman-oscillator Elman-oscillator-zero-input; do
    c=$(awk -F'\t' -v m=$m '$1 == m' "$TAB" | wc -l)
    if [ "$c" -eq 4 ]; then echo "PASS table1_extra_row_$m"; else echo "FAIL table1_extra_row_$m got=$c want=4"; fi
done
# The canonical record is identical to its seed record (same seed, same
# program) but for the commit line, which records when each was made: the
# single run is one of the seeds of the spread.
canon=$(sed -n 's/^CANONICAL_SEED := //p' Makefile)
tmpc=$(mktemp)
grep -v '^# commit:' results/fig04-simulated-data.tsv > "$tmpc"
if grep -v '^# commit:' "results/records/seed-$canon.tsv" | cmp -s - "$tmpc"; then
    echo "PASS canonical_record_equals_seed_record seed=$canon"
else
    echo "FAIL canonical_record_equals_seed_record seed=$canon"
fi
rm -f "$tmpc"
