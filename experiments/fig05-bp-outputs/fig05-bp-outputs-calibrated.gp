# Figure 5 in the CALIBRATED reading: target outputs vs the outputs of the
# calibrated BP run (experiments/calibrate-to-paper, Table 1's calibrated
# column; normalised contact force) against the sample number, (a) training
# block, (b) testing block; canonical seed.  Drawn as fig05-bp-outputs.gp.
load top.'/figures/style.gp'
eval set_size_2v
set output 'fig05-bp-outputs-calibrated.tex'
f = top.'/results/calibrated/BP/seed-'.canon.'-outputs.tsv'
set multiplot layout 2,1
set ylabel 'Normalised contact force'
set yrange [-0.1:1.3]
set key top right horizontal
set label 1 'CALIBRATED' at graph 0.01, graph 0.045 left front
set xlabel '(a) Training block (calibrated): sample number'
set xrange [0:1300]
plot f using ($2==0 ? $1 : 1/0):3 with lines ls 1 lw 0.8 title 'Target outputs', \
     '' using ($2==0 ? $1 : 1/0):4 with lines ls 2 lw 1.2 title 'Network outputs, calibrated'
set xlabel '(b) Testing block (calibrated): sample number'
set xrange [1300:2000]
plot f using ($2==1 ? $1 : 1/0):3 with lines ls 1 lw 0.8 title 'Target outputs', \
     '' using ($2==1 ? $1 : 1/0):4 with lines ls 2 lw 1.2 title 'Network outputs, calibrated'
unset multiplot
