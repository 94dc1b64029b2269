# Figure 7 in the CALIBRATED reading: the training RMSE of the calibrated
# NARX-R runs (experiments/calibrate-to-paper, Table 1's calibrated column;
# pcfit --curve) against the epoch (log scale), the canonical seed in black,
# every seed in grey.  The epoch axis is the runs' own (the calibrated epoch
# count is a searched setting).
load top.'/figures/style.gp'
eval set_size_1
set output 'fig07-narx-training-calibrated.tex'
dir = top.'/results/calibrated/NARX-R/'
set logscale y
set xrange [0:*]
set xlabel 'Number of iterations (epochs)'
set ylabel 'Training RMSE'
set key top right
set label 1 'CALIBRATED' at graph 0.01, graph 0.08 left front
plot for [s in seeds] dir.'seed-'.s.'-curve.tsv' using 1:2 with lines lc rgb '#a8a8a8' lw 1.5 notitle, \
     dir.'seed-'.canon.'-curve.tsv' using 1:2 with lines ls 1 title sprintf('calibrated, seed %s (canonical)', canon), \
     1/0 with lines lc rgb '#a8a8a8' lw 1.5 title 'calibrated, all seeds'
