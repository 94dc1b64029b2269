# Figure 4 of the paper: (a) the irregularity u (mm), (b) the contact force (N),
# against time.  Reads results/fig04-simulated-data.tsv (columns t_s u_mm fc_N
# fc_noisy_N); draws nothing else.
load top.'/figures/style.gp'
eval set_size_2v
set output 'fig04-simulated-data.tex'
rec = top.'/results/fig04-simulated-data.tsv'
set multiplot layout 2,1
set xrange [0:20]
set ylabel 'Irregularity $u$ / mm'
set xlabel '(a) Input: catenary irregularity, time / s'
set yrange [-0.6:0.6]
unset key
plot rec using 1:2 with lines ls 1 lw 0.8
set ylabel 'Contact force $F_c$ / N'
set xlabel '(b) Output: pantograph-catenary contact force, time / s'
set yrange [50:130]
set key top right horizontal
plot rec using 1:4 with lines ls 2 lw 1.2 title 'with noise', \
     rec using 1:3 with lines ls 1 lw 0.6 title 'noise-free'
unset multiplot
