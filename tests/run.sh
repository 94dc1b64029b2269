#!/bin/sh
# run.sh -- run every test program and shell test, echo their PASS/FAIL lines,
# and end with the total "N passed, M failed" (exit status 1 if any failed).
# Usage: tests/run.sh BIN... (shell tests tests/test_*.sh are found here).
set -u
log=$(mktemp) || exit 1
trap 'rm -f "$log"' EXIT
status=0
for t in "$@" tests/test_*.sh; do
    [ -e "$t" ] || continue
    case "$t" in
    *.sh) out=$(sh "$t" 2>&1); rc=$? ;;
    *) out=$("./$t" 2>&1); rc=$? ;;
    esac
    printf '%s\n' "$out" | grep -E '^(PASS|FAIL) ' | sed "s|^|[$(basename "$t")] |"
    printf '%s\n' "$out" | grep -E '^(PASS|FAIL) ' >> "$log"
    if [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q '^FAIL '; then
        echo "FAIL $(basename "$t") exited with status $rc and reported no failing check"
        echo "FAIL crash" >> "$log"
        printf '%s\n' "$out" | tail -n 5
    fi
done
np=$(grep -c '^PASS ' "$log")
nf=$(grep -c '^FAIL ' "$log")
echo "$np passed, $nf failed"
[ "$nf" -eq 0 ] && [ "$np" -gt 0 ]
