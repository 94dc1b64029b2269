#!/bin/sh
# test_calibrated_figures.sh -- the companions of Figures 5-11 in the CALIBRATED
# reading are drawn from the same runs as the calibrated column of Table 1:
# for every model and seed, the four Table 1 metrics recomputed here from the
# figure data (results/calibrated/MODEL/seed-N-outputs.tsv) are the run's own
# (its metrics file, which Table 1 reads); their seed means and the canonical
# seed's values are Table 1's calibrated macros to the last printed digit; the
# captions' lines and R (FigEightCal..., FigNineCal...) are the canonical
# run's; the Levenberg-Marquardt curves end at the run's training MSE.  Then
# the figures, the report and the READMEs name both readings, and the new
# pcfit options (--curve, --save-scaled) and calibrate-to-paper figdata are
# checked, with their error paths.
set -u
export OPENBLAS_NUM_THREADS=1
B=${B:-build}
PCFIT=${PCFIT:-$B/bin/pcfit}
CAL=$B/exp/calibrate-to-paper
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
TAB=results/table1-model-comparison.tsv
[ -f "$TAB" ] || { echo "FAIL calibrated_figures_table1_exists ($TAB: make check builds it)"; exit 1; }
seeds=$(sed -n 's/^# canonical seed: [0-9]*; seeds: //p' "$TAB" | tr ',' ' ')
canon=$(sed -n 's/^# canonical seed: \([0-9]*\);.*/\1/p' "$TAB")
[ -n "$seeds" ] && [ -n "$canon" ] || { echo "FAIL calibrated_figures_seed_list ($TAB has no seed line)"; exit 1; }
cat results/macros/*.tex > "$T/macros"
macro() { sed -n "s/^\\\\newcommand{\\\\$1}{\\(.*\\)}\$/\\1/p" "$T/macros" | head -n 1; }
metric() { awk -F'\t' -v k="$2" '$1 == k { print $2 }' "$1"; }

# The four metrics of eqs. (14)-(15) and the regression line of an outputs
# file (sample, block, target, output), as pc_scores computes them.
scores() {
    awk -F'\t' '!/^#/ { k = $2; n[k]++; t = $3; y = $4; d = y - t; se[k] += d * d
        st[k] += t; sy[k] += y; stt[k] += t * t; syy[k] += y * y; sty[k] += t * y }
      END { for (k = 0; k <= 1; k++) { N = n[k]; mt = st[k] / N; my = sy[k] / N
          ctt = stt[k] - N * mt * mt; cyy = syy[k] - N * my * my; cty = sty[k] - N * mt * my
          a = cty / ctt; r[k] = cty / sqrt(ctt * cyy); rm[k] = sqrt(se[k] / N); A[k] = a; Bb[k] = my - a * mt }
        printf "%.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g\n", rm[0], rm[1], r[0], r[1], A[0], Bb[0], A[1], Bb[1] }' "$1"
}
# same NAME GOT WANT FORMAT: the two printed alike, or (a value within the
# data's printing precision of a rounding boundary) within 1e-8 of each other.
same() {
    awk -v n="$1" -v g="$2" -v w="$3" -v f="$4" 'BEGIN {
        gs = sprintf(f, g); ws = sprintf(f, w); d = g - w; if (d < 0) d = -d
        if (gs == ws) print "PASS " n " got=" gs " want=" ws
        else if (d <= 1e-8) print "PASS " n " got=" gs " want=" ws " (at a rounding boundary: they differ by " d ")"
        else print "FAIL " n " got=" gs " want=" ws " diff=" d }'
}

# ---- the figure data are the runs Table 1's calibrated column averages ----
# Tolerance 1e-8: the outputs are printed with 10 significant digits (values
# in [0, 1.5]), so a recomputation from them agrees with the run's own
# metrics (10 digits too) to a few 1e-10; a different run differs by far more.
names="train_rmse test_rmse train_r test_r"
stems="TrainRmse TestRmse TrainR TestR"
for m in BP Elman-LM NARX-R; do
    case $m in BP) st=Bp ;; Elman-LM) st=Elman ;; NARX-R) st=Narx ;; esac
    bad=0 n=0 worst=0
    : > "$T/means"
    for s in $seeds; do
        o=results/calibrated/$m/seed-$s-outputs.tsv f=results/calibrated/$m/seed-$s-metrics.tsv
        if [ ! -f "$o" ] || [ ! -f "$f" ]; then echo "FAIL calibrated_figdata_exists $o $f"; bad=1; continue; fi
        got=$(scores "$o")
        want="$(metric "$f" train_rmse) $(metric "$f" test_rmse) $(metric "$f" train_r) $(metric "$f" test_r) $(metric "$f" train_a) $(metric "$f" train_b) $(metric "$f" test_a) $(metric "$f" test_b)"
        d=$(echo "$got" "$want" | awk '{ w = 0; for (i = 1; i <= 8; i++) { d = $i - $(i + 8); if (d < 0) d = -d; if (d > w) w = d } printf "%.3g", w }')
        n=$((n + 1))
        worst=$(awk -v a="$worst" -v b="$d" 'BEGIN { print (b > a ? b : a) }')
        if awk -v d="$d" 'BEGIN { exit !(d <= 1e-8) }'; then :; else
            echo "FAIL calibrated_figdata_is_the_run_${m}_seed_$s maxdiff=$d tol=1e-8 got=[$got] want=[$want]"; bad=1
        fi
        echo "$got" >> "$T/means"
        if [ "$s" = "$canon" ]; then echo "$got" > "$T/canon-$m"; fi
    done
    [ $bad -eq 0 ] && echo "PASS calibrated_figdata_is_the_run_$m seeds=$n maxdiff=$worst tol=1e-8 (all eight metrics and line coefficients)"
    # The seed means and the canonical seed, as the report's Table 1 prints them.
    k=0
    for name in $names; do
        k=$((k + 1))
        stem=$(echo $stems | cut -d' ' -f$k)
        mean=$(awk -v k=$k '{ s += $k; n++ } END { printf "%.12g", s / n }' "$T/means")
        want=$(macro "TabOne$st${stem}CalMean")
        if [ -z "$want" ]; then echo "FAIL calibrated_figdata_mean_${m}_$name (no macro TabOne$st${stem}CalMean)"; continue; fi
        same "calibrated_figdata_mean_equals_table1_${m}_$name" "$mean" "$want" "%.4f"
        one=$(cut -d' ' -f$k "$T/canon-$m" 2>/dev/null)
        want=$(macro "TabOne$st${stem}CalSingle")
        if [ -z "$one" ] || [ -z "$want" ]; then echo "FAIL calibrated_figdata_canonical_${m}_$name (no canonical data or no TabOne$st${stem}CalSingle)"; continue; fi
        same "calibrated_figdata_canonical_equals_table1_${m}_$name" "$one" "$want" "%.4f"
    done
done

# ---- the captions' lines and R are the canonical run's -----------------------
for pair in "FigEightCal Elman-LM" "FigNineCal NARX-R"; do
    set -- $pair
    f=results/calibrated/$2/seed-$canon-metrics.tsv
    for blk in Train Test; do
        b=$(echo $blk | tr 'A-Z' 'a-z')
        same "calibrated_caption_${1}${blk}A" "$(metric "$f" ${b}_a)" "$(macro "$1${blk}A")" "%.2f"
        same "calibrated_caption_${1}${blk}B" "$(metric "$f" ${b}_b)" "$(macro "$1${blk}B")" "%.2f"
        same "calibrated_caption_${1}${blk}R" "$(metric "$f" ${b}_r)" "$(macro "$1${blk}R")" "%.5f"
    done
done
# The series figures plot the same outputs file as the regression figures.
for pair in "fig10-elman-outputs Elman-LM" "fig11-narx-outputs NARX-R"; do
    set -- $pair
    got=$(awk -F'\t' '!/^#/ { print $3, $4, $5 }' "results/$1-calibrated.tsv" | md5sum)
    want=$(awk -F'\t' '!/^#/ { print $1, $3, $4 }' "results/calibrated/$2/seed-$canon-outputs.tsv" | md5sum)
    if [ "$got" = "$want" ]; then echo "PASS calibrated_series_is_the_run_$1"
    else echo "FAIL calibrated_series_is_the_run_$1 (results/$1-calibrated.tsv is not results/calibrated/$2/seed-$canon-outputs.tsv)"; fi
done

# ---- the training curves: Figure 6's is the calibrated Elman start's -----------
# Levenberg-Marquardt's MSE at the kept epoch is the run's training MSE (the
# same targets; relative tolerance 1e-8 for the 10 printed digits).
# (A BP fit with early stopping on scores its curve on the first 80 % of the
# training targets only: there the curve is checked for its epochs alone.)
opt() { awk -F'\t' -v m="$1" -v o="$2" '$1 == m { n = split($3, a, " "); for (i = 1; i < n; i++) if (a[i] == o) print a[i + 1] }' experiments/calibrate-to-paper/chosen.tsv; }
ep_opt() { opt "$1" --epochs; }
for m in Elman-LM BP; do
    bad=0
    all_targets=1
    [ "$m" = BP ] && [ "$(opt BP --early-stopping)" != off ] && all_targets=0
    for s in $seeds; do
        c=results/calibrated/$m/seed-$s-curve.tsv f=results/calibrated/$m/seed-$s-metrics.tsv
        kept=$(sed -n 's/^# lm: ran [0-9]*, stop: [^;]*; weights of epoch \([0-9]*\);.*/\1/p' "$c" 2>/dev/null)
        ran=$(sed -n 's/^# lm: ran \([0-9]*\),.*/\1/p' "$c" 2>/dev/null)
        rows=$(grep -vc '^#' "$c" 2>/dev/null)
        mse=$(awk -F'\t' -v e="$kept" '!/^#/ && $1 == e { print $2 }' "$c" 2>/dev/null)
        trr=$(metric "$f" train_rmse)
        if [ -z "$kept" ] || [ -z "$mse" ] || [ "$rows" != $((ran + 1)) ] || { [ $all_targets = 1 ] &&
           ! awk -v a="$mse" -v r="$trr" 'BEGIN { d = sqrt(a) - r; if (d < 0) d = -d; exit !(d <= 1e-8 * r) }'; }; then
            echo "FAIL calibrated_curve_ends_at_the_run_${m}_seed_$s kept=$kept ran=$ran rows=$rows mse=$mse train_rmse=$trr"; bad=1
        fi
        lim=$(ep_opt "$m")
        if [ -z "$ran" ] || { [ -n "$lim" ] && [ "$ran" -gt "$lim" ]; }; then
            echo "FAIL calibrated_curve_epochs_${m}_seed_$s ran=$ran limit=$lim"; bad=1
        fi
    done
    if [ $all_targets = 1 ]; then what="sqrt of the kept epoch's MSE = train_rmse, rel tol 1e-8"
    else what="early stopping on: epochs only"; fi
    [ $bad -eq 0 ] && echo "PASS calibrated_curve_ends_at_the_run_$m seeds=$(echo $seeds | wc -w) ($what; at most --epochs ${lim:-default} epochs)"
