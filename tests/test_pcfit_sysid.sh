#!/bin/sh
# test_pcfit_sysid.sh -- pcfit as a system-identification user meets it: a known
# nonlinear system (the Wiener-Hammerstein chain of tests/sysid-system.awk,
# output-error noise) simulated into separate estimation and validation CSV
# files with a header row.  Free-run training must beat the series-parallel
# fit's free-run error on validation, NARX must beat the best linear ARX's, a
# saved model must reproduce the training run's rows exactly, and every bad
# input gets one line, a non-zero exit and no output file.
set -u
export OPENBLAS_NUM_THREADS=1
PCFIT=${PCFIT:-${B:-build}/bin/pcfit}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
# has_tmp OUT: true if a temporary of OUT (OUT.tmp.XXXXXX) is left.
has_tmp() { for f in "$1".tmp*; do [ -e "$f" ] && return 0; done; return 1; }
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; }
check() { name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }
row() { sed -n "s/^$1	//p" "$2"; }               # value of row NAME in FILE
lt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 < b + 0) }'; }
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 <= b + 0) }'; }

awk -v seed=1 -v n=2000 -f tests/sysid-system.awk > "$T/est.csv"
awk -v seed=2 -v n=1000 -f tests/sysid-system.awk > "$T/val.csv"
E="--estimation $T/est.csv --validation $T/val.csv"
# taps u(t)..u(t-10): no dead time (the measured-data default is 1)
C="--input u --output y --input-delay 0 --in-delays 10 --fb-delays 10 --hidden 10"

# ---- series-parallel, then free-run training ----
$PCFIT --model narx $C $E > "$T/sp.txt" 2> "$T/sp.err"
$PCFIT --model narx $C --freerun-epochs 1000 --horizon 5 $E -m "$T/model.txt" -o "$T/fr.tsv" \
    > "$T/fr.txt" 2> "$T/fr.err"
sp=$(row validation_freerun_rmse "$T/sp.txt")
fr=$(row validation_freerun_rmse "$T/fr.txt")
check "pcfit_freerun_training_beats_series_parallel_on_validation freerun=$fr series_parallel=$sp" lt "$fr" "$sp"
i0=$(row freerun_training_initial_nrmse "$T/fr.txt")
i1=$(row freerun_training_final_nrmse "$T/fr.txt")
ie=$(row estimation_freerun_nrmse "$T/fr.txt")
check "pcfit_freerun_training_fell_on_estimation initial=$i0 final=$i1" lt "$i1" "$i0"
check "pcfit_freerun_training_final_is_estimation_freerun got=$i1 want=$ie" [ "$i1" = "$ie" ]
check pcfit_freerun_training_reported grep -q '^# free-run training .*estimation free-run nrmse .* -> ' "$T/fr.txt"
# the noise floor: 0.05 on an output range of about 2.4 (nrmse 0.021); the
# free-run model must come within 40 % of it on validation
vn=$(row validation_freerun_nrmse "$T/fr.txt")
check "pcfit_freerun_near_noise_floor nrmse=$vn bound=0.03" lt "$vn" 0.03
check pcfit_stderr_quiet_when_not_a_terminal test ! -s "$T/fr.err" -a ! -s "$T/sp.err"
n=$(grep -c '^[a-z_0-9]*	[-0-9.e+]*$' "$T/fr.txt"); nall=$(grep -vc '^#' "$T/fr.txt")
check "pcfit_every_row_is_name_tab_number rows=$n" [ "$n" -eq "$nall" ]
for s in estimation validation; do
    for mo in onestep kstep freerun; do
        for me in rmse nrmse r fit_pct; do
            grep -q "^${s}_${mo}_${me}	" "$T/fr.txt" || echo "missing ${s}_${mo}_${me}"
        done
    done
done > "$T/missing"
check "pcfit_set_mode_metric_rows_complete $(cat "$T/missing")" [ ! -s "$T/missing" ]

# ---- the best linear ARX: taps 1..10, series-parallel or free-run trained ----
best=
for k in 1 2 3 5 10; do
    for e in 0 100; do
        $PCFIT --model arx --input u --output y --in-delays "$k" --fb-delays "$k" --freerun-epochs $e $E \
            > "$T/arx.txt" 2>/dev/null
        v=$(row validation_freerun_rmse "$T/arx.txt")
        [ -n "$v" ] && { [ -z "$best" ] || lt "$v" "$best"; } && best=$v
    done
done
check "pcfit_narx_beats_best_linear_arx_freerun narx=$fr best_arx=$best" lt "$fr" "$best"

