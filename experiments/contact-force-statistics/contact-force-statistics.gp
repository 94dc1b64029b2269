# The contact-force statistics of the paper's model against the EN 50318
# reference ranges (as quoted in reference-ranges.tsv): (a) the standard
# deviation of the 0-20 Hz force against speed for the three irregularities
# with two-sided contact (bars: the range over the seeds), one-sided as open
# circles, the reference ranges as grey bars; (b) the share of samples off the
# wire with one-sided contact.  Reads results/contact-force-statistics-figure.tsv
# and the reference file only.
load top.'/figures/style.gp'
eval set_size_2h
set output 'contact-force-statistics.tex'
f = top.'/results/contact-force-statistics-figure.tsv'
ref = top.'/experiments/contact-force-statistics/reference-ranges.tsv'
set multiplot layout 1,2
set title '(a) Standard deviation, 0--20 Hz'
set xlabel 'Speed / (km/h)'
set ylabel '$\sigma$ / N'
set xrange [130:370]
set yrange [0:75]
set key top left font ',7' spacing 1.0 samplen 1.5
plot ref using 1:(strcol(2) eq 'sigma_N' ? ($3+$4)/2 : 1/0):3:4 with yerrorbars pt 0 lw 3 lc rgb '#8c8c8c' title 'EN 50318 ref.', \
     f using 1:16:17:18 with yerrorlines ls 1 pt 7 ps 0.4 title 'track 20 mm', \
     f using 1:9:10:11 with yerrorlines ls 3 pt 7 ps 0.4 title 'track 10 mm', \
     f using 1:2 with linespoints ls 4 pt 7 ps 0.4 title 'paper''s $u$', \
     f using 1:19 with points pt 6 ps 0.9 lc rgb '#000000' title 'one-sided'
set title '(b) Loss of contact, one-sided'
set ylabel 'Samples off the wire / \%'
set yrange [0:*]
set key top right noreverse Right font ',7'
plot f using 1:20:21:22 with yerrorlines ls 1 pt 7 ps 0.4 title 'track 20 mm', \
     f using 1:13 with linespoints ls 3 pt 7 ps 0.4 title 'track 10 mm', \
     f using 1:6 with linespoints ls 4 pt 7 ps 0.4 title 'paper''s $u$'
unset multiplot
