#!/bin/sh
# test_oom_tools.sh -- failure injection in the tools: pcsim and pcfit built
# with the failing allocator (tests/oom/shim.c; PC_OOM_FAIL_AT=k fails the
# k-th allocation of the process) are run for k = 1, 2, ... until a run no
# longer reaches the k-th allocation.  Every run that failed an allocation
# must exit non-zero with exactly one line on stderr and leave neither its
# output file nor its temporary.
set -u
B=${B:-build}
PCSIM=$B/bin/pcsim
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
# has_tmp OUT: true if a temporary of OUT (OUT.tmp.XXXXXX) is left.
has_tmp() { for f in "$1".tmp*; do [ -e "$f" ] && return 0; done; return 1; }
total=0

# sweep NAME TOOL ARGS...: the runs for k = 1, 2, ... (output -o $T/out.tsv).
sweep() {
    name=$1 tool=$2; shift 2
    if [ ! -x "$tool" ]; then echo "FAIL oom_${name} (no $tool: make check builds it)"; return; fi
    k=1 bad=0
    while [ $k -le 5000 ]; do
        rm -f "$T/out.tsv" "$T/out.tsv".tmp* "$T/fired" "$T/err"
        PC_OOM_FAIL_AT=$k PC_OOM_LOG="$T/fired" "$tool" "$@" -o "$T/out.tsv" > "$T/stdout" 2> "$T/err"
        rc=$?
        if [ ! -e "$T/fired" ]; then
            if [ $rc -eq 0 ] && [ -s "$T/out.tsv" ] && [ $bad -eq 0 ]; then
                echo "PASS oom_${name} points=$((k - 1))"
            elif [ $bad -eq 0 ]; then
                echo "FAIL oom_${name} the run without a failure did not succeed rc=$rc: $(head -n 1 "$T/err")"
            else
                echo "FAIL oom_${name} bad_runs=$bad of $((k - 1))"
            fi
            total=$((total + k - 1))
            return
        fi
        lines=$(wc -l < "$T/err")
        if [ $rc -eq 0 ] || [ $rc -ge 128 ] || [ "$lines" -ne 1 ] || [ -e "$T/out.tsv" ] || has_tmp "$T/out.tsv"; then
            bad=$((bad + 1))
            [ $bad -le 3 ] && echo "FAIL oom_${name}_k$k rc=$rc stderr_lines=$lines output_left=$([ -e "$T/out.tsv" ] && echo yes || echo no) tmp_left=$(has_tmp "$T/out.tsv" && echo yes || echo no) msg=$(head -n 1 "$T/err")"
        fi
        k=$((k + 1))
    done
    echo "FAIL oom_${name} still failing at k=$k"
}

OOM_PCSIM=$B/oom/pcsim
OOM_PCFIT=$B/oom/pcfit
printf 'k0 = 2000\nm1 = 5.5 # comment\n' > "$T/model.par"
"$PCSIM" --seed 3 --duration 3 -o "$T/record.tsv"
grep -v '^#' "$T/record.tsv" | cut -f2 > "$T/u.txt"
sweep pcsim_default "$OOM_PCSIM" --duration 2
sweep pcsim_params_and_irregularity_file "$OOM_PCSIM" --duration 2 --params "$T/model.par" --irregularity-file "$T/u.txt"
# The track (synthesis and file) and the ground truth (impulse response on
# the sample grid, kernel on a uniform grid).
awk 'BEGIN { for (i = 0; i <= 200; i++) printf "%g\t%g\n", i, 0.5 * sin(i / 3) }' > "$T/track.txt"
sweep pcsim_track_synth "$OOM_PCSIM" --duration 1 --track-rms 2 --contact one-sided
sweep pcsim_track_file "$OOM_PCSIM" --duration 1 --track-file "$T/track.txt"
sweep pcsim_impulse_response "$OOM_PCSIM" --duration 1 --impulse-response 20 --substeps 5
sweep pcsim_kernel_uniform "$OOM_PCSIM" --duration 1 --kernel 10 --phases 7 --substeps 5
# pcfit on a 300-sample record with small models (a few epochs each).
sweep pcfit_arx "$OOM_PCFIT" --model arx --in-delays 3 --fb-delays 3 "$T/record.tsv"
sweep pcfit_narx "$OOM_PCFIT" --model narx --in-delays 2 --fb-delays 2 --hidden 2 --epochs 2 "$T/record.tsv"
sweep pcfit_bp "$OOM_PCFIT" --model bp --in-delays 2 --hidden 2 --epochs 2 "$T/record.tsv"
sweep pcfit_elman "$OOM_PCFIT" --model elman --hidden 2 --epochs 2 "$T/record.tsv"
# the response estimators: the periodic part from the record's pcsim header
sweep pcfit_response "$OOM_PCFIT" --model auto --lags 20 --oe-max-order 2 --draws 20 --zero-gain on "$T/record.tsv"
sweep pcfit_poly "$OOM_PCFIT" --model poly --in-delays 2 --fb-delays 2 --max-terms 4 "$T/record.tsv"
if [ $total -gt 0 ]; then echo "PASS oom_tools_points_total got=$total"; else echo "FAIL oom_tools_points_total got=0"; fi
