# CLI tests of `roughcool cool`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
# roughcool cool / fig7: bad input is one line and exit code 2; good input writes the table.
roughcool_cli_test(cool_default 0 "^tau,T,R,R_over_T" cool --points 3)
roughcool_cli_test(cool_records_metadata 0 "# method: gsl-rk8pd" cool --points 3)
roughcool_cli_test(cool_json 0 "\"columns\":\\[\"tau\",\"T\",\"R\",\"R_over_T\"\\]" cool --points 3 --json)
roughcool_cli_test(cool_eps_range 2 "eps = 1.5 is out of range: allowed \\[0, 1\\]" cool --eps 1.5)
roughcool_cli_test(cool_beta0_range 2 "beta0 = -1 is out of range" cool --beta0 -1)
roughcool_cli_test(cool_mu_negative 2 "mu = -0.1 is out of range" cool --mu -0.1)
roughcool_cli_test(cool_mu_nan 2 "mu = nan is out of range" cool --mu nan)
roughcool_cli_test(cool_q_range 2 "q = 0.9 is out of range: allowed \\[1e-12, 2/3\\]" cool --q 0.9)
roughcool_cli_test(cool_beta_min_range 2 "--beta-min: beta-min = 0.7 is out of range: allowed \\[-1, beta0\\]" cool --beta-min 0.7)
roughcool_cli_test(cool_T0_range 2 "T0 = 0 is out of range" cool --T0 0)
roughcool_cli_test(cool_R0_range 2 "R0 = -1 is out of range" cool --R0 -1)
roughcool_cli_test(cool_tau_not_increasing 2 "tau = 1 is out of range: allowed strictly increasing" cool --tau 1,2,1)
roughcool_cli_test(cool_unparsable 2 "eps" cool --eps abc)
roughcool_cli_test(cool_unknown_method 2 "method = euler is out of range" cool --method euler)
roughcool_cli_test(cool_unknown_model 2 "model = exact is out of range" cool --model exact)
roughcool_cli_test(cool_unwritable_output 2 "cannot write output file" cool --points 3 -o /nonexistent-dir/x.csv)
roughcool_cli_test(cool_atol_range 2 "atol = -1 is out of range" cool --atol -1)
roughcool_cli_test(cool_atol_recorded 0 "# atol_log_variables: 1e-09" cool --points 3 --atol 1e-9)
roughcool_cli_test(cool_mu_inf 0 "# mu: inf" cool --mu inf --points 3)
# An empty value was read as 0 (exit 0; --tau "" gave one row at tau = 0): it must be refused, naming the option.
roughcool_cli_test(cool_empty_R0_refused 2 "--R0: an empty value is not allowed" cool --R0 <empty>)
roughcool_cli_test(cool_empty_tau_refused 2 "--tau: an empty value is not allowed" cool --tau <empty>)
roughcool_cli_test(cool_empty_out_refused 2 "--out: an empty value is not allowed" cool -o <empty>)
# --tau and the log-spaced grid together: --tau-max was ignored; both options must be named.
roughcool_cli_test(cool_tau_with_tau_max_refused 2 "--tau excludes --tau-max" cool --tau 1,2 --tau-max 5)
# Grid values printed as 0.0050000000000000001: the shortest form that reads back to the same double.
roughcool_cli_test(cool_grid_value_shortest 0 "^0\\.005,[0-9]" cool --tau 0.005,0.01)
# A file that cannot be written was reported without the operating system's reason.
roughcool_cli_test(cool_unwritable_output_names_reason 2 "cannot write output file '/nonexistent-dir/x.csv': No such file or directory" cool --points 3 -o /nonexistent-dir/x.csv)
# rtol was [1e-15, 0.5] here and (0, 1) in the library: the library's range is the one.
roughcool_cli_test(cool_rtol_range_is_the_library_one 2 "--rtol: rtol = 1 is out of range: allowed \\[1e-13, 0.5\\] with method gsl-rk8pd" cool --rtol 1)
# cvode-bdf reaches 1.7e-12 at best: rtol 1e-14 was accepted and missed by a factor 170.
roughcool_cli_test(cool_rtol_below_method_floor_refused 2 "--rtol: rtol = 1e-14 is out of range: allowed \\[2e-11, 0.5\\] with method cvode-bdf \\(gsl-rk8pd reaches 1e-13\\)" cool --method cvode-bdf --rtol 1e-14)
# cvode-adams at rtol 1e-14 in the conservative limit ran out of steps after 15 s (exit 1).
roughcool_cli_test(cool_adams_tight_rtol_refused_up_front 2 "allowed \\[1e-12, 0.5\\] with method cvode-adams" cool --eps 1 --mu inf --beta0 1 --method cvode-adams --rtol 1e-14 --tau-max 1e100)
# rk4 takes fixed steps and ignored --rtol silently.
roughcool_cli_test(cool_rtol_with_rk4_refused 2 "--rtol: not used with --method rk4, whose accuracy is set by its fixed step --rk4-step" cool --method rk4 --rtol 1e-8)
# An empty item in --tau (also in the --tau=LIST form) was dropped silently.
roughcool_cli_test(cool_tau_empty_list_item_refused 2 "--tau: an empty item in the list '1,,2' is not allowed" cool --tau=1,,2)
# The conservative limit (eps = 1, mu = inf, beta0 = 1): T + R conserved, equipartition T = R = 1/2, at any tau.
roughcool_cli_test(cool_conservative_tau_1e300 0 "\n1\\.0000000000000001e\\+300,0\\.4999999999[0-9]*,0\\.4999999999"
                   cool --eps 1 --mu inf --beta0 1 --tau-max 1e300 --points 5)
