#!/bin/sh
# run.sh -- run every test program and shell test, echo their PASS/FAIL lines,
# and end with the total "N passed, M failed" (exit status 1 if any failed).
# Usage: tests/run.sh BIN... (shell tests tests/test_*.sh are found here,
# unless PC_RUN_SHELL_TESTS=0).
# A program that exits non-zero without a FAIL line (a crash, a sanitizer's
# exit status) is a failure.  With PC_SAN_REPORTS set (make check SAN=1), every
# sanitizer report file that appears in that directory, during the build or a
# test, is a failure too, named with the test it came from: a report from a
# program whose exit status the test ignores is caught as well.
set -u
log=$(mktemp) || exit 1
trap 'rm -f "$log"' EXIT
reports=${PC_SAN_REPORTS:-}
# san_reports WHERE: one FAIL line per new report file, which is then moved
# to reports/seen/ so that it is counted once.
san_reports() {
    [ -n "$reports" ] && [ -d "$reports" ] || return 0
    for r in "$reports"/*; do
        [ -f "$r" ] || continue
        first=$(grep -m1 -E 'ERROR: |SUMMARY: |runtime error' "$r" | cut -c1-200)
        line="FAIL sanitizer_report in $1: $(basename "$r"): ${first:-see the file}"
        echo "$line"
        echo "$line" >> "$log"
        mkdir -p "$reports/seen" && mv "$r" "$reports/seen/"
    done
}
san_reports "the build (programs run before the tests)"
shell_tests=tests/test_*.sh
[ "${PC_RUN_SHELL_TESTS:-1}" = 0 ] && shell_tests=
for t in "$@" $shell_tests; do
    [ -e "$t" ] || continue
    case "$t" in
    *.sh) out=$(sh "$t" 2>&1); rc=$? ;;
    /*) out=$("$t" 2>&1); rc=$? ;;
    *) out=$("./$t" 2>&1); rc=$? ;;
    esac
    printf '%s\n' "$out" | grep -E '^(PASS|FAIL) ' | sed "s|^|[$(basename "$t")] |"
    printf '%s\n' "$out" | grep -E '^(PASS|FAIL) ' >> "$log"
    if [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q '^FAIL '; then
        echo "FAIL $(basename "$t") exited with status $rc and reported no failing check"
        echo "FAIL crash" >> "$log"
        printf '%s\n' "$out" | tail -n 5
    fi
    san_reports "$(basename "$t")"
done
np=$(grep -c '^PASS ' "$log")
nf=$(grep -c '^FAIL ' "$log")
echo "$np passed, $nf failed"
[ "$nf" -eq 0 ] && [ "$np" -gt 0 ]
