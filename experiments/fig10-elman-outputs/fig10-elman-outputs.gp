# Figure 10 of the paper: target outputs vs Elman-LM outputs (normalised contact
# force) against the record's sample number, (a) training block, (b) testing block.
load top.'/figures/style.gp'
eval set_size_2v
set output 'fig10-elman-outputs.tex'
f = top.'/results/fig10-elman-outputs.tsv'
set multiplot layout 2,1
set ylabel 'Normalised contact force'
set yrange [-0.1:1.3]
set key top right horizontal
set xlabel '(a) Training block: sample number'
set xrange [0:1300]
plot f using ($1==0 ? $3 : 1/0):4 with lines ls 1 lw 0.8 title 'Target outputs', \
     '' using ($1==0 ? $3 : 1/0):5 with lines ls 2 lw 1.2 title 'Network outputs'
set xlabel '(b) Testing block: sample number'
set xrange [1300:2000]
plot f using ($1==1 ? $3 : 1/0):4 with lines ls 1 lw 0.8 title 'Target outputs', \
     '' using ($1==1 ? $3 : 1/0):5 with lines ls 2 lw 1.2 title 'Network outputs'
unset multiplot
