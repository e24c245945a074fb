# Work-precision chart of Sonine trajectories (bench_sonine FILE). Usage (from the repository root):
#   gnuplot -e "data='sonine-work-precision.dat'; out='docs/bench/sonine-work-precision.png'" bench/plot_sonine.gp
if (!exists("data")) data = 'sonine-work-precision.dat'
if (!exists("out")) out = 'docs/bench/sonine-work-precision.png'
set terminal pngcairo size 900,600 font ",11"
set output out
set logscale xy
set format y "10^{%L}"
set xlabel "median CPU time per trajectory [ms]"
set ylabel "max error of ln T, ln R, a20, a02, a11 over 25 outputs"
set title "Sonine trajectory, Fig. 2 material, R(0) = 0.2, tau in [0.1, 10^4]: rtol 1e-3 ... 1e-12"
set grid
set key top right
methods = "cvode-bdf cvode-adams gsl-rk8pd gsl-msbdf"
plot for [m = 0:3] data index m using 2:3 with linespoints pt (m+4) title word(methods, m+1)
