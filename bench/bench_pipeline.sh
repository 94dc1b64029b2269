#!/bin/sh
# bench_pipeline.sh -- wall-clock of whole pipelines with make -j2, in a scratch
# copy of the source tree (your results/ and build/ are not touched):
#   paper_from_clean_wall   make -j2 paper from a clean tree (build, every
#                           experiment, every figure, the report)
#   experiment_wall_NAME    each experiment's jobs in that build, summed, next to
#                           the time its README states (make readmes rewrites it)
#   table1_all_seeds_wall   the Table 1 / Figures 5-11 work alone (all seeds,
#                           all trainings, all figures), library already built
# Targets: paper_from_clean_wall at most 240 s (issue 8; issue 11 asked for 45 s
# before the calibrated column existed), table1_all_seeds_wall 300 s.
set -eu
top=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The tracked and untracked source files, without anything generated.
git ls-files --cached --others --exclude-standard -z | tar --null -T - -cf - | tar -C "$tmp" -xf -
cd "$tmp"
git -C "$top" describe --dirty --always > /dev/null 2>&1 && export PC_COMMIT=$(git -C "$top" describe --dirty --always)
now() { date +%s.%N; }
t0=$(now)
make -j2 paper > build.log 2>&1 || { tail -n 20 build.log; exit 1; }
t1=$(now)
echo "bench paper_from_clean_wall $(awk -v a="$t0" -v b="$t1" "BEGIN{printf \"%.1f\", b - a}") s"
# Each experiment's time in that build, next to the time its README states.
sh tools/expindex.sh times results/experiments.tsv build/timing
rm -rf results figures/fig*.pdf figures/fig*.tex
t0=$(now)
make -j2 table1 fig05 fig06 fig07 fig08 fig09 fig10 fig11 > table1.log 2>&1 || { tail -n 20 table1.log; exit 1; }
t1=$(now)
echo "bench table1_all_seeds_wall $(awk -v a="$t0" -v b="$t1" "BEGIN{printf \"%.1f\", b - a}") s"
# calibrate_wall: the wall time of `make -j2 calibrate` (the calibration search
# and the Elman start runs), as the run that wrote the committed chosen.tsv
# recorded it (a run from a clean clone); BENCH_CALIBRATE=1 reruns it here
# (about 20 minutes).
if [ "${BENCH_CALIBRATE:-0}" = 1 ]; then
    t0=$(now)
    make -j2 calibrate > calibrate.log 2>&1 || { tail -n 20 calibrate.log; exit 1; }
    t1=$(now)
    echo "bench calibrate_wall $(awk -v a="$t0" -v b="$t1" "BEGIN{printf \"%.1f\", b - a}") s"
else
    w=$(sed -n 's/^# make calibrate wall time: \([0-9]*\) s.*/\1/p' "$top/experiments/calibrate-to-paper/chosen.tsv")
    echo "bench calibrate_wall ${w:-NA} s (recorded by the make calibrate that wrote chosen.tsv; BENCH_CALIBRATE=1 reruns it)"
fi
