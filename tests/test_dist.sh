#!/bin/sh
# test_dist.sh -- make dist and make verify on the results make check built:
# the archive's name, source, COMMIT, report, results and checksum list; make
# dist refusing a modified tree; verify passing on the unchanged results
# ("bit identical") and failing, naming the file, when one result is altered
# or missing; and, with every result relabelled as made by other kernels, the
# contract: numbers of rounding-robust runs held to the run tolerance, files of
# rounding-dependent runs not, Table 1's statuses held exactly.  Fast: it
# reuses the built results instead of rebuilding (make verify itself runs make
# paper first).
set -u
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; }
check() { name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }
[ -f paper/report.pdf ] && [ -d results ] || { fail "dist_needs_the_built_results (make check builds them)"; exit 0; }
v=$(cat VERSION)
c=$(sh tools/commit.sh)
# In an unpacked archive (no clone to make one from): its own results checked
# against its reference, as make verify does.
if [ -f COMMIT ] && [ -f dist/results.sha256 ] && ! git rev-parse --git-dir > /dev/null 2>&1; then
    sh tools/verify.sh dist results > "$T/va" 2>&1
    rc=$?
    check "verify_archive_results_against_its_reference rc=$rc $(tail -n 1 "$T/va" | cut -c1-120)" [ "$rc" -eq 0 ]
    exit 0
fi
c0=${c%-dirty}

# make dist refuses a tree with uncommitted changes; accepts a clean one.
if [ "$c" != "$c0" ]; then
    sh tools/dist.sh --out "$T/refused" > "$T/refused.out" 2>&1
    rc=$?
    check "dist_refuses_a_modified_tree rc=$rc" sh -c '[ "$1" -ne 0 ] && grep -q "uncommitted changes" "$2" && ! ls "$3"/*.tar.gz >/dev/null 2>&1' - "$rc" "$T/refused.out" "$T/refused"
fi
sh tools/dist.sh --allow-dirty --out "$T/d" > "$T/dist.out" 2>&1
rc=$?
aname=pantograph-narx-$v-$c
a=$T/d/$aname.tar.gz
check "dist_archive_named_by_version_and_commit rc=$rc want=$aname.tar.gz $(tail -n 1 "$T/dist.out" | cut -c1-100)" [ "$rc" -eq 0 -a -s "$a" ]
[ -s "$a" ] || exit 0
mkdir "$T/x" && tar -xzf "$a" -C "$T/x"
X=$T/x/$aname
check "dist_commit_file got=$(cat "$X/COMMIT" 2>/dev/null) want=$c0" [ "$(cat "$X/COMMIT" 2>/dev/null)" = "$c0" ]
check dist_holds_the_built_report cmp -s paper/report.pdf "$X/dist/report.pdf"
# The source: HEAD's files, all of them, and nothing generated.
(cd "$X" && find . -type f ! -path './dist/*' ! -name COMMIT | sed 's|^\./||' | LC_ALL=C sort) > "$T/src.got"
check "dist_source_is_heads_tracked_files got=$(wc -l < "$T/src.got") want=$(git ls-tree -r --name-only HEAD | wc -l)" sh -c \
    'git ls-tree -r --name-only HEAD | LC_ALL=C sort | cmp -s - "$1"' - "$T/src.got"
check dist_has_no_built_files sh -c '! grep -q "^\(build\|results\)/" "$1"' - "$T/src.got"
# Every result file, its checksum, the kernels they were built with.
L=$X/dist/results.sha256
nres=$(find results -type f ! -name '*.tmp' | wc -l)
nl=$(grep -vc '^#' "$L")
check "dist_lists_every_result got=$nl want=$nres" [ "$nl" -eq "$nres" ]
. tools/contract.sh
k=$(prov_kernels results/table1-model-comparison.tsv)
hk="$(sed -n 's/^# openblas_version: //p' "$L")/$(sed -n 's/^# openblas_core: //p' "$L")"
check "dist_list_names_the_kernels got=$hk want=$k" [ "$hk" = "$k" ]
check "dist_list_names_version_and_commit" sh -c 'grep -qx "# version: $1" "$3" && grep -qx "# commit: $2" "$3"' - "$v" "$c" "$L"
bad=$(grep -v '^#' "$L" | while read -r s p; do
    [ -f "$X/dist/$p" ] && [ "$(grep -v '^# commit: ' "$X/dist/$p" | sha256sum | cut -d' ' -f1)" = "$s" ] || echo "$p"
done | head -n 3)
check "dist_checksums_match_its_results bad=[$bad]" [ -z "$bad" ]

