# Spread over seeds: testing-block R (a) and RMSE (b) of every model for every
# seed (points, jittered), with the noise ceiling (dashed) and the ceiling of a
# model of the irregularity alone (dotted).
load top.'/figures/style.gp'
eval set_size_2v_tall
set output 'spread-over-seeds.tex'
load top.'/results/spread-over-seeds.gp'
f = top.'/results/spread-over-seeds.tsv'
set multiplot layout 2,1
set xrange [0.4:nmodels+0.6]
set xtics rotate by 45 right nomirror
set xtics () 
set for [i=1:nmodels] xtics add (word(labels, i) i)
set key top left samplen 1.5
jit(s) = 0.3 * ((s * 0.618034) - floor(s * 0.618034) - 0.5)
set ylabel 'Testing $R$'
set yrange [-0.2:1]
set title '(a) Correlation coefficient'
plot f using ($1 + jit($3)):5 with points ls 5 ps 0.4 notitle, \
     ceil_r with lines ls 3 title 'noise ceiling', \
     uonly_r with lines ls 4 title '$u$-only ceiling'
set ylabel 'Testing RMSE'
set logscale y
set yrange [0.05:2.5]
set title '(b) RMSE (normalised, log scale)'
set key top left
plot f using ($1 + jit($3)):4 with points ls 5 ps 0.4 notitle, \
     ceil_rmse with lines ls 3 title 'noise floor', \
     uonly_rmse with lines ls 4 title '$u$-only floor'
unset multiplot
