#!/bin/sh
# bench_pipeline.sh -- wall-clock of whole pipelines with make -j2, in a scratch
# copy of the source tree (your results/ and build/ are not touched):
#   paper_from_clean_wall   make -j2 paper from a clean tree (build, every
#                           experiment, every figure, the report)
#   table1_all_seeds_wall   the Table 1 / Figures 5-11 work alone (all seeds,
#                           all trainings, all figures), library already built
# Targets (issues 4 and 5): at most 180 s and 300 s on the 2-core machine.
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
rm -rf results figures/*.pdf figures/*.tex
t0=$(now)
make -j2 table1 fig05 fig06 fig07 fig08 fig09 fig10 fig11 > table1.log 2>&1 || { tail -n 20 table1.log; exit 1; }
t1=$(now)
echo "bench table1_all_seeds_wall $(awk -v a="$t0" -v b="$t1" "BEGIN{printf \"%.1f\", b - a}") s"
