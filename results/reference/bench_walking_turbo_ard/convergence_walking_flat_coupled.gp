set terminal pngcairo size 900,560 noenhanced font 'sans,10'
set output 'convergence_walking_flat_coupled.png'
set title 'walking_flat_coupled: median best-so-far over 8 seeds (band: min..max)'
set logscale x
set xrange [1:300]
set offsets 0, 0, graph 0.05, graph 0.05
set grid
set key outside right top
set xlabel 'evaluations'
set ylabel 'best fitness (maximised)'
set style fill transparent solid 0.15 noborder
plot 'convergence_walking_flat_coupled.dat' index 1 using 1:2:3 with filledcurves lc rgb '#1f77b4' notitle, \
     'convergence_walking_flat_coupled.dat' index 0 using 1:2 with steps lw 2 lc rgb '#1f77b4' dt 1 title 'turbo_rank_design60_ard', \
     260 with lines dt 2 lw 1 lc rgb 'black' title 'target 260'