roughcool_cli_test(cool_conservative_tau_1e10 0 "\n10000000000,0\\.4999999999[0-9]*,0\\.4999999999"
                   cool --eps 1 --mu inf --beta0 1 --tau-max 1e10 --points 5)
# Results a double cannot hold, and inputs beyond the supported range, are refused by name.
roughcool_cli_test(cool_tau_max_1e300_underflows_T 2 "^roughcool: error: --tau-max: tau-max = 1e\\+300 is out of range: allowed \\(--tau-min, about 9\\.0[0-9]e\\+154\\]: beyond, T\\(tau\\) leaves \\[1e-307, 1e307\\]"
                   cool --tau-max 1e300)
# In the smooth phase (Fig. 3's material) the rates overflowed between output times, before T was seen to leave the
# doubles: "rhs returned NaN/inf", exit 1, for tau-max from 1e156 on with every method.
roughcool_cli_test(cool_fig3_tau_max_1e200_refused_not_solver_failure 2 "^roughcool: error: --tau-max: tau-max = 1e\\+200 is out of range: allowed \\(--tau-min, about 5\\.2[0-9]e\\+154\\]: beyond, T\\(tau\\) leaves"
                   cool --eps 0.3 --mu 0.2 --tau-max 1e200 --method cvode-bdf)
roughcool_cli_test(cool_tau_max_below_limit 0 "\n5e\\+154,[0-9.]+e-30[0-9],[0-9.]+e-30[0-9]" cool --tau-max 5e154 --points 3 --mu inf)
roughcool_cli_test(cool_smooth_tau_max_1e300_underflows_T 2 "^roughcool: error: --tau-max: tau-max = 1e\\+300 is out of range: allowed \\(--tau-min, about 2\\.3[0-9]e\\+155\\]"
                   cool --model smooth --tau-max 1e300)