# ---- saved model: pcfit predict reproduces the training run ----
grep '^validation' "$T/fr.txt" > "$T/a"
$PCFIT predict -m "$T/model.txt" --horizon 5 -o "$T/pr.tsv" "$T/val.csv" > "$T/pr.txt"
grep '^validation' "$T/pr.txt" > "$T/b"
check "pcfit_predict_rows_identical rows=$(wc -l < "$T/a")" cmp -s "$T/a" "$T/b"
awk '!/^#/ && $1 == 1 { print $3, $4, $5, $6, $7 }' "$T/fr.tsv" > "$T/a"
awk '!/^#/ { print $3, $4, $5, $6, $7 }' "$T/pr.tsv" > "$T/b"
check "pcfit_predict_outputs_identical rows=$(wc -l < "$T/b")" cmp -s "$T/a" "$T/b"
set -- $(tail -n 1 "$T/model.txt")
check pcfit_model_checksum_is_cksum [ "$(head -n -1 "$T/model.txt" | cksum)" = "$2 $3" ]
check pcfit_model_has_provenance grep -q '^# command: .*--freerun-epochs 1000' "$T/model.txt"
awk '/^parameters /{p=1; next} /^checksum /{p=0} p' "$T/model.txt" > "$T/w"
check "pcfit_model_weights_17_digits n=$(wc -l < "$T/w")" [ "$(wc -l < "$T/w")" -eq 231 ]

# every kind round-trips, on two validation records (per-record rows too)
head -601 "$T/val.csv" > "$T/v1.csv"; { head -1 "$T/val.csv"; tail -n +602 "$T/val.csv"; } > "$T/v2.csv"
for k in arx bp elman elman-exact; do
    $PCFIT --model $k --input u --output y --in-delays 4 --fb-delays 4 --hidden 3 --epochs 4 \
        --estimation "$T/est.csv" --validation "$T/v1.csv" --validation "$T/v2.csv" -m "$T/$k.model" \
        | grep '^validation' > "$T/a"
    $PCFIT predict -m "$T/$k.model" "$T/v1.csv" "$T/v2.csv" | grep '^validation' > "$T/b"
    check "pcfit_predict_roundtrip_$k rows=$(wc -l < "$T/a")" cmp -s "$T/a" "$T/b"
done
check pcfit_per_record_rows grep -q '^validation2_freerun_fit_pct	' "$T/b"

