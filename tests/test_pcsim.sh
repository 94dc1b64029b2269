#!/bin/sh
# test_pcsim.sh -- the pcsim command line: byte-identical records for one seed,
# different records for another, the record layout, and every bad input (exit
# status, a one-line message naming the problem, no output file left behind).
set -u
PCSIM=${PCSIM:-${B:-build}/bin/pcsim}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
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

# ---- ground truth ----
# Column of a table by header name (the last '#' line names the columns).
col() { awk -v c="$2" -F'\t' '/^#/ { n = split(substr($0, 3), h, "\t"); for (i = 1; i <= n; i++) if (h[i] == c) k = i; next } { print $k }' "$1"; }
hval() { sed -n "s/^# $2 = \([^ ]*\).*/\1/p" "$1" | head -n 1; }
"$PCSIM" --impulse-response 300 -o "$T/ir.tsv"
rows=$(grep -vc '^#' "$T/ir.tsv")
check "pcsim_impulse_rows got=$rows want=300" [ "$rows" -eq 300 ]
hdr=$(grep '^#' "$T/ir.tsv" | tail -n 1)
check pcsim_impulse_columns [ "$hdr" = "$(printf '# lag_s\th_N_per_mm\th_sd_N_per_mm\th_min_N_per_mm\th_max_N_per_mm\th_closed_N_per_mm')" ]
h0=$(col "$T/ir.tsv" h_N_per_mm | head -n 1)
# lag 0 = mean stiffness / 1000 = 1925 (1 + (a3 + a4 + a5)/2) / 1000
check "pcsim_impulse_lag0 got=$h0 want=1.79650625" awk -v h="$h0" 'BEGIN { exit !(h - 1.79650625 < 1e-9 && 1.79650625 - h < 1e-9) }'
e=$(hval "$T/ir.tsv" hbar_vs_closed_form_L2_rel)
check "pcsim_impulse_closed_form_within_0.5pct got=$e" awk -v e="$e" 'BEGIN { exit !(e < 0.005) }'
x=$(hval "$T/ir.tsv" explained_share_pct)
check "pcsim_impulse_explained_share got=$x want>=99" awk -v e="$x" 'BEGIN { exit !(e >= 99 && e < 100) }'
check pcsim_impulse_phases_line grep -q '^# phases = 864, the sample grid' "$T/ir.tsv"
check pcsim_impulse_modes [ "$(grep -c '^# mode [123]: natural frequency' "$T/ir.tsv")" -eq 3 ]
"$PCSIM" --frequency-response --f-max 10 --f-step 0.5 -o "$T/fr.tsv"
rows=$(grep -vc '^#' "$T/fr.tsv")
check "pcsim_frequency_rows got=$rows want=21" [ "$rows" -eq 21 ]
check pcsim_frequency_columns grep -q "$(printf '^# f_Hz\thbar_mag_N_per_mm\thbar_phase_deg\tclosed_mag_N_per_mm')" "$T/fr.tsv"
"$PCSIM" --kernel 10 --phases 37 -o "$T/k.tsv"
rows=$(grep -vc '^#' "$T/k.tsv")
check "pcsim_kernel_rows got=$rows want=370" [ "$rows" -eq 370 ]
check pcsim_kernel_uniform_phases_line grep -q '^# phases = 37, a uniform grid' "$T/k.tsv"
"$PCSIM" --impulse-response 50 --v 233.3 -o "$T/ir2.tsv"
check pcsim_impulse_incommensurate_uniform grep -q '^# phases = 186, a uniform grid' "$T/ir2.tsv"