done
c=results/calibrated/NARX-R/seed-$canon-curve.tsv
rows=$(grep -vc '^#' "$c" 2>/dev/null)
want=$(ep_opt NARX-R)
[ -n "$want" ] || want=$(sed -n 's/^# gradient descent (eqs. 9-12): \([0-9]*\) epochs;.*/\1/p' "$c")
if [ -n "$rows" ] && [ "$rows" = "$want" ]; then echo "PASS calibrated_curve_narx_one_row_per_epoch rows=$rows"
else echo "FAIL calibrated_curve_narx_one_row_per_epoch got=$rows want=$want (chosen.tsv --epochs)"; fi
got=$(awk -F'\t' '!/^#/ { l = $2 } END { printf "%.4f", l }' "$c")
if [ "$got" = "$(macro FigSevenCalFinalTrainRmse)" ]; then echo "PASS calibrated_fig07_macro_from_the_curve $got"
else echo "FAIL calibrated_fig07_macro_from_the_curve got=$(macro FigSevenCalFinalTrainRmse) want=$got"; fi
got=$(sed -n 's/^# lm: ran \([0-9]*\),.*/\1/p' "results/calibrated/Elman-LM/seed-$canon-curve.tsv")
if [ "$got" = "$(macro FigSixCalEpochsRun)" ]; then echo "PASS calibrated_fig06_macro_from_the_curve epochs=$got"
else echo "FAIL calibrated_fig06_macro_from_the_curve got=$(macro FigSixCalEpochsRun) want=$got"; fi

