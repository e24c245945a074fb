# Work-precision chart of bench_cooling: gnuplot -e "csv='cooling.csv'; out='cooling.png'" bench/plot_cooling.gp
set datafile separator ","
set terminal pngcairo size 1100,480 font ",10"
set output out
set multiplot layout 1,2
set logscale xy
set xlabel "median CPU time per cooling curve to tau = 1e6 [s]"
set ylabel "max relative error of T, R at tau = 1e6"
set format x "10^{%L}"
set format y "10^{%L}"
set key bottom left font ",8"
set grid
methods = "cvode-bdf cvode-adams gsl-rk8pd gsl-msbdf rk4"
do for [scene=0:1] {
  set title (scene == 0 ? "Fig. 2 scene (eps 0.9, mu 0.5, beta0 0.5)" : "Fig. 3 scene (eps 0.3, mu 0.2, beta0 0.5)")
  plot for [i=1:5] csv using ((column(1)==scene && column(2)==0 && strcol(3) eq word(methods,i)) ? column(5) : 1/0):(column(6) > 0 ? column(6) : 1e-16) \
         with linespoints lw 2 pt 7 title word(methods,i)." (log vars)", \
       for [i=1:5] csv using ((column(1)==scene && column(2)==1 && strcol(3) eq word(methods,i)) ? column(5) : 1/0):(column(6) > 0 ? column(6) : 1e-16) \
         with linespoints dt 2 pt 6 title word(methods,i)." (printed Eq. 18, natural vars)"
}
unset multiplot
