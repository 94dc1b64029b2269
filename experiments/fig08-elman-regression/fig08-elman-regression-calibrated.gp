# Figure 8 in the CALIBRATED reading: the outputs of the calibrated Elman-LM
# run (experiments/calibrate-to-paper, Table 1's calibrated column) against
# the targets with the least-squares line and Y = T, (a) training, (b)
# testing; canonical seed.  Drawn as fig08-elman-regression.gp.
load top.'/figures/style.gp'
eval set_size_2h
set output 'fig08-elman-regression-calibrated.tex'
load top.'/results/fig08-elman-regression-calibrated.gp'
f = top.'/results/calibrated/Elman-LM/seed-'.canon.'-outputs.tsv'
set multiplot layout 1,2
set size ratio -1
set xrange [0:1]
set yrange [0:1]
set xtics 0.2
set ytics 0.2
set xlabel 'Targets $T$'
set key top left spacing 1.0 samplen 1.5
set label 1 'CALIBRATED' at graph 0.97, graph 0.05 right front
do for [k=0:1] {
  a = k == 0 ? train_a : test_a
  b = k == 0 ? train_b : test_b
  r = k == 0 ? train_r : test_r
  set ylabel sprintf('Outputs $Y$, fit: $Y = %.2f\,T %+.2f$', a, b)
  set title sprintf('%s, calibrated, $R = %.5f$', k == 0 ? '(a) Training' : '(b) Testing', r)
  plot f using ($2 == k ? $3 : 1/0):4 with points ls 5 title 'Data points', \
       a*x + b with lines ls 1 title 'Best linear fit', \
       x with lines ls 3 title '$Y = T$'
}
unset multiplot
