# Figure 11 in the CALIBRATED reading: target outputs vs the outputs of the
# calibrated NARX-R run (experiments/calibrate-to-paper, Table 1's calibrated
# column; normalised contact force) against the record's sample number, (a)
# training block, (b) testing block; canonical seed.  Drawn as fig11-narx-outputs.gp.
load top.'/figures/style.gp'
eval set_size_2v
set output 'fig11-narx-outputs-calibrated.tex'
f = top.'/results/fig11-narx-outputs-calibrated.tsv'
set multiplot layout 2,1
set ylabel 'Normalised contact force'
set yrange [-0.1:1.3]
set key top right horizontal
set label 1 'CALIBRATED' at graph 0.01, graph 0.045 left front
set xlabel '(a) Training block (calibrated): sample number'
set xrange [0:1300]
plot f using ($1==0 ? $3 : 1/0):4 with lines ls 1 lw 0.8 title 'Target outputs', \
     '' using ($1==0 ? $3 : 1/0):5 with lines ls 2 lw 1.2 title 'Network outputs, calibrated'
set xlabel '(b) Testing block (calibrated): sample number'
set xrange [1300:2000]
plot f using ($1==1 ? $3 : 1/0):4 with lines ls 1 lw 0.8 title 'Target outputs', \
     '' using ($1==1 ? $3 : 1/0):5 with lines ls 2 lw 1.2 title 'Network outputs, calibrated'
unset multiplot
