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
