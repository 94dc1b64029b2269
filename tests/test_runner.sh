#!/bin/sh
# test_runner.sh -- tests/run.sh itself: a program that exits with a
# sanitizer's status (86 ASan, 87 UBSan) without a FAIL line, and a sanitizer
# report file left by a program whose status is 0, are each a failure.
set -u
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
printf '#!/bin/sh\necho "PASS fake_check"\nexit 86\n' > "$T/asan_exit"
printf '#!/bin/sh\necho "PASS fake_check"\nexit 87\n' > "$T/ubsan_exit"
printf '#!/bin/sh\necho "PASS fake_check"\necho "SUMMARY: AddressSanitizer: 24 byte(s) leaked" > "%s/reports/asan.123"\nexit 0\n' "$T" > "$T/leak_report"
printf '#!/bin/sh\necho "PASS fake_check"\n' > "$T/clean"
chmod +x "$T"/asan_exit "$T"/ubsan_exit "$T"/leak_report "$T"/clean
mkdir -p "$T/reports"
for case in asan_exit ubsan_exit leak_report; do
    out=$(PC_RUN_SHELL_TESTS=0 PC_SAN_REPORTS="$T/reports" sh tests/run.sh "$T/$case" 2>&1); rc=$?
    last=$(printf '%s\n' "$out" | tail -n 1)
    if [ $rc -ne 0 ] && [ "$last" = "1 passed, 1 failed" ]; then
        echo "PASS runner_catches_$case last_line='$last'"
    else
        echo "FAIL runner_catches_$case rc=$rc last_line='$last'"
    fi
done
out=$(PC_RUN_SHELL_TESTS=0 PC_SAN_REPORTS="$T/reports" sh tests/run.sh "$T/clean" 2>&1); rc=$?
last=$(printf '%s\n' "$out" | tail -n 1)
if [ $rc -eq 0 ] && [ "$last" = "1 passed, 0 failed" ]; then echo "PASS runner_clean_run_passes"; else echo "FAIL runner_clean_run_passes rc=$rc last_line='$last'"; fi
