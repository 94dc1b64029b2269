#!/bin/sh
# test_outputs.sh -- two outputs to one path: pcfit given the same file for
# -o and -m (as the same string, or as another name of it) stops with one
# error line before any work and leaves neither file nor temporary; two pcsim
# runs writing one output at the same time each write a temporary of their
# own, so the file left is one of the two runs' records, whole.
set -u
B=${B:-build}
PCFIT=${PCFIT:-$B/bin/pcfit}
PCSIM=${PCSIM:-$B/bin/pcsim}
case $PCFIT in /*) ;; *) PCFIT=$(pwd)/$PCFIT ;; esac
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/sub"
awk -v seed=1 -v n=400 -f tests/sysid-system.awk > "$T/rec.csv"

# leftovers DIR: the names in DIR beyond the record and the sub-folder.
leftovers() { ls -A "$1" | grep -v -e '^rec.csv$' -e '^sub$' | tr '\n' ' '; }

# same_path NAME OUT MODEL: pcfit -o OUT -m MODEL, run in $T.
same_path() {
    (cd "$T" && "$PCFIT" --model arx --input u --output y --in-delays 2 --fb-delays 2 \
        --estimation rec.csv -o "$2" -m "$3" > stdout 2> err)
    rc=$?
    lines=$(wc -l < "$T/err")
    msg=$(head -n 1 "$T/err")
    rm -f "$T/stdout" "$T/err"
    left=$(leftovers "$T")$(ls -A "$T/sub")
    if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && [ -z "$left" ] && printf '%s\n' "$msg" | grep -q 'named twice as an output'; then
        echo "PASS outputs_$1_refused rc=$rc msg='$msg'"
    else
        echo "FAIL outputs_$1_refused rc=$rc want=2 stderr_lines=$lines left='$left' msg='$msg'"
    fi
    rm -f "$T/F" "$T/F".tmp* "$T/sub/"*
}
same_path same_string F F
same_path dot_slash F ./F
same_path via_subfolder F sub/../F

# distinct outputs still work
(cd "$T" && "$PCFIT" --model arx --input u --output y --in-delays 2 --fb-delays 2 \
    --estimation rec.csv -o F -m G > /dev/null 2> err)
rc=$?
if [ $rc -eq 0 ] && [ -s "$T/F" ] && [ -s "$T/G" ] && [ "$(leftovers "$T")" = "F G err " ]; then
    echo "PASS outputs_distinct_written"
else
    echo "FAIL outputs_distinct_written rc=$rc left='$(leftovers "$T")' $(head -c 200 "$T/err")"
fi
rm -f "$T/F" "$T/G" "$T/err"

# Two concurrent runs of one output.  References first, one per seed; the
# runs are large enough (about 9 MB, 0.3 s each) that they overlap.
"$PCSIM" --duration 2000 --substeps 1 --seed 1 -o "$T/ref1.tsv" 2> /dev/null
"$PCSIM" --duration 2000 --substeps 1 --seed 2 -o "$T/ref2.tsv" 2> /dev/null
"$PCSIM" --duration 2000 --substeps 1 --seed 1 -o "$T/sub/out.tsv" 2> "$T/err1" &
p1=$!
"$PCSIM" --duration 2000 --substeps 1 --seed 2 -o "$T/sub/out.tsv" 2> "$T/err2" &
p2=$!
wait $p1
r1=$?
wait $p2
r2=$?
which=none
cmp -s "$T/sub/out.tsv" "$T/ref1.tsv" && which=seed1
cmp -s "$T/sub/out.tsv" "$T/ref2.tsv" && which=seed2
left=$(ls -A "$T/sub" | grep -v '^out.tsv$' | tr '\n' ' ')
if [ $r1 -eq 0 ] && [ $r2 -eq 0 ] && [ "$which" != none ] && [ -z "$left" ]; then
    echo "PASS outputs_concurrent_runs_leave_a_whole_file rc=$r1,$r2 file=$which"
else
    echo "FAIL outputs_concurrent_runs_leave_a_whole_file rc=$r1,$r2 file=$which left='$left' $(head -c 200 "$T/err1") $(head -c 200 "$T/err2")"
fi
