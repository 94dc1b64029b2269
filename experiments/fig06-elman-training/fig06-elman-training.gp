# Figure 6 of the paper: Elman-LM training MSE against the LM iteration (log
# scale), canonical seed in black, every seed in grey; the exact-Jacobian
# variant of the canonical seed dashed.
load top.'/figures/style.gp'
eval set_size_1
set output 'fig06-elman-training.tex'
dir = top.'/results/models/elman/'
set logscale y
set format y '$10^{%T}$'
set xrange [0:300]
set xlabel 'Number of iterations (epochs)'
set ylabel 'Mean squared error'
set key top right
plot for [s in seeds] dir.'static-seed-'.s.'-curve.tsv' using 1:2 with lines lc rgb '#a8a8a8' lw 1.5 notitle, \
     dir.'static-seed-'.canon.'-curve.tsv' using 1:2 with lines ls 1 title sprintf('static Jacobian (faithful), seed %s', canon), \
     dir.'exact-seed-'.canon.'-curve.tsv' using 1:2 with lines ls 3 title sprintf('exact Jacobian, seed %s', canon), \
     1/0 with lines lc rgb '#a8a8a8' lw 1.5 title 'static, all seeds'
