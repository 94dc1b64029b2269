# How the error of the estimated impulse response falls with the record
# length: median over seeds of ||h - hbar|| / ||hbar|| (lags 0-2 s) with its
# 10-90 % range, per estimator, one panel per force-noise level, the paper's
# pantograph at 0.5 mm.
load top.'/figures/style.gp'
eval set_size_2v
set output 'response-estimation.tex'
f = top.'/results/response-estimation.tsv'
set multiplot layout 1,3
set logscale xy
set xrange [14:850]
set xtics (20, 100, 600)
set yrange [0.001:3]
set format y '$10^{%T}$'
set xlabel 'Record length (s)'
set key bottom left samplen 1.5 spacing 1.1
# one estimator: the paper's rows of its name at noise n, amplitude 0.5 mm,
# spread a little in x so that the bars do not overlap
sel(e, n) = (strcol(1) eq 'paper' && strcol(5) eq e && abs($3 - n) < 1e-9 && abs($4 - 0.5) < 1e-9) ? 1 : 0
shift(e) = e eq 'fir-ls' ? 0.93 : e eq 'tc' ? 0.98 : e eq 'oe' ? 1.03 : 1.08
do for [k = 1:3] {
    n = word('0 0.01 0.05', k)
    set title sprintf('(%s) noise %s \%%', word('a b c', k), word('0 1 5', k))
    if (k == 1) { set ylabel 'Relative error' } else { unset ylabel }
    if (k == 3) { set key bottom left } else { unset key }
    plot f using (sel('fir-ls', n) ? $2 * shift('fir-ls') : 1/0):7:8:9 with yerrorlines ls 4 pt 6 title 'FIR least squares', \
         f using (sel('tc', n) ? $2 * shift('tc') : 1/0):7:8:9 with yerrorlines ls 1 pt 7 title 'TC regularised FIR', \
         f using (sel('oe', n) ? $2 * shift('oe') : 1/0):7:8:9 with yerrorlines ls 2 pt 5 title 'output error', \
         f using (sel('choice', n) ? $2 * shift('choice') : 1/0):7:8:9 with yerrorlines ls 3 pt 9 title 'BIC choice'
}
unset multiplot
