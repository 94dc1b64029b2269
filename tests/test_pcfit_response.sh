#!/bin/sh
# test_pcfit_response.sh -- pcfit's response estimators (--model fir, fir-ls,
# oe, auto) as a user meets them: on a CSV with a header row from a known
# system (a lag-0 gain and a damped lobe, or a low-order rational system, plus
# a periodic part and noise, written by awk here) the response comes back
# within stated tolerances, the output file has its form, the criterion picks
# the output-error model on the low-order system; on a pcsim record the
# periodic part comes from its header and the numbers are the experiment's;
# every bad input gets one line, a non-zero exit and no output file.
set -u
export OPENBLAS_NUM_THREADS=1
PCFIT=${PCFIT:-${B:-build}/bin/pcfit}
PCSIM=${PCSIM:-${B:-build}/bin/pcsim}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; }
row() { sed -n "s/^$1	//p" "$2"; }
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 <= b + 0) }'; }

# system MODEL SEED N SIGMA: t,u,y with u uniform +-1, y = response + 3 cos(2 pi 1.25 t)
# + 1 sin(2 pi 2.5 t) + sigma N(0,1) at 100 Hz (t in s).  MODEL lobe: h0 = 2, then
# -0.2 0.9^k sin(0.3 k), k = 1..59; MODEL oe: B/F = (1 - 0.5 q^-1) / (1 - 1.5 q^-1 + 0.7 q^-2).
system() {
    awk -v model="$1" -v seed="$2" -v n="$3" -v sigma="$4" 'BEGIN {
        srand(seed); pi = 3.141592653589793
        if (model == "lobe") { h[0] = 2; for (k = 1; k < 60; k++) h[k] = -0.2 * 0.9 ^ k * sin(0.3 * k); nh = 60 }
        print "t,u,y"
        for (t = 0; t < n; t++) {
            u[t] = 2 * rand() - 1
            if (model == "lobe") { v = 0; for (k = 0; k < nh && k <= t; k++) v += h[k] * u[t - k] }
            else { v = u[t] - 0.5 * (t > 0 ? u[t - 1] : 0) + 1.5 * (t > 0 ? x1 : 0) - 0.7 * (t > 1 ? x2 : 0); x2 = x1; x1 = v }
            do { a = 2 * rand() - 1; b = 2 * rand() - 1; r = a * a + b * b } while (r >= 1 || r == 0)
            g = a * sqrt(-2 * log(r) / r)
            y = v + 3 * cos(2 * pi * 1.25 * t / 100) + sin(2 * pi * 2.5 * t / 100) + sigma * g
            printf "%.2f,%.10g,%.10g\n", t / 100, u[t], y
        }
    }'
}
system lobe 1 4000 0.5 > "$T/lobe.csv"
system lobe 2 2000 0.5 > "$T/lobe-val.csv"
system oe 3 4000 0.01 > "$T/oe.csv"
C="--input u --output y --rate 100 --periodic f:1.25 --periodic-max-hz 5"