# ---- predict from the input alone ----
# the free run needs only the model's Q = 10 outputs before its first target
cut -d, -f1,2 "$T/val.csv" > "$T/val-u.csv"
init=$(awk -F, 'NR >= 2 && NR <= 11 { printf "%s%s", (NR > 2 ? "," : ""), $3 }' "$T/val.csv")
$PCFIT predict -m "$T/model.txt" --initial "$init" -o "$T/pu.tsv" "$T/val-u.csv" > "$T/pu.txt" 2> "$T/pu.err"
awk '!/^#/ { print $3, $7 }' "$T/pr.tsv" > "$T/a"; awk '!/^#/ { print $3, $4 }' "$T/pu.tsv" > "$T/b"
check "pcfit_predict_input_alone_with_measured_history_is_free_run rows=$(wc -l < "$T/b") $(cat "$T/pu.err")" cmp -s "$T/a" "$T/b"
check pcfit_predict_input_alone_says_so grep -q "no column 'y': simulated from the input alone" "$T/pu.txt"
check pcfit_predict_input_alone_no_metric_rows [ "$(grep -c '^validation_' "$T/pu.txt")" -eq 0 ]
check pcfit_predict_input_alone_columns grep -q '^# set	record	sample	freerun$' "$T/pu.tsv"
# zeros by default: the difference from the free run dies out (a stable model)
$PCFIT predict -m "$T/model.txt" -o "$T/pz.tsv" "$T/val-u.csv" > /dev/null
d=$(awk 'FNR == 1 { f++ } !/^#/ { if (f == 1) a[$3] = $7; else if ($3 > 200) { x = $4 - a[$3]; if (x < 0) x = -x; if (x > m) m = x } }
    END { printf "%.3g", m + 0 }' "$T/pr.tsv" "$T/pz.tsv")
check "pcfit_predict_input_alone_zeros_forgotten max_diff_after_200=$d bound=1e-3" lt "$d" 1e-3
# a record with the output and one without, in one call
$PCFIT predict -m "$T/model.txt" "$T/val.csv" "$T/val-u.csv" > "$T/pm.txt"
grep '^validation_' "$T/pm.txt" | grep -v resid > "$T/a"; grep '^validation_' "$T/pr.txt" | grep -v '_kstep_\|resid' > "$T/b"
check pcfit_predict_mixed_records_metrics_from_measured_only cmp -s "$T/a" "$T/b"

# ---- the same data in other table shapes reads the same ----
printf '\357\273\277' > "$T/bom.csv"; sed 's/$/\r/' "$T/val.csv" >> "$T/bom.csv"
$PCFIT predict -m "$T/model.txt" --horizon 5 "$T/bom.csv" | grep '^validation' > "$T/c"
grep '^validation' "$T/pr.txt" > "$T/b"
check pcfit_csv_bom_crlf_same_rows cmp -s "$T/b" "$T/c"
tr ',' ' ' < "$T/val.csv" > "$T/val.txt"
$PCFIT predict -m "$T/model.txt" --horizon 5 --input 2 --output 3 "$T/val.txt" | grep '^validation' > "$T/c"
check pcfit_whitespace_columns_by_number_same_rows cmp -s "$T/b" "$T/c"

# ---- single-record mode on a CSV with a header row, and stdin ----
$PCFIT --model arx --input u --output y --in-delays 5 --fb-delays 5 "$T/est.csv" > "$T/s1.txt"
$PCFIT --model arx --input u --output y --in-delays 5 --fb-delays 5 - < "$T/est.csv" > "$T/s2.txt"
check pcfit_single_record_csv grep -q '^test_rmse	' "$T/s1.txt"
check pcfit_stdin_equals_file cmp -s "$(grep -v '^#' "$T/s1.txt" > "$T/a"; echo "$T/a")" \
    "$(grep -v '^#' "$T/s2.txt" > "$T/b"; echo "$T/b")"

# ---- validation data outside the estimation range: allowed, counted ----
awk -F, 'NR == 1 { print; next } { printf "%s,%.10g,%s\n", $1, 1.6 * $2, $3 }' "$T/val.csv" > "$T/wide.csv"
$PCFIT --model arx $C --estimation "$T/est.csv" --validation "$T/wide.csv" > "$T/wide.txt"
w=$(row validation_input_outside_range "$T/wide.txt")
check "pcfit_outside_range_counted got=$w" lt 0 "$w"
check pcfit_outside_range_commented grep -q '^# validation samples outside the estimation range' "$T/wide.txt"

# ---- --zero-input: a constant input is then no error ----
awk -F, 'NR == 1 { print; next } { print $1 ",0.25," $3 }' "$T/est.csv" > "$T/cu.csv"
$PCFIT --model narx $C --epochs 20 --zero-input --estimation "$T/cu.csv" > "$T/z.txt" 2> "$T/z.err"
check "pcfit_zero_input_constant_input_allowed $(cat "$T/z.err")" grep -q '^estimation_onestep_rmse' "$T/z.txt"

# ---- progress on a terminal (script gives the fit a pseudo-terminal) ----
if command -v script > /dev/null 2>&1; then
    PC_PROGRESS_DELAY=0 script -qec "$PCFIT --model narx $C --freerun-epochs 1000 $E -o /dev/null" /dev/null > "$T/tty.txt" 2>&1
    check pcfit_progress_on_a_terminal grep -q 'free-run training: epoch [0-9]*, rmse' "$T/tty.txt"
fi

# ---- --help lists every option with its default ----
$PCFIT --help > "$T/help"
for o in --input --output --validation-input --validation-output --train --estimation --validation \
    --first-target --scale --zero-input --model --input-delay --in-delays --fb-delays --degree --terms \
    --max-terms --resid-lags --starts --freerun-patience --grid-input-delay --grid-in-delays --grid-fb-delays \
    --grid-hidden --grid-degree --criterion --initial --plot --hidden --init --init-uniform --seed --epochs --gamma --eta --sample-order \
    --early-stopping --jacobian --freerun-epochs --freerun-early-stopping --horizon -o -m; do
    grep -q -- "^  $o " "$T/help" || echo "$o"
done > "$T/missing"
check "pcfit_help_lists_every_option $(cat "$T/missing")" [ ! -s "$T/missing" ]
check pcfit_help_gives_defaults [ "$(grep -c 'default' "$T/help")" -ge 20 ]

# ---- benchmark files as shipped: a trailing comma, a sparse column, two sets ----
# one file with uEst, yEst, uVal, yVal and a sample time on its first row only,
# every line ending in a comma (an empty, unnamed last column)
paste -d, "$T/est.csv" "$T/val.csv" | awk -F, 'NR == 1 { print "uEst,yEst,uVal,yVal,Ts,"; next }
    NR <= 1001 { printf "%s,%s,%s,%s,%s,\n", $2, $3, $5, $6, NR == 2 ? "0.01" : "" }' > "$T/bench.csv"
head -1001 "$T/est.csv" > "$T/est1000.csv"
$PCFIT --model arx --input-delay 0 --in-delays 3 --fb-delays 3 --input uEst --output yEst \
    --estimation "$T/bench.csv" --validation "$T/bench.csv" --validation-input uVal --validation-output yVal \
    > "$T/b1.txt" 2> "$T/b1.err"
$PCFIT --model arx --input-delay 0 --in-delays 3 --fb-delays 3 --estimation "$T/est1000.csv" \
    --validation "$T/val.csv" > "$T/b2.txt"
check "pcfit_trailing_comma_sparse_column_csv_reads $(cat "$T/b1.err")" grep -q '^validation_freerun_rmse' "$T/b1.txt"
grep '^[ev]' "$T/b1.txt" > "$T/a"; grep '^[ev]' "$T/b2.txt" > "$T/b"
check "pcfit_per_set_column_names_same_rows rows=$(wc -l < "$T/a")" cmp -s "$T/a" "$T/b"
check pcfit_per_set_columns_reported grep -q '^# pcfit: arx (uEst -> yEst; validation uVal -> yVal)' "$T/b1.txt"
# predict takes the validation columns' names too
$PCFIT --model arx --input-delay 0 --in-delays 3 --fb-delays 3 --input uEst --output yEst \
    --estimation "$T/bench.csv" -m "$T/bench.model" > /dev/null
$PCFIT predict -m "$T/bench.model" --validation-input uVal --validation-output yVal "$T/bench.csv" \
    | grep '^validation' > "$T/a"
$PCFIT predict -m "$T/bench.model" --input u --output y "$T/val.csv" | grep '^validation' > "$T/b"
check pcfit_predict_validation_column_names cmp -s "$T/a" "$T/b"
# --opt=value is --opt value
$PCFIT --model=arx --input-delay=0 --in-delays=3 --fb-delays=3 --estimation="$T/est1000.csv" \
    --validation="$T/val.csv" > "$T/b3.txt"
grep -v '^#' "$T/b2.txt" > "$T/a"; grep -v '^#' "$T/b3.txt" > "$T/b"
check pcfit_equals_form_same_rows cmp -s "$T/a" "$T/b"
# semicolons are a delimiter of their own
tr ',' ';' < "$T/est1000.csv" > "$T/semi.csv"
$PCFIT --model arx --input-delay 0 --in-delays 3 --fb-delays 3 --estimation "$T/semi.csv" \
    --validation "$T/val.csv" | grep -v '^#' > "$T/b"
check pcfit_semicolon_file_same_rows cmp -s "$T/a" "$T/b"

# ---- dead time: y(t) = 0.5 y(t-1) + u(t-3) exactly ----
awk 'BEGIN { print "u,y"; s = 7; y1 = 0; for (t = 0; t < 400; t++) { s = (16807 * s) % 2147483647
    u[t] = s / 2147483647 - 0.5; y = 0.5 * y1 + (t >= 3 ? u[t - 3] : 0); printf "%.17g,%.17g\n", u[t], y; y1 = y } }' \
    > "$T/dead.csv"
