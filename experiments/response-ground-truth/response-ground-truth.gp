# The simulator's true response to the irregularity: (a) h-bar, the kernel
# averaged over the 864 span phases, with its range over the phases and the
# closed form on the mean spring; (b) |H(f)| of h-bar, of the closed form
# (discrete and continuous) with the modes marked; (c) lag 0 along the span
# against k(t)/1000; (d) the lag of the negative lobe along the span.  Reads
# results/response-ground-truth-{impulse,frequency,modes,span}.tsv only.
load top.'/figures/style.gp'
eval set_size_2v_tall
set output 'response-ground-truth.tex'
imp = top.'/results/response-ground-truth-impulse.tsv'
fre = top.'/results/response-ground-truth-frequency.tsv'
mod = top.'/results/response-ground-truth-modes.tsv'
spn = top.'/results/response-ground-truth-span.tsv'
stats imp using 1:2 nooutput
lobe_ms = 1000 * STATS_pos_min_y
stats imp using 2 every ::0::0 nooutput
h0 = STATS_max
set multiplot layout 2,2
set lmargin 8
set title '(a) Impulse response, 1 mm for 10 ms'
set xlabel 'Lag / s'
set ylabel '$h$ / (N/mm)'
set xrange [0:1.5]
set yrange [-0.2:0.2]
set key bottom right
set label 1 sprintf('lag 0: %.3f N/mm (off scale)', h0) at graph 0.3, graph 0.92
plot imp using 1:4:5 with filledcurves lc rgb '#d8d8d8' title 'range over phases', \
     imp using 1:2 with lines ls 1 title '$\bar h$', \
     imp using 1:6 with lines ls 3 title 'closed form'
unset label 1
set title '(b) Frequency response'
set xlabel 'Frequency / Hz'
set ylabel '$|H|$ / (N/mm)'
set xrange [0:20]
set yrange [0:2.8]
set key bottom right
plot mod using 2:(2.8) with impulses ls 4 notitle, \
     mod using 2:(2.62):(sprintf('%.2f', $2)) with labels font ',7' notitle, \
     fre using 1:2 with lines ls 1 title '$\bar h$ (DTFT)', \
     fre using 1:4 with lines ls 3 title 'closed form, 100 Hz hold', \
     fre using 1:6 with lines ls 2 title 'closed form, continuous'
set title '(c) Lag 0 along the span'
set xlabel 'Position in lcm$(L, L_1)$ / m'
set ylabel 'N/mm'
set xrange [0:120]
set key top center horizontal opaque
set yrange [1.45:2.2]
plot spn using 3:5 with points ls 5 title '$h(t_0; 0)$, each phase', \
     spn using 3:4 smooth unique with lines ls 3 lw 1 title '$k(t)/1000$'
set title sprintf('(d) The lobe (lag %.0f ms) along the span', lobe_ms)
set ylabel 'N/mm'
set yrange [*:*]
set key top center opaque
plot spn using 3:6 with points ls 5 title sprintf('$h(t_0; %.0f\,$ms$)$', lobe_ms)
unset multiplot
