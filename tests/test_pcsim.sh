#!/bin/sh
# test_pcsim.sh -- the pcsim command line: byte-identical records for one seed,
# different records for another, the record layout, and every bad input (exit
# status, a one-line message naming the problem, no output file left behind).
set -u
PCSIM=${PCSIM:-${B:-build}/bin/pcsim}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
# has_tmp OUT: true if a temporary of OUT (OUT.tmp.XXXXXX) is left.
has_tmp() { for f in "$1".tmp*; do [ -e "$f" ] && return 0; done; return 1; }
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; }
check() { name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }

# ---- determinism and layout ----
"$PCSIM" --seed 2385 -o "$T/a.tsv"
"$PCSIM" --seed 2385 -o "$T/b.tsv"
"$PCSIM" --seed 2386 -o "$T/c.tsv"
check pcsim_same_seed_identical cmp -s "$T/a.tsv" "$T/b.tsv"
if cmp -s "$T/a.tsv" "$T/c.tsv"; then fail pcsim_other_seed_differs; else pass pcsim_other_seed_differs; fi
rows=$(grep -vc '^#' "$T/a.tsv")
check "pcsim_default_rows got=$rows want=2000" [ "$rows" -eq 2000 ]
hdr=$(grep '^#' "$T/a.tsv" | tail -n 1)
check pcsim_column_header [ "$hdr" = "$(printf '# t_s\tu_mm\tfc_N\tfc_noisy_N')" ]
check pcsim_header_has_seed grep -q '^# seed = 2385' "$T/a.tsv"
check pcsim_header_has_params grep -q '^# param k0 = 1925 N/m' "$T/a.tsv"
"$PCSIM" --seed 2385 > "$T/stdout.tsv"
check pcsim_stdout_equals_file cmp -s "$T/a.tsv" "$T/stdout.tsv"
# A noise-free record: noisy column equals the clean one.
"$PCSIM" --noise 0 --duration 1 -o "$T/n0.tsv"
check pcsim_noise_zero_equal awk '!/^#/ && $3 != $4 {bad=1} END {exit bad}' "$T/n0.tsv"
# The irregularity file is used as given (mm), and the record agrees with the
# generated one when the file holds the generated values.
grep -v '^#' "$T/a.tsv" | cut -f2 > "$T/u.txt"
"$PCSIM" --seed 2385 --irregularity-file "$T/u.txt" -o "$T/f.tsv"
grep -v '^#' "$T/a.tsv" | cut -f3 > "$T/a3"
grep -v '^#' "$T/f.tsv" | cut -f3 > "$T/f3"
# u is printed with 9 significant digits, so the forces agree to ~1e-6 N.
d=$(paste "$T/a3" "$T/f3" | awk '{d=$1-$2; if(d<0)d=-d; if(d>m)m=d} END{printf "%.3g", m}')
check "pcsim_irregularity_file_roundtrip maxdiff_N=$d tol=1e-5" awk -v d="$d" 'BEGIN{exit !(d < 1e-5)}'
printf 'k0 = 2000\nm1 = 5.5 # comment\n' > "$T/p.txt"
"$PCSIM" --params "$T/p.txt" --m1 6 --duration 1 -o "$T/p.tsv"
check pcsim_params_file_applied grep -q '^# param k0 = 2000 N/m' "$T/p.tsv"
check pcsim_option_overrides_params_file grep -q '^# param m1 = 6 kg' "$T/p.tsv"

# ---- bad input ----
# bad NAME PATTERN ARGS...: exit non-zero, one stderr line matching PATTERN,
# no output file and no temporary file.
bad() {
    name=$1 pat=$2; shift 2
    rm -f "$T/out.tsv" "$T/out.tsv".tmp*
    "$PCSIM" "$@" -o "$T/out.tsv" 2> "$T/err" > /dev/null
    rc=$?
    lines=$(wc -l < "$T/err")
    if [ $rc -ne 0 ] && [ "$lines" -eq 1 ] && grep -q -- "$pat" "$T/err" &&
        [ ! -e "$T/out.tsv" ] && ! has_tmp "$T/out.tsv"; then
        pass "pcsim_bad_$name rc=$rc msg=$(cat "$T/err")"
    else
        fail "pcsim_bad_$name rc=$rc lines=$lines msg=$(cat "$T/err")"
    fi
}
printf '0.1\n0.2\nabc\n' > "$T/malformed.txt"
printf '0.1\n0.2\n0.3\n' > "$T/short.txt"
printf '0.1 0.2\n0.3 0.4\n' > "$T/twocol.txt"
printf 'k0 = 1925\nmq = 3\n' > "$T/unknown.par"
printf 'k0 = stiff\n' > "$T/badnum.par"
bad non_numeric "'abc' is not a number" --k0 abc
bad trailing_garbage "'12kg' is not a number" --m3 12kg
bad unknown_option "unknown option '--bogus'" --bogus 3
rm -f "$T/out.tsv"
"$PCSIM" -o "$T/out.tsv" --seed 2> "$T/err"; rc=$?
check "pcsim_bad_missing_value rc=$rc" sh -c "[ $rc -ne 0 ] && grep -q -- '--seed needs a value' '$T/err' && [ ! -e '$T/out.tsv' ]"
bad negative_seed "--seed" --seed -4
bad negative_mass "mass m1 must be positive" --m1 -6.21
bad zero_mass "mass m2 must be positive" --m2 0
bad zero_stiffness "stiffness k1 must be positive" --k1 0
bad negative_k0 "k0 must be positive" --k0 -1925
bad negative_damping "damping c3" --c3 -1
bad zero_duration "--duration: must be positive" --duration 0
bad negative_duration "--duration: must be positive" --duration -20
bad zero_rate "--rate: must be positive" --rate 0
bad zero_substeps "--substeps" --substeps 0
bad negative_noise "--noise: must not be negative" --noise -0.05
bad bad_noise_form "neither 'relative' nor 'mean'" --noise-form loud
bad too_small_record "gives no sample" --duration 0.001
bad stiffness_nonpositive "k(t) non-positive" --a3 -2
bad missing_irregularity_file "cannot open" --irregularity-file "$T/nope.txt"
bad malformed_irregularity_file "line 3, column 1: 'abc' is not a number" --irregularity-file "$T/malformed.txt"
bad short_irregularity_file "has 3 values, the record needs 2000" --irregularity-file "$T/short.txt"
bad two_column_irregularity_file "one value per line" --irregularity-file "$T/twocol.txt"
bad params_unknown "line 2: unknown parameter 'mq'" --params "$T/unknown.par"
bad params_bad_number "line 1: 'stiff' is not a number" --params "$T/badnum.par"
bad params_missing_file "cannot open parameter file" --params "$T/none.par"
# An output directory that does not exist: clear message, nothing written.
rm -f "$T/out.tsv"
"$PCSIM" -o "$T/no/such/dir.tsv" 2> "$T/err"; rc=$?
check "pcsim_bad_output_dir rc=$rc" sh -c "[ $rc -ne 0 ] && grep -q 'cannot open for writing' '$T/err'"
