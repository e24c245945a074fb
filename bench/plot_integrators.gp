# Work-precision plot of bench_integrators. Usage (from the repository root):
#   gnuplot -e "data='integrators-work-precision.dat'; out='docs/bench/integrators-work-precision.png'" bench/plot_integrators.gp
if (!exists("data")) data = 'integrators-work-precision.dat'
if (!exists("out")) out = 'docs/bench/integrators-work-precision.png'
set terminal pngcairo size 1400,600 font ",11"
set output out
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "median CPU time per call [us]"
set ylabel "max relative error over 91 outputs"
set grid
set key bottom left
methods = "cvode-bdf cvode-adams gsl-rk8pd gsl-msbdf rk4"
set multiplot layout 1,2
do for [p = 0:1] {
  set title (p == 0 ? "Haff T' = -T^{3/2}, t in [0, 10^6], in s = ln(1+t)" : "2-D (T,R)' = -sqrt(T) M (T,R), t in [0, 10^6], in s = ln(1+t)")
  plot for [m = 0:4] data index (5*p + m) using 5:4 with linespoints pt (m+4) title word(methods, m+1)
}
unset multiplot