# ---- both readings drawn, in the report, in the READMEs --------------------------
# the make targets as make reads them (rules.mk or a template of the Makefile)
${MAKE:-make} --no-print-directory -pq > "$T/makedb" 2>/dev/null

for d in experiments/fig0[5-9]-* experiments/fig1[01]-*; do
    e=$(basename "$d")
    miss=
    for f in figures/$e.pdf figures/$e-standalone.pdf figures/$e-calibrated.pdf figures/$e-calibrated-standalone.pdf; do
        [ -s "$f" ] || miss="$miss $f"
    done
    if [ -z "$miss" ]; then echo "PASS calibrated_figure_both_readings_$e"
    else echo "FAIL calibrated_figure_both_readings_$e missing:$miss"; fi
    if grep -q 'CALIBRATED' "figures/$e-calibrated.tex" 2>/dev/null; then echo "PASS calibrated_figure_labelled_$e"
    else echo "FAIL calibrated_figure_labelled_$e (figures/$e-calibrated.tex has no CALIBRATED label)"; fi
    # In the report both readings share the paper's figure number: one float.
    if P="\\input{../figures/$e.tex}" C="\\input{../figures/$e-calibrated.tex}" L="\\label{$e}" awk '
        /\\begin\{figure/ { a = b = k = 0 } index($0, ENVIRON["P"]) { a = 1 } index($0, ENVIRON["C"]) { b = 1 }
        index($0, ENVIRON["L"]) { k = 1 } /\\end\{figure/ { if (a && b && k) ok = 1 } END { exit !ok }' paper/sections.tex; then
        echo "PASS calibrated_figure_in_report_$e (one float with both readings)"
    else echo "FAIL calibrated_figure_in_report_$e (paper/sections.tex has no figure with both readings and label $e)"; fi
    if sed -n '/^## The chain/,/^## /p' "$d/README.md" | grep -q "figures/$e-calibrated"; then echo "PASS calibrated_figure_in_readme_chain_$e"
    else echo "FAIL calibrated_figure_in_readme_chain_$e ($d/README.md's chain does not list it)"; fi
    short=$(echo "$e" | cut -d- -f1)
    if grep -q "^$short: figures/$e.pdf figures/$e-standalone.pdf $short-calibrated\$" "$T/makedb" &&
       grep -q "^$short-calibrated: figures/$e-calibrated.pdf figures/$e-calibrated-standalone.pdf\$" "$T/makedb"; then
        echo "PASS calibrated_make_target_both_readings_$short (make $short: both standalone PDFs; make $short-calibrated: the calibrated one)"
    else echo "FAIL calibrated_make_target_both_readings_$short (make's rules: make $short does not make both standalone PDFs)"; fi
done

# ---- pcfit --curve, --save-scaled; calibrate-to-paper figdata ------------------------
rec=results/calibrated/records/seed-$canon.tsv
if "$PCFIT" --model elman --epochs 3 --seed 2 "$rec" > "$T/plain" 2> "$T/err" &&
   "$PCFIT" --model elman --epochs 3 --seed 2 --curve "$T/c.tsv" --save-scaled -o "$T/s.tsv" "$rec" > "$T/with" 2>> "$T/err" &&
   "$PCFIT" --model elman --epochs 3 --seed 2 -o "$T/u.tsv" "$rec" > /dev/null 2>> "$T/err"; then
    if [ "$(grep -v '^#' "$T/plain")" = "$(grep -v '^#' "$T/with")" ]; then echo "PASS pcfit_curve_and_save_scaled_leave_the_metrics"
    else echo "FAIL pcfit_curve_and_save_scaled_leave_the_metrics (stdout changed)"; fi
    rows=$(grep -vc '^#' "$T/c.tsv")
    if [ "$rows" -eq 4 ] && grep -q '^# epoch	train_mse	mu$' "$T/c.tsv"; then echo "PASS pcfit_curve_lm_rows rows=$rows (epochs 0..3)"
    else echo "FAIL pcfit_curve_lm_rows got=$rows want=4"; fi
    # scaled = (unit - min) / (max - min), min and max from the header
    d=$(awk -F'\t' 'FNR == 1 { f++ } /^# scaling of the output: \[/ { s = $0; sub(/.*\[/, "", s); sub(/\].*/, "", s); split(s, mm, ", "); lo = mm[1]; hi = mm[2] }
        !/^#/ { if (f == 1) { t[FNR] = $4; y[FNR] = $5 } else { a = ($4 - lo) / (hi - lo) - t[FNR]; b = ($5 - lo) / (hi - lo) - y[FNR]
            if (a < 0) a = -a; if (b < 0) b = -b; if (a > w) w = a; if (b > w) w = b; n++ } }
        END { printf "%.3g %d", w, n }' "$T/s.tsv" "$T/u.tsv")
    if awk -v d="${d% *}" -v n="${d#* }" 'BEGIN { exit !(n > 1000 && d <= 1e-8) }'; then
        echo "PASS pcfit_save_scaled_is_the_scaled_unit_file maxdiff=${d% *} rows=${d#* } tol=1e-8 (10 printed digits)"
    else echo "FAIL pcfit_save_scaled_is_the_scaled_unit_file maxdiff=${d% *} rows=${d#* } tol=1e-8"; fi
    if "$CAL" figdata "$T/s.tsv" "$T/o.tsv" 2> "$T/err" && [ "$(grep -vc '^#' "$T/o.tsv")" = "$(grep -vc '^#' "$T/s.tsv")" ] &&
       grep -q '^# sample	block	target	output$' "$T/o.tsv"; then echo "PASS calibrate_to_paper_figdata_converts"
    else echo "FAIL calibrate_to_paper_figdata_converts ($(head -c 200 "$T/err"))"; fi
    "$CAL" figdata "$T/u.tsv" "$T/bad.tsv" > /dev/null 2> "$T/err"
    rc=$?
    if [ $rc -ne 0 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q 'save-scaled' "$T/err" && ! ls "$T"/bad.tsv* > /dev/null 2>&1; then
        echo "PASS calibrate_to_paper_figdata_refuses_unit_file ($(cat "$T/err"))"
    else echo "FAIL calibrate_to_paper_figdata_refuses_unit_file rc=$rc err=[$(head -c 200 "$T/err")]"; fi
else
    echo "FAIL pcfit_curve_runs ($(head -c 300 "$T/err"))"
fi
"$PCFIT" --model narx --epochs 2 --curve "$T/n.tsv" "$rec" > /dev/null 2> "$T/err"
if [ "$(grep -vc '^#' "$T/n.tsv" 2>/dev/null)" = 2 ] && grep -q '^# epoch	train_rmse$' "$T/n.tsv"; then echo "PASS pcfit_curve_gradient_descent_rows"
else echo "FAIL pcfit_curve_gradient_descent_rows ($(head -c 200 "$T/err"))"; fi
"$PCFIT" --model elman --epochs 2 --starts 2 --curve "$T/m.tsv" "$rec" > "$T/ms" 2> "$T/err"
k=$(sed -n 's/^starts_chosen\t//p' "$T/ms")
if [ -n "$k" ] && grep -q "^# the kept start: $k of 2 " "$T/m.tsv"; then echo "PASS pcfit_curve_of_the_kept_start start=$k"
else echo "FAIL pcfit_curve_of_the_kept_start chosen=$k ($(grep '^# the kept' "$T/m.tsv" 2>/dev/null))"; fi
# Error paths: one line, non-zero exit, no output left.
err_case() {
    name=$1; shift
    rm -f "$T"/e.*
    "$PCFIT" "$@" > "$T/e.out" 2> "$T/e.err"
    rc=$?
    if [ $rc -ne 0 ] && [ "$(wc -l < "$T/e.err")" -eq 1 ] && ! ls "$T"/e.curve* > /dev/null 2>&1; then
        echo "PASS $name ($(cat "$T/e.err"))"
    else echo "FAIL $name rc=$rc err=[$(head -c 200 "$T/e.err")]"; fi
}
err_case pcfit_save_scaled_needs_o --model elman --epochs 2 --save-scaled "$rec"
err_case pcfit_curve_not_for_arx --model arx --curve "$T/e.curve" "$rec"
err_case pcfit_curve_not_for_poly --model poly --curve "$T/e.curve" "$rec"
err_case pcfit_curve_same_path_as_o --model elman --epochs 2 --curve "$T/e.curve" -o "$T/e.curve" "$rec"
err_case pcfit_curve_needs_value --model elman --curve
err_case pcfit_curve_not_in_predict predict -m "$T/none" --curve "$T/e.curve" "$rec"