roughcool_cli_test(cool_T0_1e-300_underflows_R 2 "--T0: T0 = 1e-300 is out of range: allowed \\[4.94e-203, inf\\) at these output times.*R\\(tau = 0\\.001\\) = exp\\(-[0-9.]+\\)" cool --T0 1e-300)
roughcool_cli_test(cool_mu_1e-200_underflows_R 2 "--mu: mu = 1e-200 is out of range: allowed 0 or \\[1e-150, inf\\) with R\\(0\\) = 0" cool --mu 1e-200)
# q below 1e-12 is outside the material's range in every command (ratio, mu1, phase, fig5, fig6 ended in exit 1 with
# "could not bracket the maximum of F" at q = 1e-150 and below; cool and fig7 blamed "alpha = inf").
# strtod turns a number beyond the doubles into 0 or inf without a word: "1e-400" was read as eps = 0.
roughcool_cli_test(cool_eps_1e-400_too_small_not_zero 2 "^roughcool: error: --eps: '1e-400' is too small for a double \\(nonzero values start at about 4\\.9e-324\\): write 0 if zero is meant" cool --eps 1e-400)
roughcool_cli_test(cool_R0_1e400_too_large_not_inf 2 "--R0: '1e400' is too large for a double \\(at most about 1\\.8e308\\): write inf if infinity is meant" cool --R0 1e400)
roughcool_cli_test(cool_mu_subnormal_held 2 "--mu: mu = 1e-320 is out of range: allowed 0 or \\[1e-150, inf\\)" cool --mu 1e-320)
roughcool_cli_test(cool_q_1e-200_refused 2 "--q: q = 1e-200 is out of range: allowed \\[1e-12, 2/3\\]" cool --q 1e-200)
roughcool_cli_test(cool_R0_1e50_range 2 "R0 = 1e\\+50 is out of range: allowed \\[0, 1e30 T0\\]" cool --R0 1e50)
roughcool_cli_test(cool_R0_1e30 0 "\n1000000,2\\.6837281385" cool --R0 1e30 --points 5)
roughcool_cli_test(cool_points_1e8_range 2 "points = 100000000 is out of range: allowed an integer in \\[2, 1000000\\]"
                   cool --points 100000000)
# A fixed rk4 step too small to reach the last output within the step budget is refused up front (it ended in
# exit 1 with the integrator's message after 1e7 steps).
roughcool_cli_test(cool_rk4_step_too_small 2 "--rk4-step: rk4-step = 1e-300 is out of range: allowed \\[" cool --method rk4 --rk4-step 1e-300 --points 3)
# A first output time so early that R (made from R(0) = 0 like tau) is below the doubles names that time, not --T0.
roughcool_cli_test(cool_tau_min_1e-320_names_tau_min 2 "--tau-min: tau-min = 1e-320 is out of range: allowed output times >= 3\\.47e-307: with R\\(0\\) = 0"
                   cool --tau-min 1e-320)
roughcool_cli_test(cool_tau_list_1e-320_names_tau 2 "--tau: tau = 1e-320 is out of range: allowed output times >= 3\\.47e-307"
                   cool --tau 1e-320,1)
# "--R0=" is an empty value; "-o=F" would write a file named "=F"; an enum option's empty value lists the names.
roughcool_cli_test(cool_R0_equals_empty_refused 2 "--R0: an empty value is not allowed \\(it is not zero\\)" cool --R0=)
roughcool_cli_test(cool_short_o_equals_refused 2 "-o: write '-o VALUE' or the long form" cool -o=${CMAKE_CURRENT_BINARY_DIR}/cli_cool_o_equals.csv)
add_test(NAME cli_cool_method_empty_lists_names
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 2 "--method: an empty value is not allowed.*cvode-bdf.*rk4" --
                 $<TARGET_FILE:roughcool> cool --method "")
roughcool_plot_test(cool 7 cool --points 7)
# R = 0 at every time (mu = 0, R(0) = 0): nothing of R can be drawn on a log axis; the plot says so, quietly.
roughcool_plot_test(cool_smooth 5 cool --mu 0 --points 5)
# A plot that cannot be written is refused before any work: one line, exit 2.
roughcool_cli_test(plot_missing_directory 2 "--plot: cannot write '/nonexistent-dir/x.png': no directory" cool --plot /nonexistent-dir/x.png)
