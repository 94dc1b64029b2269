#!/bin/sh
# timed.sh -- run a command and, if it succeeds, record its wall time in
# seconds in FILE (written atomically).  The experiment index (README.md of
# every experiment, `make list`, the report's appendix) sums these files.
# usage: timed.sh FILE COMMAND [ARG...]
set -u
out=$1
shift
t0=$(date +%s.%N)
"$@"
rc=$?
if [ $rc -eq 0 ]; then
    t1=$(date +%s.%N)
    mkdir -p "$(dirname "$out")" &&
        awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", b - a }' > "$out.tmp" &&
        mv "$out.tmp" "$out"
fi
exit $rc