# ---- recovery on the lag-0 gain with a lobe ----
$PCFIT --model fir $C --lags 80 --estimation "$T/lobe.csv" --validation "$T/lobe-val.csv" -o "$T/fir.tsv" > "$T/fir.txt" 2> "$T/fir.err"
err=$(awk -F'\t' '!/^#/ { k = NR; n++ } !/^#/ { lag = int($1 * 100 + 0.5); h0 = (lag == 0 ? 2 : -0.2 * 0.9 ^ lag * sin(0.3 * lag)); if (lag >= 60) h0 = 0; d += ($2 - h0) ^ 2; s += h0 ^ 2 } END { printf "%.4f", sqrt(d / s) }' "$T/fir.tsv")
# 0.05: noise sd 0.5 against a response of rms ~1.2 over 3920 targets (the least
# squares on 80 lags errs by ~0.1, checked below)
if le "$err" 0.05; then pass "pcfit_fir_recovers_response got=$err tol=0.05"; else fail "pcfit_fir_recovers_response got=$err tol=0.05 $(cat "$T/fir.err")"; fi
rows=$(grep -vc '^#' "$T/fir.tsv")
hdr=$(grep -c '^# lag_s	h	lower	upper$' "$T/fir.tsv")
bands=$(awk -F'\t' '!/^#/ && !($3 <= $2 && $2 <= $4) { bad++ } END { print bad + 0 }' "$T/fir.tsv")
if [ "$rows" -eq 80 ] && [ "$hdr" -eq 1 ] && [ "$bands" -eq 0 ]; then pass "pcfit_response_file_form rows=$rows"; else fail "pcfit_response_file_form rows=$rows header=$hdr band_violations=$bands"; fi
# the periodic part (3^2/2 + 1/2 = 5 of a total ~5 + 1.5 + 0.25) is removed
ps=$(row periodic_share "$T/fir.txt")
if awk -v a="$ps" 'BEGIN { exit !(a > 0.6 && a < 0.8) }'; then pass "pcfit_periodic_share got=$ps"; else fail "pcfit_periodic_share got=$ps want=0.6..0.8"; fi
ve=$(row validation_explained "$T/fir.txt")
if awk -v a="$ve" 'BEGIN { exit !(a > 0.8) }'; then pass "pcfit_validation_explained got=$ve"; else fail "pcfit_validation_explained got=$ve want>0.8"; fi
$PCFIT --model fir-ls $C --lags 80 "$T/lobe.csv" -o "$T/ls.tsv" > "$T/ls.txt"
errls=$(awk -F'\t' '!/^#/ { lag = int($1 * 100 + 0.5); h0 = (lag == 0 ? 2 : -0.2 * 0.9 ^ lag * sin(0.3 * lag)); if (lag >= 60) h0 = 0; d += ($2 - h0) ^ 2; s += h0 ^ 2 } END { printf "%.4f", sqrt(d / s) }' "$T/ls.tsv")
if le "$err" "$errls"; then pass "pcfit_fir_beats_fir_ls fir=$err ls=$errls"; else fail "pcfit_fir_beats_fir_ls fir=$err ls=$errls"; fi
lsrows=$(grep -vc '^#' "$T/ls.tsv")
if [ "$lsrows" -eq 80 ]; then pass "pcfit_fir_ls_uses_lags rows=$lsrows"; else fail "pcfit_fir_ls_uses_lags rows=$lsrows want=80"; fi
# sequential removal runs and says so
$PCFIT --model fir $C --lags 80 --periodic-removal sequential "$T/lobe.csv" > "$T/seq.txt"
if grep -q 'removed sequentially' "$T/seq.txt" && [ -n "$(row variance_share "$T/seq.txt")" ]; then pass "pcfit_sequential_removal"; else fail "pcfit_sequential_removal"; fi
# zero gain holds on the written response
$PCFIT --model fir $C --lags 80 --zero-gain on "$T/lobe.csv" -o "$T/zg.tsv" > "$T/zg.txt"
zs=$(awk -F'\t' '!/^#/ { s += $2; a += ($2 < 0 ? -$2 : $2) } END { printf "%.3g", (s < 0 ? -s : s) / a }' "$T/zg.tsv")
if le "$zs" 1e-9; then pass "pcfit_zero_gain_sum got=$zs tol=1e-9 (10 printed digits)"; else fail "pcfit_zero_gain_sum got=$zs"; fi

# ---- the criterion on a low-order system with little noise ----
$PCFIT --model auto $C --lags 60 "$T/oe.csv" -o "$T/auto.tsv" > "$T/auto.txt"
ch=$(row criterion_choice "$T/auto.txt"); nb=$(row oe_nb "$T/auto.txt"); nf=$(row oe_nf "$T/auto.txt")
if [ "$ch" = oe ] && [ "$nb" = 2 ] && [ "$nf" = 2 ]; then pass "pcfit_auto_picks_oe got=$ch ($nb,$nf)"; else fail "pcfit_auto_picks_oe got=$ch ($nb,$nf) want=oe (2,2)"; fi
est=$(row estimate "$T/auto.txt")
if [ "$est" = "$ch" ]; then pass "pcfit_auto_writes_the_choice"; else fail "pcfit_auto_writes_the_choice estimate=$est choice=$ch"; fi

# ---- a pcsim record: the periodic part from its header, the experiment's numbers ----
R=results/records/seed-1.tsv
X=results/response-estimation/runs-paper-20a.tsv
if [ -f "$R" ] && [ -f "$X" ]; then
    $PCFIT --model fir --first-target 201 --zero-gain on "$R" > "$T/p.txt"
    got=$(row share_tc "$T/p.txt")
    want=$(awk -F'\t' '$1 == "paper" && $3 == 0.05 && $4 == 0.5 && $5 == 1 && $6 == "tc" { print $10 }' "$X")
    # 1e-5: the record file holds 10 significant digits, the experiment the
    # unrounded values
    if [ -n "$got" ] && [ -n "$want" ] && awk -v a="$got" -v b="$want" 'BEGIN { d = a - b; exit !((d < 0 ? -d : d) <= 1e-5 * b) }'; then
        pass "pcfit_pcsim_record_equals_experiment got=$got want=$want rtol=1e-5"
    else
        fail "pcfit_pcsim_record_equals_experiment got=$got want=$want"
    fi
    if grep -q 'periodic part: pcsim (34 harmonics up to 20 Hz' "$T/p.txt" && [ "$(row periodic_regressors "$T/p.txt")" = 69 ]; then
        pass "pcfit_pcsim_header_harmonics"
    else
        fail "pcfit_pcsim_header_harmonics $(head -1 "$T/p.txt")"
    fi
