# An irregularity along the track against the paper's per-sample draw:
# (a) sigma of the 0-20 Hz force increment against the output rate, the
# per-sample draw (falls as rate^-1/2) and the n^-2 track at 150, 250,
# 350 km/h (does not; the flat track at 350 km/h shows aliasing at 100 Hz), the simulation as points and the prediction from the
# time-invariant response as lines; (b) where the predicted variance lies in
# frequency for the n^-2 track at the three speeds.  Reads
# results/irregularity-speed{,-sample,-spectrum}.tsv only.
load top.'/figures/style.gp'
eval set_size_2h
set output 'irregularity-speed.tex'
trk = top.'/results/irregularity-speed.tsv'
smp = top.'/results/irregularity-speed-sample.tsv'
spc = top.'/results/irregularity-speed-spectrum.tsv'
set multiplot layout 1,2
set title '(a) Force increment, 0--20 Hz'
set xlabel 'Output rate / Hz'
set ylabel '$\sigma(\Delta F)$ / N'
set logscale xy
set xrange [70:2800]
set yrange [0.03:40]
set key top left samplen 1.5 spacing 0.95 font ',7' maxrows 4 width 6
sel(sl, v) = (strcol(1) eq sl && $2 == v) ? 1 : 0
plot trk using ($3):(sel('n-2',150) ? $4 : 1/0) with points pt 4 ps 0.6 lc rgb '#000000' title 'track, 150 km/h', \
     trk using ($3):(sel('n-2',250) ? $4 : 1/0) with points pt 6 ps 0.6 lc rgb '#000000' title '250 km/h', \
     trk using ($3):(sel('n-2',350) ? $4 : 1/0) with points pt 8 ps 0.6 lc rgb '#000000' title '350 km/h', \
     trk using ($3):(sel('n-2',250) ? $5 : 1/0) with lines ls 3 lw 1 title 'prediction', \
     trk using ($3):(sel('flat',350) ? $4 : 1/0) with linespoints pt 2 ps 0.6 lc rgb '#505050' dt (2,2) title 'flat track, 350', \
     smp using 2:($1 == 250 ? $3 : 1/0) with points pt 7 ps 0.5 lc rgb '#000000' title 'per sample, 250', \
     smp using 2:($1 == 250 ? $4 : 1/0) with lines ls 2 lw 1.5 title 'its prediction'
unset logscale
set title '(b) Predicted variance density, track $n^{-2}$'
set xlabel 'Frequency / Hz'
set ylabel 'N$^2$/Hz (1 mm RMS)'
set xrange [0:20]
set yrange [0:*]
set key top right noreverse Right font ',8'
plot spc using 1:2 with lines ls 4 title '150 km/h', \
     spc using 1:3 with lines ls 1 title '250 km/h', \
     spc using 1:4 with lines ls 2 title '350 km/h'
unset multiplot