$PCFIT --model arx --input-delay 3 --in-delays 0 --fb-delays 1 --estimation "$T/dead.csv" -m "$T/dead.model" > "$T/d3.txt"
$PCFIT --model arx --input-delay 2 --in-delays 0 --fb-delays 1 --estimation "$T/dead.csv" > "$T/d2.txt"
d3=$(row estimation_onestep_nrmse "$T/d3.txt"); d2=$(row estimation_onestep_nrmse "$T/d2.txt")
# the exact system is in the model class with NK = 3 (rounding only), not with NK = 2
check "pcfit_dead_time_3_fits_exactly nrmse=$d3 bound=1e-12" lt "$d3" 1e-12
check "pcfit_dead_time_2_cannot nrmse=$d2 bound=0.05" lt 0.05 "$d2"
check pcfit_dead_time_saved grep -q '^input_delays 3 3$' "$T/dead.model"
$PCFIT predict -m "$T/dead.model" "$T/dead.csv" | grep '^validation_onestep_nrmse' > "$T/a"
check "pcfit_dead_time_predicted $(cat "$T/a")" awk -F'\t' '{ exit !($2 < 1e-12) }' "$T/a"
# the measured-data defaults: u(t-1), u(t-2), y(t-1), y(t-2), 10 hidden nodes
$PCFIT --model narx --epochs 2 --estimation "$T/est1000.csv" -m "$T/def.model" > /dev/null
check pcfit_measured_defaults_narxnet [ "$(sed -n 's/^input_delays //p; s/^feedback_delays //p; s/^hidden //p' \
    "$T/def.model" | tr '\n' ' ')" = "1 2 2 10 " ]

# ---- --starts: the start is chosen on estimation data only ----
# A configuration whose validation-best start (5) is not its estimation-best
# (2): a pcfit that looked at the validation records would pick another.
S="--model bp --hidden 5 --in-delays 4 --epochs 20"
$PCFIT $S --starts 5 $E > "$T/st.txt"
chosen=$(row starts_chosen "$T/st.txt")
best_est= best_val= be= bv=
for k in 1 2 3 4 5; do
    $PCFIT $S --seed $k $E > "$T/st$k.txt"
    ek=$(row estimation_freerun_nrmse "$T/st$k.txt"); vk=$(row validation_freerun_rmse "$T/st$k.txt")
    [ "$(row start${k}_estimation_freerun_nrmse "$T/st.txt")" = "$ek" ] || echo "start $k: $ek" >> "$T/st.diff"
    { [ -z "$be" ] || lt "$ek" "$be"; } && be=$ek best_est=$k
    { [ -z "$bv" ] || lt "$vk" "$bv"; } && bv=$vk best_val=$k
done
check "pcfit_starts_rows_are_each_seeds_estimation_error $(cat "$T/st.diff" 2>/dev/null)" [ ! -e "$T/st.diff" ]
check "pcfit_starts_choose_estimation_best chosen=$chosen estimation_best=$best_est" [ "$chosen" = "$best_est" ]
check "pcfit_starts_test_case_differs_on_validation validation_best=$best_val chosen=$chosen" [ "$best_val" != "$chosen" ]
grep '^validation' "$T/st.txt" > "$T/a"; grep '^validation' "$T/st$chosen.txt" > "$T/b"
check pcfit_starts_result_is_the_chosen_seeds_run cmp -s "$T/a" "$T/b"
check pcfit_starts_say_estimation_only grep -q '^# 5 starts, seeds 1..5 .*never on validation data; start 2 kept' "$T/st.txt"
if command -v script > /dev/null 2>&1; then
    PC_PROGRESS_DELAY=0 script -qec "$PCFIT --model narx $C --epochs 300 --starts 2 --freerun-epochs 200 $E -o /dev/null" /dev/null > "$T/tty2.txt" 2>&1
    check pcfit_progress_shows_each_start grep -q 'start 2/2: ' "$T/tty2.txt"
