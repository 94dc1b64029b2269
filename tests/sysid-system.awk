# sysid-system.awk -- a known nonlinear system for pcfit's measured-data tests
# and benchmark: a Wiener-Hammerstein chain (linear filter, saturating static
# map, linear filter) driven by coloured noise, with white measurement noise
# on the output (output-error noise, the case where series-parallel training
# is biased and free-run training pays).  Written as CSV with a header row.
# Portable across awks: its own Park-Miller generator (products below 2^53,
# exact in doubles) and Box-Muller normals.
# With -v hold=H the input is slowly varying instead: a random level on
# [-0.8, 0.8] held for H samples at a time (a step test, as a plant's record
# often is).
# usage: awk -v seed=S -v n=N [-v noise=SIGMA] [-v hold=H] -f sysid-system.awk > FILE.csv
function unif() { state = (16807 * state) % 2147483647; return state / 2147483647 }
function gauss(  a, b) { a = unif(); b = unif(); return sqrt(-2 * log(a)) * cos(6.283185307179586 * b) }
function sat(x,  e) { e = exp(-2 * x); return (1 - e) / (1 + e) }   # tanh
BEGIN {
    if (seed == "") seed = 1
    if (n == "") n = 2000
    if (noise == "") noise = 0.05
    if (hold == "") hold = 0
    state = 12345 + 7919 * seed
    for (i = 0; i < 10; i++) unif()
    print "t,u,y"
    e1 = 0; u1 = 0; x1 = 0; x2 = 0; v1 = 0; y1 = 0
    for (t = 0; t < n + 100; t++) {           # 100 samples to forget the zero state
        if (hold > 0) { if (t % hold == 0) level = 1.6 * unif() - 0.8; u = level }
        else u = 0.6 * u1 + 0.8 * (2 * unif() - 1)  # coloured input
        x = 1.5 * x1 - 0.7 * x2 + 0.2 * u1     # G1: resonant second order, DC gain 1
        v = sat(2.0 * x) + 0.3 * x * x         # saturating, asymmetric static map
        y = 0.6 * y1 + 0.4 * v1                # G2: first order, DC gain 1
        if (t >= 100) printf "%d,%.10g,%.10g\n", t - 100, u, y + noise * gauss()
        u1 = u; x2 = x1; x1 = x; v1 = v; y1 = y
    }
}
