# Figure 5 of the paper: target outputs vs BP outputs (normalised contact force)
# against the sample number, (a) training block, (b) testing block; canonical seed.
load top.'/figures/style.gp'
eval set_size_2v
set output 'fig05-bp-outputs.tex'
f = top.'/results/models/bp/seed-'.canon.'-outputs.tsv'
set multiplot layout 2,1
set ylabel 'Normalised contact force'
set yrange [-0.1:1.3]
set key top right horizontal
set xlabel '(a) Training block: sample number'
set xrange [0:1300]
plot f using ($2==0 ? $1 : 1/0):3 with lines ls 1 lw 0.8 title 'Target outputs', \
     '' using ($2==0 ? $1 : 1/0):4 with lines ls 2 lw 1.2 title 'Network outputs'
set xlabel '(b) Testing block: sample number'
set xrange [1300:2000]
plot f using ($2==1 ? $1 : 1/0):3 with lines ls 1 lw 0.8 title 'Target outputs', \
     '' using ($2==1 ? $1 : 1/0):4 with lines ls 2 lw 1.2 title 'Network outputs'
unset multiplot