fi

# ---- free-run early stopping on a slowly varying record ----
# (bench/freerun_stopping.sh has the measurements behind the default)
awk -v seed=1 -v n=2000 -v hold=100 -f tests/sysid-system.awk > "$T/slow.csv"
$PCFIT --model narx --freerun-epochs 1000 --estimation "$T/slow.csv" > "$T/sl.txt"
$PCFIT --model narx --freerun-epochs 1000 --freerun-patience 6 --estimation "$T/slow.csv" > "$T/sl6.txt"
e50=$(row freerun_training_epochs "$T/sl.txt"); e6=$(row freerun_training_epochs "$T/sl6.txt")
check "pcfit_freerun_default_patience_not_in_first_50 epochs=$e50 patience6_epochs=$e6" \
    awk -v a="$e50" -v b="$e6" 'BEGIN { exit !(a >= 50 && b < 50) }'
check pcfit_freerun_patience_reported grep -q 'patience 50)' "$T/sl.txt"

# ---- polynomial NARX: FROLS on a system with known terms ----
awk -v seed=1 -v n=2000 -f tests/billings-system.awk > "$T/be.csv"
awk -v seed=2 -v n=1000 -f tests/billings-system.awk > "$T/bv.csv"
PE="--estimation $T/be.csv --validation $T/bv.csv"
# the measured-data defaults give u(k-1), u(k-2), y(k-1), y(k-2): 15 candidates at degree 2
$PCFIT --model poly --in-delays 1 $PE -m "$T/poly.model" -o "$T/poly.tsv" > "$T/p2.txt" 2> "$T/p2.err"
terms=$(awk -F'\t' '/^# [0-9]+\t/ && $5 !~ /not in/ { print $2 }' "$T/p2.txt" | sort | tr '\n' ' ')
check "pcfit_poly_frols_recovers_terms got='$terms'" [ "$terms" = "u(k-1) u(k-2) y(k-1) y(k-2)^2 " ]
coef() { awk -F'\t' -v t="$1" '/^# [0-9]+\t/ && $2 == t { print $5 }' "$T/p2.txt"; }
near() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit !(d < 0.015 && d > -0.015) }'; }
# 5 standard errors of least squares at sigma 0.02 and 2000 samples, rounded up
for tv in "y(k-1) -0.605" "y(k-2)^2 -0.163" "u(k-1) 0.588" "u(k-2) -0.240"; do
    set -- $tv
    check "pcfit_poly_coefficient $1 got=$(coef "$1") want=$2 tol=0.015" near "$(coef "$1")" "$2"
done
check "pcfit_poly_rows $(cat "$T/p2.err")" [ "$(row poly_terms "$T/p2.txt") $(row poly_candidates "$T/p2.txt")" = "4 15" ]
check pcfit_poly_model_saved_with_terms grep -q '^kind poly$' "$T/poly.model"
grep '^validation' "$T/p2.txt" > "$T/a"
$PCFIT predict -m "$T/poly.model" "$T/bv.csv" | grep '^validation' > "$T/b"
check "pcfit_poly_predict_rows_identical rows=$(wc -l < "$T/a")" cmp -s "$T/a" "$T/b"
# free run near the noise floor (sigma 0.02)
vf=$(row validation_freerun_rmse "$T/p2.txt")
check "pcfit_poly_freerun_near_noise rmse=$vf bound=0.03" lt "$vf" 0.03
# the residual tests flag the model that misses y(k-2)^2 (degree 1), not the full one
$PCFIT --model poly --degree 1 --in-delays 1 $PE > "$T/p1.txt"
m1=$(row validation_resid_u2e_max "$T/p1.txt"); b1=$(row validation_resid_u2e_band "$T/p1.txt")
m2=$(row validation_resid_u2e_max "$T/p2.txt")
check "pcfit_resid_flags_missed_term u2e_max=$m1 band=$b1" awk -v m="$m1" -v b="$b1" 'BEGIN { exit !(m > 3 * b) }'
check "pcfit_resid_u2e_in_band_0_when_missed" [ "$(row validation_resid_u2e_in_band "$T/p1.txt")" = 0 ]
check "pcfit_resid_full_model_near_band u2e_max=$m2 band=$b1" awk -v m="$m2" -v b="$b1" 'BEGIN { exit !(m < 1.5 * b) }'
# a fixed count of terms; free-run training of a poly model
$PCFIT --model poly --terms 6 --in-delays 1 $PE | grep -q '^poly_terms	6$'
check pcfit_poly_fixed_terms [ $? -eq 0 ]
$PCFIT --model poly --in-delays 1 --freerun-epochs 20 $PE > "$T/pf.txt"
f0=$(row freerun_training_initial_nrmse "$T/pf.txt"); f1=$(row freerun_training_final_nrmse "$T/pf.txt")
check "pcfit_poly_freerun_training final=$f1 initial=$f0" le "$f1" "$f0"
# scaled, FROLS needs more terms for the same model (the reason for --scale none)
$PCFIT --model poly --scale estimation --in-delays 1 $PE > "$T/ps.txt"
check "pcfit_poly_scaled_needs_more_terms n=$(row poly_terms "$T/ps.txt")" lt 4 "$(row poly_terms "$T/ps.txt")"

