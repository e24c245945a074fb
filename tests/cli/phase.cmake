# CLI tests of `roughcool phase`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
roughcool_cli_test(phase_phase_points_1 2 "error:" phase --points 1)
roughcool_cli_test(phase_phase_eps_range_above_1 2 "error:" phase --eps-max 1.2)
roughcool_cli_test(phase_phase_eps_range_below_0 2 "error:" phase --eps-min -0.2)
roughcool_cli_test(phase_phase_eps_range_empty 2 "error:" phase --eps-min 0.6 --eps-max 0.5)
roughcool_cli_test(phase_phase_beta0_bad 2 "error:" phase --beta0 -1.5)
roughcool_cli_test(phase_phase_ok 0 "^eps,mu1,mu2" phase --points 5)
roughcool_cli_test(phase_vary_beta0 0 "^beta0,mu1,mu2" phase --vary beta0 --eps 0.9 --points 5)
roughcool_cli_test(phase_vary_beta0_min_bad 2 "error:" phase --vary beta0 --beta0-min -1)
roughcool_cli_test(phase_vary_beta0_range_empty 2 "error:" phase --vary beta0 --beta0-min 0.5 --beta0-max 0.2)
roughcool_cli_test(phase_vary_bad 2 "error:" phase --vary mu)
# --vary eps --eps 0.5 ignored --eps: an option of the other mode is refused, naming both.
roughcool_cli_test(phase_eps_with_vary_eps_refused 2 "--eps is used with --vary beta0 only, not with --vary eps" phase --vary eps --eps 0.5)
roughcool_cli_test(phase_beta0_with_vary_beta0_refused 2 "--beta0 is used with --vary eps only, not with --vary beta0" phase --vary beta0 --beta0 0.2)
# The second block: the paper's simulated scenes at beta0 = 0.5 (Figs. 2 and 3), marked in its Fig. 4.
roughcool_plot_test(phase 9,2 phase --points 9)
roughcool_plot_test(phase_beta0 6 phase --vary beta0 --eps 0.9 --points 6)
# Without gnuplot on the PATH: one line that says what to install, exit 2.
add_test(NAME cli_plot_without_gnuplot
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 2 "--plot needs gnuplot, which is not installed" --
          env PATH=/nonexistent $<TARGET_FILE:roughcool> phase --plot x.png
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# --escape: the tail theory at the rough-phase points (mu = 0.6 and 1.2 above mu2 at eps = 0.6, 1.2 at 0.2 and 0.4,
# and mu = inf at each). The mu = inf rows (constant beta) do not escape; the columns are those docs/phase.md names.
roughcool_cli_test(phase_escape_columns 0 "^eps,mu1,mu2,mu,escapes,threshold,escape_fraction,expected_escapees,crossover_tau_N,crossover_tau_infinite,intermediate_asymptote"
                   phase --escape --points 3 --eps-min 0.2 --eps-max 0.6 --mu-points 2 --mu-max 1.2)
roughcool_cli_test(phase_escape_mu_inf_does_not_escape 0 "^0.6,[0-9.e+-]+,0.5,inf,0,inf,0,0,inf,inf,0$"
                   phase --escape --points 3 --eps-min 0.2 --eps-max 0.6 --mu-points 2 --mu-max 1.2)
# At (0.6, 0.6) a typical sample of 1e6 overtakes its bulk at a finite time (checked by direct integration in
# test_tagged_spinner); with N = 1e4 it holds no escapee.
roughcool_cli_test(phase_escape_intermediate_asymptote_row 0 "^0.6,[0-9.e+-]+,0.5,0.6,1,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,1$"
                   phase --escape --points 3 --eps-min 0.2 --eps-max 0.6 --mu-points 2 --mu-max 1.2 --N 1e6)
roughcool_cli_test(phase_escape_small_sample_row 0 "^0.6,[0-9.e+-]+,0.5,0.6,1,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,inf,[0-9.e+-]+,0$"
                   phase --escape --points 2 --eps-min 0.2 --eps-max 0.6 --mu-points 2 --mu-max 1.2 --N 1e4)
roughcool_cli_test(phase_escape_N_zero 2 "--N: N = 0 is out of range: allowed \\[1, 1e15\\]" phase --escape --N 0)
roughcool_cli_test(phase_escape_N_large 2 "--N" phase --escape --N 1e16)
roughcool_cli_test(phase_escape_mu_max_zero 2 "--mu-max" phase --escape --mu-max 0)
roughcool_cli_test(phase_escape_mu_max_inf 2 "--mu-max" phase --escape --mu-max inf)
roughcool_cli_test(phase_escape_mu_points_zero 2 "--mu-points" phase --escape --mu-points 0)
roughcool_cli_test(phase_N_without_escape 2 "--N is used with --escape only" phase --N 1e6)
roughcool_cli_test(phase_mu_points_without_escape 2 "--mu-points is used with --escape only" phase --mu-points 4)
# Blocks: the lines (3 points), the Fig. 3 scene, the one point whose typical sample of 1e6 overtakes its bulk, the
# three that escape without an escapee in such a sample.
roughcool_plot_test(phase_escape 3,1,1,3 phase --escape --points 3 --eps-min 0.2 --eps-max 0.6 --mu-points 2 --mu-max 1.2)
# The console block of docs/phase.md prints what the program prints now.
add_test(NAME cli_phase_doc_commands
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/doc_console.sh $<TARGET_FILE:roughcool> ${PROJECT_SOURCE_DIR}/docs/phase.md
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The default --escape grid (786 points of the tail theory) takes minutes: it says so first (killed after 5 s).
add_test(NAME cli_phase_escape_announces_its_cost
  COMMAND bash -c "timeout -s KILL 5 $<TARGET_FILE:roughcool> phase --escape 2>&1 >/dev/null | head -1"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_phase_escape_announces_its_cost PROPERTIES PASS_REGULAR_EXPRESSION
  "^phase: --escape: the tail theory at 786 points, about 0\\.25 s of processor time each, on ([0-9]+ cores|one core): some [0-9]+ min")
