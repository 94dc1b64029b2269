#!/bin/sh
# test_signals.sh -- a tool interrupted while it writes its output leaves
# neither the output nor its .tmp file: pcsim writing a 2-million-sample
# record (about 90 MB) gets SIGINT, SIGTERM or SIGHUP once the .tmp file has
# data, and must die of that signal with nothing left behind.
set -u
PCSIM=${PCSIM:-${B:-build}/bin/pcsim}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT

# signal_while_writing SIG NUMBER
signal_while_writing() {
    sig=$1 num=$2
    out=$T/big-$sig.tsv
    "$PCSIM" --duration 20000 --substeps 1 -o "$out" 2> "$T/err" &
    pid=$!
    i=0
    while [ ! -s "$out.tmp" ] && [ $i -lt 600 ] && kill -0 $pid 2>/dev/null; do
        sleep 0.05
        i=$((i + 1))
    done
    if [ -s "$out.tmp" ]; then writing=1; else writing=0; fi
    kill -s "$sig" $pid 2>/dev/null
    wait $pid
    rc=$?
    left=""
    [ -e "$out" ] && left="$left output"
    [ -e "$out.tmp" ] && left="$left tmp"
    if [ $writing -eq 1 ] && [ $rc -eq $((128 + num)) ] && [ -z "$left" ]; then
        echo "PASS signal_${sig}_while_writing rc=$rc nothing_left"
    else
        echo "FAIL signal_${sig}_while_writing was_writing=$writing rc=$rc want=$((128 + num)) left:${left:- none}"
    fi
    rm -f "$out" "$out.tmp"
}
signal_while_writing INT 2
signal_while_writing TERM 15
signal_while_writing HUP 1
