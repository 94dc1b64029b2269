# Figure 7 of the paper: NARX-R training RMSE against the epoch (log scale),
# canonical seed in black, every seed in grey.
load top.'/figures/style.gp'
eval set_size_1
set output 'fig07-narx-training.tex'
dir = top.'/results/models/narx-r/'
set logscale y
set xrange [0:500]
set xlabel 'Number of iterations (epochs)'
set ylabel 'Training RMSE'
set key top right
plot for [s in seeds] dir.'seed-'.s.'-curve.tsv' using 1:2 with lines lc rgb '#a8a8a8' lw 1.5 notitle, \
     dir.'seed-'.canon.'-curve.tsv' using 1:2 with lines ls 1 title sprintf('seed %s (canonical)', canon), \
     1/0 with lines lc rgb '#a8a8a8' lw 1.5 title 'all seeds'
