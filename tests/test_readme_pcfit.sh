#!/bin/sh
# test_readme_pcfit.sh -- the README's "Your own data" walk-through is its real
# output: every command of its first sh block is run (in a scratch folder with
# build/ and tests/ linked in) and its stdout compared, blanks collapsed, with
# the "#> " lines that follow it.  PC_README_PRINT=1 prints the outputs as
# "#> " lines instead (to refresh the README after a change of the numbers).
set -u
export OPENBLAS_NUM_THREADS=1
ROOT=$(pwd)
B=${B:-build}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
ln -s "$ROOT/$B" "$T/build"
ln -s "$ROOT/tests" "$T/tests"
# the block: from the first ```sh after "## Your own data" to its closing ```
awk '/^## Your own data/ { s = 1 } s == 1 && /^```sh/ { s = 2; next } s == 2 && /^```/ { exit } s == 2' README.md > "$T/block"
if [ ! -s "$T/block" ]; then echo "FAIL readme_pcfit_block_found"; exit 0; fi
# split into commands (continuation lines joined) and their expected outputs
awk -v dir="$T" '
    function flush() { if (cmd != "") { n++; print cmd > (dir "/cmd" n); close(dir "/cmd" n) } cmd = "" }
    /^#> / { if (cmd != "") flush(); cont = 0; print substr($0, 4) >> (dir "/exp" n); next }
    /^#>$/ { if (cmd != "") flush(); cont = 0; print "" >> (dir "/exp" n); next }
    /^#/ || /^[[:space:]]*$/ { next }
    { line = $0; if (cont) cmd = cmd "\n" line; else { flush(); cmd = line }
      cont = (line ~ /\\$/) }
    END { flush(); print n > (dir "/count") }' "$T/block"
n=$(cat "$T/count")
norm() { sed 's/[[:space:]][[:space:]]*/ /g; s/^ //; s/ $//' "$1"; }
i=1
while [ $i -le "$n" ]; do
    cmd=$(cat "$T/cmd$i")
    if [ "$cmd" = make ]; then i=$((i + 1)); continue; fi
    (cd "$T" && sh -c "$cmd") > "$T/out$i" 2> "$T/err$i"
    if [ "${PC_README_PRINT:-0}" = 1 ]; then
        printf '%s\n' "$cmd"; sed 's/^/#> /' "$T/out$i"
    elif [ -e "$T/exp$i" ]; then
        norm "$T/exp$i" > "$T/a"; norm "$T/out$i" > "$T/b"
        if cmp -s "$T/a" "$T/b"; then
            echo "PASS readme_pcfit_output_$i lines=$(wc -l < "$T/a")"
        else
            echo "FAIL readme_pcfit_output_$i cmd=$(head -1 "$T/cmd$i") diff=$(diff "$T/a" "$T/b" | head -4 | tr '\n' '|') $(head -1 "$T/err$i")"
        fi
    elif [ -s "$T/err$i" ]; then
        echo "FAIL readme_pcfit_quiet_$i cmd=$(head -1 "$T/cmd$i") err=$(head -1 "$T/err$i")"
    fi
    i=$((i + 1))
done
[ "${PC_README_PRINT:-0}" = 1 ] || echo "PASS readme_pcfit_commands n=$n"
