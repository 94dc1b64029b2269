# style.gp -- the one style every figure loads: cairolatex (labels typeset by
# LaTeX in the report's font), fixed sizes per layout, line styles that stay
# distinct in greyscale (black solid / grey / dashed), thin grid.
# Layouts: call `set_size_1` (one panel, 15 x 6 cm), `set_size_2v` (two panels
# stacked, 15 x 9 cm), `set_size_2h` (two square panels side by side, 15 x 7.5 cm),
# `set_size_2v_tall` (two panels stacked with room for long axis labels, 15 x 13 cm).
set_size_1  = "set terminal cairolatex pdf input size 15cm,6cm font ',9' dashed transparent"
set_size_2v = "set terminal cairolatex pdf input size 15cm,9cm font ',9' dashed transparent"
set_size_2h = "set terminal cairolatex pdf input size 15cm,7.5cm font ',9' dashed transparent"
set_size_2v_tall = "set terminal cairolatex pdf input size 15cm,13cm font ',9' dashed transparent"
set style line 1 lc rgb '#000000' lw 2.0 dt 1          # target / data: black solid
set style line 2 lc rgb '#8c8c8c' lw 2.5 dt 1          # model output: mid grey
set style line 3 lc rgb '#000000' lw 2.0 dt (6,3)      # reference line: dashed
set style line 4 lc rgb '#505050' lw 1.5 dt (2,2)      # secondary: dotted dark grey
set style line 5 lc rgb '#000000' pt 7 ps 0.25         # scatter points: small dots
set style line 9 lc rgb '#d0d0d0' lw 0.5 dt 1          # grid
set grid ls 9
set border lw 1.0
set tics nomirror out scale 0.6
set key top right reverse Left samplen 2.5 spacing 1.25 width 1
# The same left margin everywhere, so stacked panels share their time axis.
set lmargin 9
set datafile separator "\t"
set datafile commentschars "#"