# ---- --plot: MATLAB's compare and the residual tests, a PDF by gnuplot ----
if command -v gnuplot > /dev/null 2>&1; then
    mkdir "$T/scratch"
    TMPDIR="$T/scratch" $PCFIT --model poly --in-delays 1 $PE --plot "$T/fit.pdf" > /dev/null 2> "$T/plot.err"
    check "pcfit_plot_writes_a_pdf $(cat "$T/plot.err")" sh -c "head -c 5 '$T/fit.pdf' | grep -q '^%PDF-'"
    $PCFIT predict -m "$T/model.txt" --plot "$T/pred.pdf" "$T/val.csv" "$T/val-u.csv" > /dev/null 2> "$T/plot.err"
    check "pcfit_predict_plot_writes_a_pdf $(cat "$T/plot.err")" sh -c "head -c 5 '$T/pred.pdf' | grep -q '^%PDF-'"
    check pcfit_plot_leaves_no_scratch [ -z "$(ls -A "$T/scratch")" ]
fi

# ---- pcfit search ----
# poly on Billings' system: the ranking and the choice come from the
# estimation records alone (the same with another validation record, or none)
$PCFIT search --model poly $PE -m "$T/search.model" > "$T/s1.txt" 2> "$T/s1.err"
$PCFIT search --model poly --estimation "$T/be.csv" --validation "$T/val.csv" --validation-input u \
    --validation-output y > "$T/s2.txt"
$PCFIT search --model poly --estimation "$T/be.csv" > "$T/s3.txt"
grep -E '^(# [0-9]+	[0-9]|search_)' "$T/s1.txt" > "$T/a"
grep -E '^(# [0-9]+	[0-9]|search_)' "$T/s2.txt" > "$T/b"; grep -E '^(# [0-9]+	[0-9]|search_)' "$T/s3.txt" > "$T/c"
check "pcfit_search_ignores_validation_records configurations=$(row search_configurations "$T/s1.txt") $(cat "$T/s1.err")" \
    sh -c "cmp -s '$T/a' '$T/b' && cmp -s '$T/a' '$T/c'"
check "pcfit_search_poly_degree_2 got=$(row search_chosen_degree "$T/s1.txt")" [ "$(row search_chosen_degree "$T/s1.txt")" = 2 ]
check "pcfit_search_ranking_sorted" awk -F'\t' '/^# [0-9]+\t[0-9]/ { if (NR > 1 && $7 + 0 < prev) bad = 1; prev = $7 + 0 } END { exit bad }' "$T/s1.txt"
# the winner is refitted on all the estimation data: the same as pcfit with its settings
nk=$(row search_chosen_input_delay "$T/s1.txt"); rr=$(row search_chosen_in_delays "$T/s1.txt")
qq=$(row search_chosen_fb_delays "$T/s1.txt"); ft=$(sed -n 's/.*every one on targets \([0-9]*\)\.\. .*/\1/p' "$T/s1.txt")
$PCFIT --model poly --degree 2 --input-delay "$nk" --in-delays "$rr" --fb-delays "$qq" --first-target "$ft" $PE \
    | grep '^validation' > "$T/a"
grep '^validation' "$T/s1.txt" > "$T/b"
check "pcfit_search_winner_refitted nk=$nk R=$rr Q=$qq first=$ft" cmp -s "$T/a" "$T/b"
$PCFIT predict -m "$T/search.model" "$T/bv.csv" | grep '^validation' > "$T/c"
check pcfit_search_model_saved cmp -s "$T/b" "$T/c"
# arx finds the dead time of y(t) = 0.5 y(t-1) + u(t-3) + noise
awk -F, 'NR == 1 { print; next } { s = (16807 * (s ? s : 99)) % 2147483647; printf "%s,%.17g\n", $1, $2 + 0.01 * (s / 2147483647 - 0.5) }' \
    "$T/dead.csv" > "$T/deadn.csv"
$PCFIT search --model arx --grid-input-delay 0,1,2,3,4 --grid-in-delays 0 --grid-fb-delays 1 --criterion bic \
    --estimation "$T/deadn.csv" > "$T/s4.txt"
check "pcfit_search_finds_dead_time got=$(row search_chosen_input_delay "$T/s4.txt")" [ "$(row search_chosen_input_delay "$T/s4.txt")" = 3 ]
check pcfit_search_says_criterion grep -q 'scored by BIC of the one-step residuals' "$T/s4.txt"