# ---- irregularity along the track, one-sided contact, start time ----
"$PCSIM" --track-rms 5 --rate 1000 --substeps 10 --noise 0 -o "$T/tr.tsv"
"$PCSIM" --track-rms 5 --rate 1000 --substeps 10 --noise 0 -o "$T/tr2.tsv"
check pcsim_track_same_seed_identical cmp -s "$T/tr.tsv" "$T/tr2.tsv"
# The record spans one repeat length on its Fourier grid: the RMS of u over
# the samples is the RMS asked for, up to the spline's error (~4e-6).
rms=$(col "$T/tr.tsv" u_mm | awk '{ s += $1 * $1; n++ } END { printf "%.8f", sqrt(s / n) }')
check "pcsim_track_rms got=$rms want=5" awk -v r="$rms" 'BEGIN { exit !(r > 4.9995 && r < 5.0005) }'
check pcsim_track_header grep -q '^# irregularity = track, band-limited Gaussian by the spectral representation (Shinozuka & Jan 1972): wavelengths 1..60 m, spectrum flat' "$T/tr.tsv"
check pcsim_track_stream_line grep -q '^# seed = 1 (streams: track 8, noise 2)' "$T/tr.tsv"
# A track file: the synthesised track's samples written out and read back.
awk 'BEGIN { for (i = 0; i <= 2000; i++) { x = 0.75 * i; printf "%.6f\t%.9f\n", x, 3 * sin(x / 7.3) + cos(x / 21) } }' > "$T/track.txt"
"$PCSIM" --track-file "$T/track.txt" --noise 0 -o "$T/tf.tsv"
u5=$(col "$T/tf.tsv" u_mm | sed -n 6p)
# sample 5: t = 0.05 s, x = 3.4722 m; the spline of a smooth curve on 0.75 m
want=$(awk 'BEGIN { x = 250 / 3.6 * 0.05; printf "%.9f", 3 * sin(x / 7.3) + cos(x / 21) }')
check "pcsim_track_file_spline got=$u5 want=$want" awk -v a="$u5" -v b="$want" 'BEGIN { d = a - b; exit !(d < 1e-4 && d > -1e-4) }'
check pcsim_track_file_header grep -q '^# irregularity = track file .* (2001 points, x = 0..1500 m' "$T/tf.tsv"
"$PCSIM" --contact one-sided --irregularity-amplitude 60 --noise 0 -o "$T/os.tsv"
nl=$(sed -n 's/^# contact_loss_samples = \([0-9]*\).*/\1/p' "$T/os.tsv")
neg=$(col "$T/os.tsv" fc_N | awk '$1 < 0' | wc -l)
zero=$(col "$T/os.tsv" fc_N | awk '$1 == 0' | wc -l)
check "pcsim_one_sided_loss got=$nl zero_samples=$zero negative=$neg" sh -c "[ '$nl' -gt 0 ] && [ '$zero' -eq '$nl' ] && [ '$neg' -eq 0 ]"
check pcsim_one_sided_model_line grep -q 'Fc = max(0, k(t)\*(z1+u)) (one-sided contact)' "$T/os.tsv"
"$PCSIM" --start-time 1.37 --duration 1 -o "$T/st.tsv"
t0=$(col "$T/st.tsv" t_s | head -n 1)
check "pcsim_start_time got=$t0" sh -c "[ '$t0' = 1.370000 ] && grep -q '^# start_time_s = 1.37' '$T/st.tsv'"

# ---- bad input ----
# bad NAME PATTERN ARGS...: exit non-zero, one stderr line matching PATTERN,
# no output file and no temporary file.
bad() {
    name=$1 pat=$2; shift 2
    rm -f "$T/out.tsv" "$T/out.tsv.tmp"
    "$PCSIM" "$@" -o "$T/out.tsv" 2> "$T/err" > /dev/null
    rc=$?
    lines=$(wc -l < "$T/err")
    if [ $rc -ne 0 ] && [ "$lines" -eq 1 ] && grep -q -- "$pat" "$T/err" &&
        [ ! -e "$T/out.tsv" ] && [ ! -e "$T/out.tsv.tmp" ]; then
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
printf '0 1\n1 2\n1 3\n5 0\n' > "$T/track_flat.txt"
printf '0 1\n10 2\n20 3\n' > "$T/track_short.txt"
printf '0\n1\n' > "$T/track_onecol.txt"
bad track_not_increasing "line 3: x is not strictly increasing (x = 1 after 1)" --track-file "$T/track_flat.txt"
bad track_too_short "covers x = 0..20 m, the record needs 0..1388" --track-file "$T/track_short.txt"
bad track_one_column "expected two columns x_m and u_mm" --track-file "$T/track_onecol.txt"
bad track_missing_file "cannot open" --track-file "$T/nope.txt"
bad track_band "lmax must be greater than lmin" --track-rms 1 --track-lmin 60 --track-lmax 60
bad track_band_reversed "lmax must be greater than lmin" --track-rms 1 --track-lmin 70
bad track_negative_rms "--track-rms: must not be negative" --track-rms -1
bad track_coarse_grid "at most lmin/4" --track-rms 1 --track-dx 0.5
bad track_short_period "repeat length must be at least lmax" --track-rms 1 --track-period 30
bad track_slope "neither 'flat' nor 'n-2'" --track-rms 1 --track-slope steep
bad track_and_file "choose one irregularity" --track-rms 1 --irregularity-file "$T/u.txt"
bad track_and_amplitude "choose one irregularity" --track-rms 1 --irregularity-amplitude 2
bad contact_law "neither 'two-sided' nor 'one-sided'" --contact sideways
bad kernel_one_sided "only for two-sided contact" --impulse-response 10 --contact one-sided
bad impulse_zero_lags "lags must be positive" --impulse-response 0
bad impulse_bad_lags "is not a non-negative integer" --impulse-response ten
bad two_modes "choose one of" --impulse-response 10 --frequency-response
bad phases_zero "--phases: must be positive" --impulse-response 10 --phases 0
bad lags_in_record_mode "apply to --impulse-response" --lags 10
bad f_step "--f-step: must be positive" --frequency-response --f-step 0
bad no_period "has no period" --impulse-response 10 --L1 11.313708499
bad start_time_nan "is not a number" --start-time nan
bad params_unknown "line 2: unknown parameter 'mq'" --params "$T/unknown.par"
bad params_bad_number "line 1: 'stiff' is not a number" --params "$T/badnum.par"
bad params_missing_file "cannot open parameter file" --params "$T/none.par"
# An output directory that does not exist: clear message, nothing written.
rm -f "$T/out.tsv"
"$PCSIM" -o "$T/no/such/dir.tsv" 2> "$T/err"; rc=$?
check "pcsim_bad_output_dir rc=$rc" sh -c "[ $rc -ne 0 ] && grep -q 'cannot open for writing' '$T/err'"
