#!/bin/sh
# bench_kernels.sh -- what pinning OpenBLAS's kernels costs: the user CPU time of the
# same Levenberg-Marquardt fit (Elman-LM, 20 hidden, static Jacobian, exactly
# 30 epochs on the seed-1 record: the fit does not stop earlier) under this
# CPU's own choice of kernels (OPENBLAS_CORETYPE unset), Haswell's and the
# generic x86-64 kernels (Prescott, the reference mode considered for the
# committed outputs); the least of REPEATS runs is kept.  The ratios are what
# a Prescott reference mode would cost per LM epoch (README, "Checking a
# rebuild": not adopted).  x86-64 only.
#   lm_elman30_cpu_CORE        user CPU seconds of the fit (one thread)
#   lm_prescott_over_own       Prescott's time over this CPU's own kernels'
#   lm_prescott_over_haswell   Prescott's time over Haswell's
set -eu
PCFIT=${PCFIT:-${B:-build}/bin/pcfit}
PCSIM=${PCSIM:-${B:-build}/bin/pcsim}
REPEATS=5
export OPENBLAS_NUM_THREADS=1
[ "$(uname -m)" = x86_64 ] || { echo "bench_kernels: not x86-64, skipped" >&2; exit 0; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$PCSIM" --seed 1 -o "$tmp/rec.tsv"
# cpu CORE: the least user CPU time of REPEATS fits (the shell's `times`
# reports the children's; CPU time, unlike wall time, is not stretched by the
# other jobs of a shared machine).
cpu() {
    best=
    for r in $(seq $REPEATS); do
        if [ "$1" = own ]; then
            w=$( (env -u OPENBLAS_CORETYPE "$PCFIT" --model elman --epochs 30 --seed 1 "$tmp/rec.tsv" > "$tmp/out.$1"; times) | tail -n 1)
        else
            w=$( (env OPENBLAS_CORETYPE="$1" "$PCFIT" --model elman --epochs 30 --seed 1 "$tmp/rec.tsv" > "$tmp/out.$1"; times) | tail -n 1)
        fi
        w=$(printf '%s\n' "$w" | awk '{ split($1, a, "m"); sub(/s$/, "", a[2]); printf "%.3f", a[1] * 60 + a[2] }')
        if [ -z "$best" ] || awk -v a="$w" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$w; fi
    done
    echo "$best"
}
own=$(cpu own); has=$(cpu Haswell); pre=$(cpu Prescott)
k=$(sed -n 's/^# openblas_core: //p' "$tmp/out.own")
echo "bench lm_elman30_cpu_own_$k $own s"
echo "bench lm_elman30_cpu_Haswell $has s"
echo "bench lm_elman30_cpu_Prescott $pre s"
echo "bench lm_prescott_over_own $(awk -v a="$pre" -v b="$own" 'BEGIN { printf "%.2f", a / b }') ratio"
echo "bench lm_prescott_over_haswell $(awk -v a="$pre" -v b="$has" 'BEGIN { printf "%.2f", a / b }') ratio"
