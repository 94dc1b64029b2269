#!/bin/sh
# test_signals.sh -- a tool interrupted while it writes its output leaves
# neither the output nor its temporary (OUT.tmp.XXXXXX): pcsim writing a
# 2-million-sample record (about 90 MB) gets SIGINT, SIGTERM or SIGHUP once
# the temporary has data, and must die of that signal with nothing left
# behind.  A tool started with SIGHUP and SIGINT ignored (nohup, `cmd &` in a
# script) keeps them ignored: it survives both and writes its whole output.
set -u
PCSIM=${PCSIM:-${B:-build}/bin/pcsim}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT

# tmp_of OUT: the temporary of OUT being written (empty if none).
tmp_of() {
    for f in "$1".tmp*; do [ -e "$f" ] && { echo "$f"; return; }; done
}

# wait_writing OUT PID: wait until OUT's temporary holds data; 1 if it does.
wait_writing() {
    i=0
    while [ $i -lt 600 ] && kill -0 "$2" 2>/dev/null; do
        t=$(tmp_of "$1")
        [ -n "$t" ] && [ -s "$t" ] && return 0
        sleep 0.05
        i=$((i + 1))
    done
    return 1
}

# A script's background job starts with SIGINT ignored (POSIX, without job
# control), which the tool keeps; perl resets INT, HUP and TERM to their
# default action and then becomes the tool (exec: the same process id), as
# an interactive shell's job would start.
DEFAULT_SIGNALS='$SIG{$_} = "DEFAULT" for qw(INT HUP TERM); exec @ARGV or die "exec: $!\n"'

# signal_while_writing SIG NUMBER
signal_while_writing() {
    sig=$1 num=$2
    out=$T/big-$sig.tsv
    perl -e "$DEFAULT_SIGNALS" "$PCSIM" --duration 20000 --substeps 1 -o "$out" 2> "$T/err" &
    pid=$!
    if wait_writing "$out" $pid; then writing=1; else writing=0; fi
    kill -s "$sig" $pid 2>/dev/null
    wait $pid
    rc=$?
    left=""
    [ -e "$out" ] && left="$left output"
    [ -n "$(tmp_of "$out")" ] && left="$left tmp"
    if [ $writing -eq 1 ] && [ $rc -eq $((128 + num)) ] && [ -z "$left" ]; then
        echo "PASS signal_${sig}_while_writing rc=$rc nothing_left"
    else
        echo "FAIL signal_${sig}_while_writing was_writing=$writing rc=$rc want=$((128 + num)) left:${left:- none}"
    fi
    rm -f "$out" "$out".tmp*
}
signal_while_writing INT 2
signal_while_writing TERM 15
signal_while_writing HUP 1

# A run with SIGHUP and SIGINT ignored from the start gets both while it
# writes, and must end normally with the same record as an undisturbed run.
ref=$T/ref.tsv
"$PCSIM" --duration 2000 --substeps 1 -o "$ref" 2> "$T/err"
for sig in HUP INT; do
    out=$T/ignored-$sig.tsv
    ( trap '' HUP INT; exec "$PCSIM" --duration 2000 --substeps 1 -o "$out" ) 2> "$T/err" &
    pid=$!
    if wait_writing "$out" $pid; then writing=1; else writing=0; fi
    kill -s "$sig" $pid 2>/dev/null
    wait $pid
    rc=$?
    if [ $rc -eq 0 ] && cmp -s "$out" "$ref" && [ -z "$(tmp_of "$out")" ]; then
        echo "PASS signal_${sig}_ignored_at_start_survived rc=$rc output_whole (sent while writing: $writing)"
    else
        echo "FAIL signal_${sig}_ignored_at_start_survived rc=$rc want=0 output_equal=$(cmp -s "$out" "$ref" && echo yes || echo no) $(head -c 200 "$T/err")"
    fi
done