else
    fail "pcfit_response_needs_results (make check builds $R and $X)"
fi

# ---- the warm-up rule: a record of the second configuration, which starts from
# rest with a lightly damped mode; pcfit --first-target auto starts where the
# experiment's rule does ----
XO=results/response-estimation/runs-other-20.tsv
if [ -f "$XO" ]; then
    $PCSIM --duration 20 --seed 1 --irregularity-amplitude 0.5 --noise 0 --params experiments/response-estimation/other.par -o "$T/other.tsv"
    $PCFIT --model auto --zero-gain on --first-target auto "$T/other.tsv" > "$T/wa.txt"
    got=$(row first_target "$T/wa.txt")
    want=$(awk -F'\t' '$1 == "other" && $2 == 20 && $3 == 0 && $4 == 0.5 && $5 == 1 && $6 == "choice" { printf "%d", $19 * 100 + 1.5 }' "$XO")
    if [ -n "$got" ] && [ "$got" = "$want" ] && [ "$got" -gt 201 ]; then pass "pcfit_first_target_auto_equals_experiment got=$got want=$want"
    else fail "pcfit_first_target_auto_equals_experiment got=$got want=$want (above 201)"; fi
    $PCFIT --model auto --zero-gain on "$T/other.tsv" > "$T/w0.txt"
    if [ "$(row first_target "$T/w0.txt")" = 200 ]; then pass "pcfit_first_target_default_lags"; else fail "pcfit_first_target_default_lags got=$(row first_target "$T/w0.txt")"; fi
else
    fail "pcfit_warmup_needs_results (make check builds $XO)"
fi

# ---- bad input: one line, non-zero exit, no output ----
bad() {
    name=$1 pat=$2; shift 2
    rm -f "$T/o.tsv"
    "$PCFIT" "$@" -o "$T/o.tsv" > /dev/null 2> "$T/err"; rc=$?
    if [ $rc -ne 0 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q -- "$pat" "$T/err" && [ ! -e "$T/o.tsv" ] && [ ! -e "$T/o.tsv.tmp" ]; then
        pass "pcfit_response_bad_$name msg=$(cat "$T/err")"
    else
        fail "pcfit_response_bad_$name rc=$rc msg=$(cat "$T/err")"
    fi
}
printf 't,u,y\n0,1,2\n0.01,2,3\n0.02,1,5\n' > "$T/short.csv"
printf 't,u,y\n0,1,2\n0.01,2,nan\n' > "$T/nan.csv"
bad unknown_option "unknown option '--hidden'" --model fir $C --hidden 3 "$T/lobe.csv"
bad zero_lags "between 1 and" --model fir $C --lags 0 "$T/lobe.csv"
bad lags_beyond_samples "samples: 50 lags" --model fir $C --lags 50 "$T/short.csv"
bad nan_data "is not a number" --model fir $C "$T/nan.csv"
bad missing_file "cannot open" --model fir $C "$T/none.csv"
bad periodic_spec "is not none, pcsim" --model fir --input u --output y --periodic weekly "$T/lobe.csv"
bad periodic_negative "must be positive" --model fir --input u --output y --rate 100 --periodic f:-1 "$T/lobe.csv"
bad periodic_needs_header "needs the record's '# param v'" --model fir --input u --output y --periodic pcsim "$T/lobe.csv"
bad periodic_needs_rate "need the sampling rate" --model fir --input u --output y --periodic f:1.25 "$T/lobe.csv"
bad level "strictly between 0 and 1" --model fir $C --level 1.5 "$T/lobe.csv"
bad oe_order "between 0 and" --model oe $C --oe-max-order 20 "$T/lobe.csv"
bad oe_without_order "needs --oe-max-order" --model oe $C --oe-max-order 0 "$T/lobe.csv"
bad first_target "need at least sample" --model fir $C --lags 80 --first-target 10 "$T/lobe.csv"
bad first_target_word "first-target" --model fir $C --first-target soon "$T/lobe.csv"
bad ls_lags "exceeds --lags" --model fir $C --lags 20 --ls-lags 30 "$T/lobe.csv"
bad fir_ls_lags "fir-ls fits --lags" --model fir-ls $C --lags 20 --ls-lags 10 "$T/lobe.csv"
bad zero_gain_value "is not on or off" --model fir $C --zero-gain yes "$T/lobe.csv"
bad kernel "is not tc, free0 or auto" --model fir $C --kernel dc "$T/lobe.csv"
bad removal "is not joint or sequential" --model fir $C --periodic-removal both "$T/lobe.csv"
bad no_record "no RECORD" --model fir $C
bad both_modes "not both" --model fir $C "$T/lobe.csv" --estimation "$T/lobe.csv"
bad collinear "collinear" --model fir --input u --output y --rate 100 --periodic f:1.25,1.2500001 "$T/lobe.csv"
