#!/bin/sh
# test_peer_sysidentpy.sh -- pcfit's FROLS against SysIdentPy's on a measured
# record (tests/data/buck: a buck converter, MIT licence): with SysIdentPy's
# settings (degree 2, u(k-1), u(k-2), y(k-1), y(k-2), AIC over at most 8
# terms, unscaled data) pcfit --model poly must choose the same terms in the
# same order, each error reduction ratio equal to SysIdentPy's published one
# to the 4 significant digits it prints (tests/data/buck/sysidentpy-frols.tsv).
set -u
export OPENBLAS_NUM_THREADS=1
PCFIT=${PCFIT:-${B:-build}/bin/pcfit}
D=tests/data/buck
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
"$PCFIT" --model poly --input input --output y --scale none --input-delay 1 --in-delays 1 --fb-delays 2 \
    --degree 2 --terms aic --max-terms 8 --estimation "$D/buck_id.csv" > "$T/out.txt" 2> "$T/err"
# ours: step, term, ERR printed as SysIdentPy prints it (%.3E)
awk -F'\t' '/^# [0-9]+\t/ { sub(/^# /, "", $1); printf "%s\t%s\t%.3E\n", $1, $2, $3 }' "$T/out.txt" > "$T/ours"
grep -v '^#' "$D/sysidentpy-frols.tsv" > "$T/theirs"
n=$(wc -l < "$T/theirs")
same=$(paste "$T/ours" "$T/theirs" | awk -F'\t' '$1 == $4 && $2 == $5 { k++ } END { print k + 0 }')
errs=$(paste "$T/ours" "$T/theirs" | awk -F'\t' '$3 == $6 { k++ } END { print k + 0 }')
if [ "$same" -eq "$n" ] && [ "$n" -eq 8 ]; then
    echo "PASS peer_sysidentpy_frols_terms_in_order got=$same of $n"
else
    echo "FAIL peer_sysidentpy_frols_terms_in_order got=$same of $n ours=$(cut -f2 "$T/ours" | tr '\n' ' ') $(cat "$T/err")"
fi
if [ "$errs" -eq "$n" ]; then
    echo "PASS peer_sysidentpy_frols_err_4_digits got=$errs of $n"
else
    echo "FAIL peer_sysidentpy_frols_err_4_digits got=$errs of $n ours=$(cut -f3 "$T/ours" | tr '\n' ' ')"
fi
if grep -q '^poly_terms	8$' "$T/out.txt"; then
    echo "PASS peer_sysidentpy_frols_aic_keeps_8"
else
    echo "FAIL peer_sysidentpy_frols_aic_keeps_8 got=$(sed -n 's/^poly_terms	//p' "$T/out.txt") want=8"
fi