# make verify on the unchanged results: bit identical.
sh tools/verify.sh "$a" results > "$T/v1" 2>&1
rc=$?
check "verify_unchanged_tree_bit_identical rc=$rc $(tail -n 1 "$T/v1" | cut -c1-120)" sh -c '[ "$1" -eq 0 ] && tail -n 1 "$2" | grep -q "^verify: bit identical: $3 of $3 "' - "$rc" "$T/v1" "$nres"
# One result altered (a digit of a number), one missing: verify fails and names them.
cp -R results "$T/res"
f=models/bp/seed-3-metrics.tsv
awk -F'\t' -v OFS='\t' '$1 == "train_rmse" { $2 = $2 + 1e-9 } 1' "results/$f" > "$T/res/$f"
rm -f "$T/res/models/narx-r/seed-2-curve.tsv"
sh tools/verify.sh "$X/dist" "$T/res" > "$T/v2" 2>&1
rc=$?
check "verify_fails_on_an_altered_result rc=$rc" [ "$rc" -ne 0 ]
check verify_names_the_altered_file grep -q "differs    results/$f" "$T/v2"
check verify_names_the_missing_file grep -q "missing    results/models/narx-r/seed-2-curve.tsv" "$T/v2"
check "verify_counts_the_rest $(tail -n 1 "$T/v2" | cut -c1-100)" grep -q "NOT bit identical although the kernels are the archive's.*1 differ, 1 missing" "$T/v2"

# Other kernels: every result relabelled as made by a core type "Other".
rm -rf "$T/res" && cp -R results "$T/res"
find "$T/res" -type f -exec sed -i 's/^# openblas_core: .*/# openblas_core: Other/' {} +
sh tools/verify.sh "$X/dist" "$T/res" > "$T/v3" 2>&1
rc=$?
check "verify_other_kernels_same_numbers_pass rc=$rc $(tail -n 1 "$T/v3" | cut -c1-100)" sh -c '[ "$1" -eq 0 ] && grep -q "^verify: within the stated tolerance, conclusions unchanged" "$2" && grep -q "bits match only for the same OpenBLAS version and core type" "$2"' - "$rc" "$T/v3"
# A rounding-dependent run (principled Elman-LM) far off: still within the contract.
g=models/elman/static-seed-4-metrics.tsv
awk -F'\t' -v OFS='\t' '$1 == "test_r" { $2 = $2 + 0.05 } 1' "$T/res/$g" > "$T/tmp" && mv "$T/tmp" "$T/res/$g"
sh tools/verify.sh "$X/dist" "$T/res" > "$T/v4" 2>&1
rc=$?
check "verify_other_kernels_dependent_run_moved_passes rc=$rc" sh -c '[ "$1" -eq 0 ] && grep -q "dependent  results/$2" "$3"' - "$rc" "$g" "$T/v4"
# A rounding-robust run (principled BP) moved beyond the run tolerance: fails, named.
awk -F'\t' -v OFS='\t' '$1 == "test_rmse" { $2 = $2 + 0.001 } 1' "$T/res/$f" > "$T/tmp" && mv "$T/tmp" "$T/res/$f"
sh tools/verify.sh "$X/dist" "$T/res" > "$T/v5" 2>&1
rc=$?
check "verify_other_kernels_robust_run_beyond_fails rc=$rc" sh -c '[ "$1" -ne 0 ] && grep -q "BEYOND     results/$2" "$3" && tail -n 1 "$3" | grep -q "NOT within the stated tolerance"' - "$rc" "$f" "$T/v5"
cp "results/$f" "$T/res/$f" && sed -i 's/^# openblas_core: .*/# openblas_core: Other/' "$T/res/$f"
# A Table 1 status changed: fails, naming the row.
t=table1-model-comparison.tsv
awk -F'\t' -v OFS='\t' '$1 == "NARX-R" && $2 == "test_r" { $10 = "not reproduced: seed mean outside the tolerance" } 1' "$T/res/$t" > "$T/tmp" && mv "$T/tmp" "$T/res/$t"
sh tools/verify.sh "$X/dist" "$T/res" > "$T/v6" 2>&1
rc=$?
check "verify_other_kernels_table1_status_changed_fails rc=$rc" sh -c '[ "$1" -ne 0 ] && tail -n 1 "$2" | grep -q "status of NARX-R test_r"' - "$rc" "$T/v6"
