# NARX-R against the force-noise level: (a) training RMSE and the noise floor,
# (b) testing R and the noise ceiling; the paper's values as horizontal lines.
load top.'/figures/style.gp'
eval set_size_2h
set output 'noise-sensitivity.tex'
f = top.'/results/noise-sensitivity.tsv'
pap = top.'/experiments/table1-model-comparison/paper-table1.tsv'
stats pap using (strcol(1) eq 'NARX-R' && strcol(2) eq 'train_rmse' ? $3 : 1/0) nooutput
p_train_rmse = STATS_max
stats pap using (strcol(1) eq 'NARX-R' && strcol(2) eq 'test_r' ? $3 : 1/0) nooutput
p_test_r = STATS_max
set multiplot layout 1,2
set xlabel 'Noise level ($\sigma$ / force), \%'
set xrange [-0.5:10.5]
set key top left samplen 1.5
set title '(a) Training RMSE'
set ylabel 'RMSE (normalised)'
set yrange [0:*]
plot f using (100*$1):3:4 with yerrorlines ls 1 title 'NARX-R', \
     f using (100*$1):11 with linespoints ls 4 title 'noise floor', \
     p_train_rmse with lines ls 3 title 'paper'
set title '(b) Testing $R$'
set ylabel '$R$'
set yrange [0:1.05]
set key bottom left
plot f using (100*$1):9:10 with yerrorlines ls 1 title 'NARX-R', \
     f using (100*$1):12 with linespoints ls 4 title 'noise ceiling', \
     p_test_r with lines ls 3 title 'paper'
unset multiplot
