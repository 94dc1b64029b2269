# Figure 6 in the CALIBRATED reading: the Levenberg-Marquardt training MSE of
# the calibrated Elman-LM start (experiments/calibrate-to-paper, Table 1's
# calibrated column; pcfit --curve) against the iteration (log scale), the
# canonical seed in black, every seed in grey.  The epoch axis is the runs'
# own (the calibrated epoch limit is a searched setting).
load top.'/figures/style.gp'
eval set_size_1
set output 'fig06-elman-training-calibrated.tex'
dir = top.'/results/calibrated/Elman-LM/'
set logscale y
set format y '$10^{%T}$'
set xrange [0:*]
set xlabel 'Number of iterations (epochs)'
set ylabel 'Mean squared error'
set key top right
set label 1 'CALIBRATED' at graph 0.01, graph 0.08 left front
plot for [s in seeds] dir.'seed-'.s.'-curve.tsv' using 1:2 with lines lc rgb '#a8a8a8' lw 1.5 notitle, \
     dir.'seed-'.canon.'-curve.tsv' using 1:2 with lines ls 1 title sprintf('calibrated start, seed %s', canon), \
     1/0 with lines lc rgb '#a8a8a8' lw 1.5 title 'calibrated start, all seeds'
