#!/bin/sh
# bench_response_estimation.sh -- experiments/response-estimation: every target
# of experiments/response-estimation/targets.tsv as a bench line (the best
# estimator's value; coverage as a fraction), from the results of the last
# make paper, and the wall time of the experiment's jobs with make -j2 in a
# scratch copy of the source tree (your results/ and build/ untouched):
#   response_estimation_NAME     the target's value
#   response_estimation_wall     the grid and summary jobs alone, -j2, library built
# Target: the wall time at most 35 s on the 2-core machine.
set -eu
T=results/response-estimation-targets.tsv
if [ -f "$T" ]; then
    awk -F'\t' '!/^#/ { printf "bench response_estimation_%s %s %s (%s; bound %s; %s)\n", $1, $5, ($2 == "coverage" ? "fraction" : "1"), $4, $3, ($8 == "yes" ? "met" : "not met") }' "$T"
else
    echo "bench response_estimation_targets NA ($T missing: make paper builds it)"
fi
top=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git ls-files --cached --others --exclude-standard -z | tar --null -T - -cf - | tar -C "$tmp" -xf -
cd "$tmp"
make -j2 build/exp/response-estimation > build.log 2>&1 || { tail -n 20 build.log; exit 1; }
t0=$(date +%s.%N)
make -j2 results/response-estimation.tsv > run.log 2>&1 || { tail -n 20 run.log; exit 1; }
t1=$(date +%s.%N)
echo "bench response_estimation_wall $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }') s"
