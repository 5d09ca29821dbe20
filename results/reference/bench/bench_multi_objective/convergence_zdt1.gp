set terminal pngcairo size 900,560 noenhanced font 'sans,10'
set output 'convergence_zdt1.png'
set title 'zdt1: median best-so-far over 10 seeds (band: min..max)'
set logscale x
set xrange [1:10000]
set offsets 0, 0, graph 0.05, graph 0.05
set grid
set key outside right top
set xlabel 'evaluations'
set ylabel 'best fitness (minimised)'
set style fill transparent solid 0.15 noborder
plot 'convergence_zdt1.dat' index 1 using 1:2:3 with filledcurves lc rgb '#1f77b4' notitle, \
     'convergence_zdt1.dat' index 0 using 1:2 with steps lw 2 lc rgb '#1f77b4' dt 1 title 'pagmo:nsga2', \
     'convergence_zdt1.dat' index 3 using 1:2:3 with filledcurves lc rgb '#ff7f0e' notitle, \
     'convergence_zdt1.dat' index 2 using 1:2 with steps lw 2 lc rgb '#ff7f0e' dt 1 title 'pagmo:moead', \
     'convergence_zdt1.dat' index 5 using 1:2:3 with filledcurves lc rgb '#2ca02c' notitle, \
     'convergence_zdt1.dat' index 4 using 1:2 with steps lw 2 lc rgb '#2ca02c' dt 1 title 'pagmo:nspso', \
     'convergence_zdt1.dat' index 7 using 1:2:3 with filledcurves lc rgb '#d62728' notitle, \
     'convergence_zdt1.dat' index 6 using 1:2 with steps lw 2 lc rgb '#d62728' dt 1 title 'pagmo:maco'
