set terminal pngcairo size 900,560 noenhanced font 'sans,10'
set output 'ecdf.png'
set title 'walking_turbo_ard: all problems with a target'
set logscale x
set xrange [1:300]
set yrange [-0.02:1.02]
set grid
set key outside right top
set xlabel 'evaluations'
set ylabel 'fraction of runs that reached the target'
plot 'ecdf.dat' index 0 using 1:2 with steps lw 2 lc rgb '#1f77b4' dt 1 title 'turbo_rank_design60_ard'
