#!/bin/sh
# test_pcfit.sh -- pcfit, the user-facing fitting tool, runs the same code as the
# experiments: on a seed record with the selected settings it reproduces the
# experiments' metrics exactly; and its bad input gets one error line.
set -u
export OPENBLAS_NUM_THREADS=1 # the experiments' setting: bit-identical BLAS sums
PCFIT=${PCFIT:-${B:-build}/bin/pcfit}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
# has_tmp OUT: true if a temporary of OUT (OUT.tmp.XXXXXX) is left.
has_tmp() { for f in "$1".tmp*; do [ -e "$f" ] && return 0; done; return 1; }
C=results/select-hyperparameters-chosen.txt
val() { sed -n "s/^$1 = //p" "$C"; }
metrics() { grep -v '^#' "$1" | head -4; }
s=2
if [ -f "$C" ] && [ -f results/models/narx-r/seed-$s-metrics.tsv ]; then
    ia=$(val narx_init_a)
    init=""; [ "$(awk -v a="$ia" 'BEGIN{print (a > 0)}')" = 1 ] && init="--init-uniform $ia"
    $PCFIT --scale whole-record --model narx --gamma "$(val narx_gamma)" --eta "$(val narx_eta)" $init --seed $s \
        results/records/seed-$s.tsv > "$T/narx.txt"
    metrics "$T/narx.txt" > "$T/a"; metrics results/models/narx-r/seed-$s-metrics.tsv > "$T/b"
    if cmp -s "$T/a" "$T/b"; then echo "PASS pcfit_narx_equals_experiment seed=$s"; else echo "FAIL pcfit_narx_equals_experiment seed=$s"; fi
    $PCFIT --scale whole-record --model arx --seed $s results/records/seed-$s.tsv > "$T/arx.txt"
    metrics "$T/arx.txt" > "$T/a"; metrics results/models/linear-arx/seed-$s-metrics.tsv > "$T/b"
    if cmp -s "$T/a" "$T/b"; then echo "PASS pcfit_arx_equals_experiment seed=$s"; else echo "FAIL pcfit_arx_equals_experiment seed=$s"; fi
    $PCFIT --scale whole-record --model elman --seed $s results/records/seed-$s.tsv > "$T/el.txt"
    metrics "$T/el.txt" > "$T/a"; metrics results/models/elman/static-seed-$s-metrics.tsv > "$T/b"
    if cmp -s "$T/a" "$T/b"; then echo "PASS pcfit_elman_equals_experiment seed=$s"; else echo "FAIL pcfit_elman_equals_experiment seed=$s"; fi
    $PCFIT --scale whole-record --model bp --in-delays "$(val bp_window)" --hidden "$(val bp_hidden)" --first-target 46 --seed $s \
        results/records/seed-$s.tsv > "$T/bp.txt"
    metrics "$T/bp.txt" > "$T/a"; metrics results/models/bp/seed-$s-metrics.tsv > "$T/b"
    if cmp -s "$T/a" "$T/b"; then echo "PASS pcfit_bp_equals_experiment seed=$s"; else echo "FAIL pcfit_bp_equals_experiment seed=$s"; fi
else
    echo "FAIL pcfit_needs_results (make check builds them)"
fi
$PCFIT --model arx -o "$T/out.tsv" results/records/seed-$s.tsv > /dev/null
rows=$(grep -vc '^#' "$T/out.tsv")
if [ "$rows" -eq 1955 ]; then echo "PASS pcfit_outputs_rows got=$rows"; else echo "FAIL pcfit_outputs_rows got=$rows want=1955"; fi
bad() {
    name=$1 pat=$2; shift 2
    rm -f "$T/o.tsv"
    "$PCFIT" "$@" -o "$T/o.tsv" > /dev/null 2> "$T/err"; rc=$?
    if [ $rc -ne 0 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q -- "$pat" "$T/err" && [ ! -e "$T/o.tsv" ] && ! has_tmp "$T/o.tsv"; then
        echo "PASS pcfit_bad_$name msg=$(cat "$T/err")"
    else
        echo "FAIL pcfit_bad_$name rc=$rc msg=$(cat "$T/err")"
    fi
}
R=results/records/seed-$s.tsv
printf '# a\tb\n1\t2\n2\tx\n' > "$T/malformed.tsv"
printf '# u_mm\tfc_noisy_N\n1\t2\n2\t3\n' > "$T/short.tsv"
bad unknown_model "is not narx" --model svm "$R"
bad missing_file "cannot open" "$T/none.tsv"
bad malformed_file "line 3, column 2: 'x' is not a number" "$T/malformed.tsv"
bad missing_column "no column named 'force'" --output force "$R"
bad gamma_range "must lie in \[0, 1\]" --gamma 1.5 "$R"
bad eta_negative "must be positive" --eta -0.1 "$R"
bad non_numeric "'ten' is not a non-negative integer" --hidden ten "$R"
bad zero_hidden "between 1 and" --hidden 0 "$R"
bad train_too_long "cannot be split" --train 2000 "$R"
bad too_few_targets "fewer than 2 training targets" --train 40 "$R"
bad short_record "fewer than 2 training targets" "$T/short.tsv"
bad no_record "no RECORD" --model arx
# ---- the two defects of the measured-records issue ----
# 'pcfit -' reads the record from standard input, once.
$PCFIT --scale whole-record --model arx --seed $s "$R" | grep -v '^#' > "$T/file.txt"
$PCFIT --scale whole-record --model arx --seed $s - < "$R" | grep -v '^#' > "$T/stdin.txt"
if [ -s "$T/stdin.txt" ] && cmp -s "$T/file.txt" "$T/stdin.txt"; then echo "PASS pcfit_stdin_record_equals_file"; else echo "FAIL pcfit_stdin_record_equals_file"; fi
# --model elman --first-target N: every output is scored against its own
# target (sample k of the -o file holds the record's output at sample k), and
# the 1955 targets 46..2000 are all there.
$PCFIT --model elman --epochs 3 --first-target 46 -o "$T/el.tsv" "$R" > "$T/el.txt"
got=$(awk 'FNR == 1 { f++ } f == 1 && !/^#/ { y[++n] = $4 } f == 2 && !/^#/ {
        k++; d = $4 - y[$3]; if (d < 0) d = -d; if (d > 1e-8 * (y[$3] < 0 ? -y[$3] : y[$3])) bad++
        if (k == 1) first = $3 } END { printf "%d %d %d", k, first, bad }' "$R" "$T/el.tsv")
if [ "$got" = "1955 46 0" ] && grep -q '1255 training and 700 testing targets' "$T/el.txt"; then
    echo "PASS pcfit_elman_first_target_aligned got=$got"
else
    echo "FAIL pcfit_elman_first_target_aligned got=$got want='1955 46 0'"
fi
