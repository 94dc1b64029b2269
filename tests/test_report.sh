#!/bin/sh
# test_report.sh -- the report: its macro files define a value for every Table 1
# entry (paper, single run, seed mean, sd, tolerance, status), every macro the
# report uses is defined, the built report has no undefined references or
# citations, and the README's status table agrees with the results.
set -u
M=results/macros/table1-model-comparison.tex
LOG=${B:-build}/paper/report.log
for f in "$M" "$LOG" paper/report.pdf; do
    [ -f "$f" ] || { echo "FAIL report_file_exists $f"; exit 1; }
done
n=0; bad=0
for model in Bp Elman Narx; do
    for metric in TrainRmse TestRmse TrainR TestR; do
        for field in Paper Single Mean Sd Tol Status; do
            name="TabOne$model$metric$field"
            n=$((n + 1))
            if ! grep -q "^\\\\newcommand{\\\\$name}{[^}]" "$M"; then
                echo "FAIL report_macro_defined $name"; bad=$((bad + 1))
            fi
        done
    done
done
[ $bad -eq 0 ] && echo "PASS report_table1_macros_defined count=$n"
# Every capitalised \Macro used in paper/ (the report's numbers and text
# macros are all capitalised; LaTeX's own capitalised commands are listed) is
# defined by a generated macro file.
LATEX_OWN=" Big Delta Sigma TeX LaTeX Large LARGE Huge "
used=$(cat paper/*.tex paper/diagrams/*.tex | grep -o '\\[A-Z][A-Za-z]*' | sort -u | sed 's/^\\//')
missing=""; count=0
for u in $used; do
    case "$LATEX_OWN" in *" $u "*) continue ;; esac
    count=$((count + 1))
    cat results/macros/*.tex results/models/*/*-macros.tex 2>/dev/null | grep -q "^\\\\newcommand{\\\\$u}" || missing="$missing $u"
done
if [ -z "$missing" ]; then echo "PASS report_every_used_macro_defined count=$count"; else echo "FAIL report_every_used_macro_defined missing:$missing"; fi
if grep -qE 'undefined|Reference .* undefined|Citation .* undefined' "$LOG"; then
    echo "FAIL report_no_undefined_references $(grep -cE 'undefined' "$LOG") warnings"
else
    echo "PASS report_no_undefined_references"
fi
if grep -q 'Rerun to get' "$LOG"; then echo "FAIL report_converged (rerun needed)"; else echo "PASS report_converged"; fi
# The README status table: each Table 1 row of the README carries the
# principled and the calibrated status the results give (a cell starting with
# "reproduced" or "not reproduced"), in its fourth and fifth columns; and the
# README's generated part (that table and the findings, with every number from
# the macros) is what tools/readme-findings.sh writes from the results.
T=results/table1-model-comparison.tsv
awk -F'\t' '$1 ~ /^(BP|Elman-LM|NARX-R)$/ { print $1, $2, ($10 == "reproduced" ? "yes" : "no"), ($14 == "reproduced" ? "yes" : "no") }' "$T" |
while read -r model metric p c; do
    line=$(grep -E "^\| Table 1 \| $model \| $metric \|" README.md)
    if [ -z "$line" ]; then echo "FAIL readme_status_row $model $metric missing"; continue; fi
    got=$(printf '%s\n' "$line" | awk -F'|' '{ p = $5; c = $6; gsub(/^ +| +$/, "", p); gsub(/^ +| +$/, "", c);
        print (p ~ /^reproduced/ ? "yes" : (p ~ /^not reproduced/ ? "no" : "?")), (c ~ /^reproduced/ ? "yes" : (c ~ /^not reproduced/ ? "no" : "?")) }')
    if [ "$got" = "$p $c" ]; then echo "PASS readme_status_row $model $metric principled=$p calibrated=$c"
    else echo "FAIL readme_status_row $model $metric want=[$p $c] got=[$got]"; fi
done
sh tools/readme-findings.sh check tools/readme-findings.md.in README.md
# The package stands on its own: no reference to the working notes it was built
# from (their name in capitals, alone or with a section number) or to an issue
# tracker (the word for an issue with a number) anywhere in what it ships; it
# points to the paper, the report's sections and tables, or its files.  The
# pattern is assembled from pieces so that this file, which is checked too,
# does not contain what it looks for.
notes=S; notes="${notes}PEC"; tracker='[Ii]ssu''es? #?[0-9]+'
refs=$(grep -rnE "\\b$notes\\b|\\b$tracker" paper README.md src tests bench experiments tools Makefile \
    2>/dev/null | head -n 5)
if [ -z "$refs" ]; then echo "PASS package_stands_alone no reference to outside notes or an issue tracker"
else printf '%s\n' "$refs" | sed 's/^/FAIL package_stands_alone /'; fi