# ---- bad input: exit status, one line, no output file ----
bad() {
    name=$1 pat=$2; shift 2
    rm -f "$T/o.tsv" "$T/o.tsv".tmp* "$T/o.model" "$T/o.model".tmp*
    "$PCFIT" "$@" > /dev/null 2> "$T/err"; rc=$?
    if [ $rc -ne 0 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q -- "$pat" "$T/err" &&
        [ ! -e "$T/o.tsv" ] && ! has_tmp "$T/o.tsv" && [ ! -e "$T/o.model" ] && ! has_tmp "$T/o.model"; then
        pass "pcfit_bad_$name msg=$(cat "$T/err")"
    else
        fail "pcfit_bad_$name rc=$rc msg=$(cat "$T/err")"
    fi
}
O="-o $T/o.tsv -m $T/o.model"
{ head -5 "$T/est.csv"; echo '4,,0.5'; tail -n +6 "$T/est.csv"; } > "$T/missing.csv"
bad missing_value "missing.csv: line 6, column 2: empty field (missing value)" $C $O --estimation "$T/missing.csv"
{ head -5 "$T/est.csv"; echo '4,0.1,nan'; tail -n +6 "$T/est.csv"; } > "$T/nan.csv"
bad nan_value "nan.csv: line 6, column 3: 'nan' is not a number" $C $O --estimation "$T/nan.csv"
awk -F, 'NR == 1 { print; next } { print $1 "," $2 ",1.5" }' "$T/est.csv" > "$T/cy.csv"
bad constant_output "column 'y' (output) is constant (1.5) over the estimation data (.*cy.csv)" $C $O \
    --estimation "$T/cy.csv" --validation "$T/val.csv"
bad constant_input "column 'u' (input) is constant (0.25)" $C $O --estimation "$T/cu.csv"
head -9 "$T/est.csv" > "$T/short.csv"
bad short_record "short.csv: 8 samples: the delay lines' warm-up leaves fewer than 2 targets" $C $O \
    --estimation "$T/est.csv" --validation "$T/short.csv"
head -1 "$T/est.csv" > "$T/header.csv"
bad header_only "header.csv: no data rows" $C $O --estimation "$T/header.csv"
bad missing_column "no column named 'force' (columns: t, u, y)" --input u --output force $O --estimation "$T/est.csv"
bad stdin_twice "standard input ('-') can be read only once" $C $O --estimation - --validation -
bad record_and_estimation "either RECORD" $C $O --estimation "$T/est.csv" "$T/val.csv"
bad validation_alone "needs at least one --estimation" $C $O --validation "$T/val.csv"
bad freerun_bp "--freerun-epochs applies to narx and arx" --model bp $C --freerun-epochs 5 $O $E
bad spectral_narx "--init spectral applies to elman only" $C --init spectral:0.9 $O $E
bad jacobian_narx "--jacobian applies to elman only" $C --jacobian exact $O $E
bad jacobian_contradiction "contradict" --model elman-exact --jacobian static $O $E
bad horizon_elman "--horizon applies to narx and arx" --model elman --input u --output y --horizon 3 $O $E
bad scale_value "--scale: 'all' is not estimation or whole-record" $C --scale all $O $E
bad init_value "--init: 'tanh' is not nw" $C --init tanh $O $E
bad oscillator_period "PERIOD must exceed 2" --model elman --input u --output y --init oscillator:1.5 $O $E
# model files
cut -d, -f1,3 "$T/val.csv" > "$T/val-y.csv"
head -n -3 "$T/model.txt" > "$T/trunc.model"
bad model_truncated "trunc.model: truncated or edited" predict -m "$T/trunc.model" -o "$T/o.tsv" "$T/val.csv"
awk '/^parameters /{p=NR} p && NR == p + 3 { $0 = $0 "1" } { print }' "$T/model.txt" > "$T/edit.model"
bad model_edited "edit.model: checksum mismatch" predict -m "$T/edit.model" -o "$T/o.tsv" "$T/val.csv"
# a deliberate edit with its checksum recomputed reaches the field checks
rechk() {
    f=$T/$2
    sed "$1" "$T/model.txt" | head -n -1 > "$f"
    echo "checksum $(cksum < "$f")" >> "$f"
}
rechk 's/^kind narx$/kind svm/' kind.model
bad model_wrong_kind "kind.model: line [0-9]*: unknown model kind 'svm'" predict -m "$T/kind.model" -o "$T/o.tsv" "$T/val.csv"
rechk 's/^pcmodel 1$/pcmodel 2/' version.model
bad model_wrong_version "version.model: line [0-9]*: model format version 2; this program reads version 1" \
    predict -m "$T/version.model" -o "$T/o.tsv" "$T/val.csv"
rechk 's/^kind narx$/kind arx/' arx.model
bad model_kind_shape "arx.model: line [0-9]*: taps 0..10, feedback 10 and 10 hidden nodes do not fit a model of kind arx" \
    predict -m "$T/arx.model" -o "$T/o.tsv" "$T/val.csv"
bad model_not_a_model "val.csv: line 1: not a pcfit model file" predict -m "$T/val.csv" -o "$T/o.tsv" "$T/val.csv"
bad model_missing "none.model: cannot open" predict -m "$T/none.model" -o "$T/o.tsv" "$T/val.csv"
tail -n +2 "$T/val.csv" | tr ',' ' ' > "$T/header-less.txt"
bad predict_column "no column named 'u': the columns are unnamed" predict -m "$T/model.txt" -o "$T/o.tsv" "$T/header-less.txt"
bad predict_short "short.csv: 8 samples: the model's first target is sample 11" predict -m "$T/model.txt" -o "$T/o.tsv" "$T/short.csv"
bad predict_training_option "--freerun-epochs is a training option" predict -m "$T/model.txt" --freerun-epochs 3 "$T/val.csv"
bad predict_no_model "predict needs -m MODEL" predict "$T/val.csv"
bad initial_count "--initial: give the model's 10 outputs before its first target" predict -m "$T/model.txt" \
    --initial 1,2 -o "$T/o.tsv" "$T/val-u.csv"
bad initial_with_outputs "--initial: every record has the output column 'y'" predict -m "$T/model.txt" \
    --initial "$init" -o "$T/o.tsv" "$T/val.csv"
bad initial_not_number "--initial: 'x' is not a number" predict -m "$T/model.txt" --initial x -o "$T/o.tsv" "$T/val-u.csv"
bad initial_in_training "--initial is an option of pcfit predict" --initial 1 $O $E
bad horizon_input_alone "--horizon: a record without the output column 'y'" predict -m "$T/model.txt" \
    --horizon 3 -o "$T/o.tsv" "$T/val-u.csv"
bad input_alone_no_input "no column named 'u' (columns: t, y)" predict -m "$T/model.txt" -o "$T/o.tsv" "$T/val-y.csv"
# -o and -m are created before the fit: a bad path is named, not the fit's
# problem (here the constant output it would meet next)
bad outputs_before_fit "/nonexistent-dir/o.model: cannot open for writing" -m /nonexistent-dir/o.model \
    -o "$T/o.tsv" --estimation "$T/cy.csv"
bad same_column "est.csv: the input ('u') and the output ('u') are the same column (column 2, 'u')" \
    --input u --output u $O --estimation "$T/est.csv"
bad same_column_by_number "the input ('2') and the output ('u') are the same column" \
    --input 2 --output u $O --estimation "$T/est.csv"
sed 's/,/;/; s/\./,/g' "$T/semi.csv" > "$T/euro.csv"
bad decimal_comma "a decimal comma?" --model arx $O --estimation "$T/euro.csv"
{ echo "t u y"; tail -n +2 "$T/semi.csv"; } > "$T/mixed.txt"
bad delimiter_hint "the line holds ';', but the file is read as blank-separated" --model arx $O --estimation "$T/mixed.txt"
bad column_not_found_benchmark "no column named 'uest' (columns: uEst, yEst, uVal, yVal, Ts, (unnamed))" \
    --input uest --output yEst $O --estimation "$T/bench.csv"
bad validation_columns_record_mode "RECORD mode has none" --validation-input u $O "$T/est.csv"
bad equals_no_value "--zero-input takes no value" --zero-input=1 $O --estimation "$T/est.csv"
bad equals_empty "--input= needs a value" --input= $O --estimation "$T/est.csv"
bad input_delay_elman "--input-delay does not apply to elman" --model elman --input-delay 2 $O --estimation "$T/est.csv"
bad input_delay_range "--input-delay: must be between 0 and 10000" --input-delay 10001 $O --estimation "$T/est.csv"
bad poly_degree "--degree: must be between 1 and 3" --model poly --degree 4 $O $PE
bad poly_option_narx "--degree, --terms and --max-terms apply to poly only" --degree 2 $O $PE
bad poly_terms_value "--terms: 'abc' is not a non-negative integer" --model poly --terms abc $O $PE
bad scale_none_narx "--scale none applies to arx and poly" --scale none $O $PE
bad poly_too_few_rows "6 targets are too few for 15 FROLS steps" --model poly $O --estimation "$T/short.csv"
bad poly_init "--init: poly is fitted by least squares" --model poly --init nw $O $PE
bad starts_arx "--starts: arx is fitted by least squares" --model arx --starts 3 $O $PE
bad starts_zero "--starts: must be between 1 and 10000" --starts 0 $O $PE
bad patience_without_es "--freerun-patience needs --freerun-epochs N with --freerun-early-stopping on" \
    --freerun-epochs 5 --freerun-early-stopping off --freerun-patience 3 $O $PE
bad patience_zero "--freerun-patience: must be between 1" --freerun-epochs 5 --freerun-patience 0 $O $PE
bad grid_outside_search "the --grid-... options and --criterion are pcfit search's" --grid-hidden 5 $O $PE
bad search_fixed_delays "pcfit search chooses the delays" search --in-delays 3 $O $PE
bad grid_malformed "--grid-in-delays: '1,,2' is not a comma-separated list" search --grid-in-delays 1,,2 $O $PE
bad grid_twice "--grid-fb-delays: 2 is given twice" search --grid-fb-delays 2,3,2 $O $PE
bad grid_value "--grid-hidden: must be between 1 and 10000, got 0" search --grid-hidden 0,5 $O $PE
bad criterion_value "--criterion: 'mdl' is not tail, aic, bic or fpe" search --criterion mdl $O $PE
bad search_first_target "--first-target has no use" search --first-target 9 $O $PE
# without gnuplot on PATH the run stops before the fit, with no output
rm -f "$T/no.pdf"
PATH=/nonexistent-dir "$PCFIT" --model poly $PE -o "$T/o.tsv" --plot "$T/no.pdf" > /dev/null 2> "$T/err"; rc=$?
check "pcfit_bad_plot_without_gnuplot msg=$(cat "$T/err")" sh -c "[ $rc -eq 2 ] && grep -q -- '--plot needs gnuplot' '$T/err' && [ ! -e '$T/no.pdf' ] && [ ! -e '$T/o.tsv' ]"
