#!/bin/sh
# test_fuzz_replay.sh -- every file of every fuzz corpus (tests/fuzz/NAME/:
# the seeds and every input a fuzzing run found a bug with) fed to its harness
# as built by the ordinary compiler (tests/fuzz/replay.c in place of
# libFuzzer), so that a fixed bug stays fixed without clang.
set -u
B=${B:-build}
n_harness=0
for src in tests/fuzz/fuzz_*.c; do
    name=$(basename "$src" .c); name=${name#fuzz_}
    bin=$B/fuzz/replay-$name
    n_harness=$((n_harness + 1))
    if [ ! -x "$bin" ]; then echo "FAIL fuzz_replay_$name (no $bin: make check builds it)"; continue; fi
    files=$(find "tests/fuzz/$name" -type f | sort)
    count=$(printf '%s\n' "$files" | grep -c .)
    if [ "$count" -eq 0 ]; then echo "FAIL fuzz_replay_$name (empty corpus tests/fuzz/$name/)"; continue; fi
    # One process for the corpus; on a failure, one per file to name each.
    if printf '%s\n' "$files" | xargs "$bin" > /dev/null 2>&1; then
        echo "PASS fuzz_replay_$name files=$count"
    else
        for f in $files; do
            "$bin" "$f" > /dev/null 2>&1 || echo "FAIL fuzz_replay_$name input=$f"
        done
    fi
done
if [ "$n_harness" -ge 5 ]; then echo "PASS fuzz_harness_count got=$n_harness"; else echo "FAIL fuzz_harness_count got=$n_harness want>=5"; fi
