# contract.sh -- the reproducibility contract as shell functions, sourced by
# the tests that compare committed outputs with rebuilt ones
# (tests/test_calibrated.sh, tests/test_rounding.sh) and by make verify
# (tools/verify.sh).  The contract (README, "Checking a rebuild"; the numbers
# and classes in experiments/rounding-sensitivity/tolerance.tsv):
#   - the same OpenBLAS version and core type: bit-identical results;
#   - otherwise: a rounding-robust run within the tolerance `run`, a drifting
#     one within `drift`, a rounding-dependent one compared by what is stable
#     about it (its seed statistics and stop reasons), and every Table 1
#     status and claim the same.
# Every comparison reads the core type from the files' own provenance lines,
# never from the environment.
CONTRACT_TOL=${CONTRACT_TOL:-experiments/rounding-sensitivity/tolerance.tsv}

# prov_kernels FILE: "OPENBLAS_VERSION/CORE" from FILE's provenance lines, or
# "unknown" when it has none (a file written before they were recorded).
prov_kernels() {
    awk '/^# openblas_version: / { v = $3 } /^# openblas_core: / { c = $3 }
         !/^#/ { exit } END { print (v != "" && c != "") ? v "/" c : "unknown" }' "$1" 2>/dev/null ||
        echo unknown
}

# contract_tol NAME: the tolerance NAME (run, drift, mean_se).
contract_tol() {
    awk -F'\t' -v k="$1" '$1 == "tolerance" && $2 == k { print $3; found = 1 }
        END { if (!found) exit 1 }' "$CONTRACT_TOL"
}

# contract_class COLUMN:MODEL: rounding-robust, drifting or rounding-dependent
# (empty when tolerance.tsv states none).
contract_class() {
    awk -F'\t' -v k="$1" '$1 == "class" && $2 == k { print $3 }' "$CONTRACT_TOL"
}

# contract_within TOL "A1 A2 ..." "B1 B2 ...": true when every B is within TOL
# of its A (the same count of numbers); prints the largest difference.
contract_within() {
    awk -v t="$1" -v a="$2" -v b="$3" 'BEGIN {
        n = split(a, x, " "); m = split(b, y, " ")
        if (n != m || n == 0) { print "count"; exit 1 }
        d = 0
        for (i = 1; i <= n; i++) { e = x[i] - y[i]; if (e < 0) e = -e; if (e > d) d = e }
        printf "%.3g\n", d
        exit !(d <= t) }'
}
