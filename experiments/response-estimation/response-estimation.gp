# How the error of the estimated impulse response falls with the record
# length: median over seeds of ||h - hbar|| / ||hbar|| (lags 0-2 s) with its
# 10-90 % range, per estimator, one panel per force-noise level, the paper's
# pantograph at 0.5 mm (results/response-estimation-figure.tsv: block
# 4 k + e for noise level k and estimator e).
load top.'/figures/style.gp'
eval set_size_2v
set output 'response-estimation.tex'
f = top.'/results/response-estimation-figure.tsv'
set multiplot layout 1,3
set logscale xy
set xrange [14:850]
set xtics (20, 100, 600)
set yrange [0.001:3]
set format y '$10^{%T}$'
set xlabel 'Record length (s)'
# the estimators a little apart in x, so that their bars do not overlap
shift(e) = e == 0 ? 0.93 : e == 1 ? 0.98 : e == 2 ? 1.03 : 1.08
do for [k = 0:2] {
    set title sprintf('(%s) noise %s \%%', word('a b c', k + 1), word('0 1 5', k + 1))
    if (k == 0) { set ylabel 'Relative error' } else { unset ylabel }
    if (k == 2) { set key bottom left samplen 1.2 spacing 1.1 width -2 } else { unset key }
    plot f index (4 * k + 0) using ($1 * shift(0)):2:3:4 with yerrorlines ls 4 pt 6 title 'least squares', \
         f index (4 * k + 1) using ($1 * shift(1)):2:3:4 with yerrorlines ls 1 pt 7 title 'TC', \
         f index (4 * k + 2) using ($1 * shift(2)):2:3:4 with yerrorlines ls 2 pt 5 title 'OE', \
         f index (4 * k + 3) using ($1 * shift(3)):2:3:4 with yerrorlines ls 3 pt 9 title 'choice (GCV)'
}
unset multiplot
