# billings-system.awk -- the polynomial NARX system of the FROLS example in
# Billings (2013, chapter 3), for pcfit's polynomial-model tests: known terms,
#   y(k) = -0.605 y(k-1) - 0.163 y(k-2)^2 + 0.588 u(k-1) - 0.240 u(k-2) + e(k),
# u uniform on [-1, 1], e white Gaussian (default sigma 0.02).  CSV with a
# header row; 50 samples discarded to forget the zero state.  Portable across
# awks: a Park-Miller generator (products below 2^53) and Box-Muller normals.
# usage: awk -v seed=S -v n=N [-v noise=SIGMA] -f billings-system.awk > FILE.csv
function unif() { state = (16807 * state) % 2147483647; return state / 2147483647 }
BEGIN {
    if (seed == "") seed = 1
    if (n == "") n = 1000
    if (noise == "") noise = 0.02
    state = 12345 + 7919 * seed
    print "u,y"
    y1 = 0; y2 = 0; u1 = 0; u2 = 0
    for (t = 0; t < n + 50; t++) {
        u = 2 * unif() - 1
        a = unif(); b = unif()
        e = noise * sqrt(-2 * log(a)) * cos(6.283185307179586 * b)
        y = -0.605 * y1 - 0.163 * y2 * y2 + 0.588 * u1 - 0.240 * u2 + e
        if (t >= 50) printf "%.10g,%.10g\n", u, y
        y2 = y1; y1 = y; u2 = u1; u1 = u
    }
}
