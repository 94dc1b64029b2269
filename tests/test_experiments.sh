#!/bin/sh
# test_experiments.sh -- every experiment directory explains itself: a README.md
# with the hand-written sections and a generated part (paper item, make target,
# inputs, outputs, time) that matches the Make rules, whose listed files exist,
# and that states its time (compared with the measured one by make bench, not here).
set -u
[ -f results/experiments.tsv ] || { echo "FAIL experiment_index_exists (make check builds it)"; exit 1; }
n=$(ls -d experiments/*/ | wc -l)
m=$(wc -l < results/experiments.tsv)
if [ "$n" -eq "$m" ]; then echo "PASS experiment_index_every_directory n=$n"
else echo "FAIL experiment_index_every_directory dirs=$n rows=$m"; fi
sh tools/expindex.sh check results/experiments.tsv "${B:-build}/timing"
# Every macro a README names (`\Name`) is defined by the generated macro files,
# so that a README quotes no number that the build does not make.
for f in experiments/*/README.md; do
    for m in $(grep -o '\\[A-Z][A-Za-z]*' "$f" | sort -u); do
        if cat results/macros/*.tex 2>/dev/null | grep -qF "\\newcommand{$m}"; then :; else
            echo "FAIL readme_macro_defined $f $m"; bad_macro=1
        fi
    done
done
[ "${bad_macro:-0}" -eq 0 ] && echo "PASS readme_macros_defined"
