# CLI tests of `roughcool report`.
# Included from tests/CMakeLists.txt this file registers the tests (roughcool_cli_test is defined there); run as
# `cmake -DEXE=... -DWORK=... -P` it is the scripted test below: the density readings of docs/compare.md.
if(NOT CMAKE_SCRIPT_MODE_FILE)
# roughcool report (the quick-start job): runs, and rejects bad input with one line and exit code 2.
roughcool_cli_test(report_short 0 "report fig2: eps=0.9" report --N 500 --dsmc-N 500 --tau-max 1 --replicas 1 --no-plots --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report)
# A directory holding an earlier report is refused (as sim and dsmc refuse another run's files); --force replaces it.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cli_report_earlier)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/cli_report_earlier/report.md "an earlier report\n")
roughcool_cli_test(report_earlier_report_refused 2 "holds an earlier report \\(report.md\\).*\\(--force, or another --out\\)" report --N 400 --dsmc-N 0 --tau-max 0.5 --replicas 1 --no-plots -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_earlier)
roughcool_cli_test(report_bad_scene 2 "scene = fig99 is out of range" report --scene fig99)
roughcool_cli_test(report_bad_replicas 2 "replicas = 0 is out of range" report --replicas 0 --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_bad)
roughcool_cli_test(report_bad_eps 2 "eps = 2 is out of range" report --eps 2)
roughcool_cli_test(report_json 0 "\"T_theory\":" report --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots --json --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_json)
roughcool_cli_test(report_dsmc_N_negative 2 "dsmc-N = -1 is out of range" report --dsmc-N -1)
roughcool_cli_test(report_smooth_no_nan 0 "spin kurtosis undefined" report --mu 0 --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_smooth)
# --bins 1e8 ran out of time filling empty bins: refused above the documented limit.
roughcool_cli_test(report_bins_above_limit_refused 2 "--bins: bins = 1e8 is out of range: allowed an integer in \\[1, 10000\\]" report --bins 1e8 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_bins)
# --scene fig8 --eps 0.5 was titled "fig8": the title says what was changed.
roughcool_cli_file_test(report_scene_override_in_title ${CMAKE_CURRENT_BINARY_DIR}/cli_report_override/report.md
                        "^# roughcool report: fig8 with eps = 0\\.5$"
                        report --scene fig8 --eps 0.5 --N 400 --dsmc-N 0 --tau-max 0.2 --replicas 1 --no-plots
                        -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_override)
# One replica printed "± 0": there is no error bar with one replica, and the report says so.
roughcool_cli_file_test(report_one_replica_no_error_bar ${CMAKE_CURRENT_BINARY_DIR}/cli_report_one/report.md
                        "One replica: no error bar"
                        report --N 400 --dsmc-N 0 --tau-max 0.2 --replicas 1 --no-plots
                        -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_one)
# gnuplot's warnings (here: the empty ln|omega| histogram of smooth spheres) leaked to stderr.
add_test(NAME cli_report_gnuplot_warnings_not_on_stderr
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 0 "wrote" --no-stderr -- $<TARGET_FILE:roughcool>
          report --mu 0 --N 400 --dsmc-N 0 --tau-max 0.2 --replicas 1 --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_gnuplot
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# One replica has no standard error: JSON null and empty CSV cells, never a 0 that reads as an exact value.
roughcool_cli_test(report_one_replica_se_null 0 "\"T_se\":null,.*\"R_se\":null" report --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots --json --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_se_null)
roughcool_cli_file_test(report_one_replica_csv_se_empty ${CMAKE_CURRENT_BINARY_DIR}/cli_report_se_csv/comparison.csv "\n0\\.5,[^,]+,,[^,]+,,"
                        report --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_se_csv)
# Without DSMC (--dsmc-N 0) its columns are empty and its ratios "-", never a measured-looking 0.
roughcool_cli_file_test(report_no_dsmc_csv_empty ${CMAKE_CURRENT_BINARY_DIR}/cli_report_no_dsmc/comparison.csv "\n0\\.5,([^,]+,){6},,,,\n"
                        report --N 400 --dsmc-N 0 --tau-max 0.5 --replicas 2 --no-plots --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_no_dsmc)
# With --force, a report into the directory of an earlier one replaces all of it: no plot of the earlier report stays beside a
# report made without plots (the test writes a stale plot first, through a first report).
add_test(NAME cli_report_replaces_earlier
  COMMAND bash -c "set -e; d=cli_report_replace; rm -rf $d; mkdir -p $d; echo stale > $d/cooling.png; echo keep > $d/notes.txt; \
    $<TARGET_FILE:roughcool> report --N 400 --dsmc-N 0 --tau-max 0.5 --replicas 1 --no-plots --force -o $d >/dev/null; \
    test ! -e $d/cooling.png && test -e $d/notes.txt && test -e $d/report.md"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# Refused input never costs an earlier report: every option is checked before its files are replaced.
add_test(NAME cli_report_refused_keeps_earlier
  COMMAND bash -c "set -e; d=cli_report_refused; rm -rf $d; mkdir -p $d; echo earlier > $d/report.md; \
    ! $<TARGET_FILE:roughcool> report --N 100 --tau-max 1e30 -o $d 2>/dev/null; \
    ! $<TARGET_FILE:roughcool> report --N 100 --tau-max 1 --dsmc-N 1000000000 -o $d 2>/dev/null; \
    grep -q earlier $d/report.md && test ! -e $d/sim"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
roughcool_cli_test(report_dsmc_N_names_its_flag 2 "^roughcool: error: --dsmc-N: dsmc-N = " report --N 100 --tau-max 1 --dsmc-N 1000000000 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_dsmc_N)
# The report runs roughcool analyze on the final snapshot of every replica: medians, spreads and counts in its JSON
# (and report.md).
roughcool_cli_test(report_analyzes_its_snapshots 0 "\"snapshots\":{\"replicas\":2,\"flow_energy_fraction_median\":[-0-9.e]+,\"flow_energy_fraction_spread\":[0-9.e-]+,\"homogeneous_replicas\":[0-2],\"fast_spinner_share_median\":[0-9.e-]+,\"fast_spinner_share_spread\":[0-9.e-]+,\"lognormal_consistent_replicas\":[0-2],\"spin_replicas\":2}"
                   report --N 400 --dsmc-N 0 --tau-max 3 --replicas 2 --no-plots --json
                   --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_snapshots)
# The paper's density has two readings; both run by name, and a packing fraction given twice is refused.
roughcool_cli_test(report_paper_density_radius 0 "\"phi\":0\\.101,\"phi_reading\":\"the paper's rho = 0\\.101 read with a the radius \\(paper density 'radius', phi = rho\\)\""
                   report --paper-density radius --N 400 --dsmc-N 0 --tau-max 0.2 --replicas 1 --no-plots --json
                   --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_radius)
roughcool_cli_test(report_paper_density_default_diameter 0 "\"phi\":0\\.012625,\"phi_reading\":\"the paper's rho = 0\\.101 read with a the diameter"
                   report --N 400 --dsmc-N 0 --tau-max 0.2 --replicas 1 --no-plots --json
                   --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_diameter)
roughcool_cli_test(report_phi_and_paper_density_refused 2 "--phi and --paper-density both set the packing fraction"
                   report --phi 0.05 --paper-density radius -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_both)
add_test(NAME cli_report_paper_density_evidence
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_report_density
                 -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(cli_report_paper_density_evidence PROPERTIES TIMEOUT 300)
roughcool_cli_test(report_threads_1e9_range 2 "--threads: threads = 1e9 is out of range: allowed an integer in \\[0, 1024\\]"
                   report --threads 1e9 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_report_threads_1e9)
# The report's ln|omega| histogram: counts on a log axis (a linear density axis hides the fast spinners).
roughcool_cli_file_test(plot_report_histogram_log_counts cli_plot_report/spin_histogram.gp "set logscale y"
                        report --N 400 --dsmc-N 0 --tau-max 0.2 --replicas 1 --no-plots --force -o cli_plot_report)
# Hours of work (1000 replicas) are said before they start (killed after 5 s: only the first line matters).
add_test(NAME cli_report_announces_a_long_run
  COMMAND bash -c "timeout -s KILL 5 $<TARGET_FILE:roughcool> report --replicas 1000 --no-plots --force -o cli_report_long 2>&1 >/dev/null | head -1"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_report_announces_a_long_run PROPERTIES PASS_REGULAR_EXPRESSION
  "^report: about [0-9.e+]+ event-driven and [0-9.e+]+ DSMC collisions \\(by Eq. \\(18\\)\\), at 1e\\+06 and 4e\\+06 collisions per second on (one core|each of [0-9]+ cores): some [0-9.]+ (min|h)")
return()
endif()

# docs/compare.md, "The paper's density": the Fig. 3 scene with both readings, as the page shows the commands. The
# reference is the theory (Eq. 18) that the paper's Fig. 3 reports agreement with: read with a the diameter the
# simulation follows it within a few standard errors; read as the radius its temperature is several times higher.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(reading radius diameter)
  execute_process(COMMAND ${EXE} report --scene fig3 --paper-density ${reading} --replicas 2 --dsmc-N 0 --no-plots
                          --json -o fig3-${reading}
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "report --paper-density ${reading} failed (${rc}): ${err}")
  endif()
  string(JSON T_sim GET "${out}" T_sim)
  string(JSON T_se GET "${out}" T_se)
  string(JSON T_theory GET "${out}" T_theory)
  # CMake has no floating-point arithmetic: compare with a small awk program.
  execute_process(COMMAND awk "BEGIN { r = ${T_sim} / ${T_theory}; s = ${T_se} / ${T_theory}; printf \"%.4f %.4f\", r, s }"
                  OUTPUT_VARIABLE ratio_se)
  separate_arguments(ratio_se)
  list(GET ratio_se 0 ratio)
  list(GET ratio_se 1 se)
  message(STATUS "${reading}: T_MD/T_theory = ${ratio} +- ${se} at tau = 1e4")
  if(reading STREQUAL "radius")
    execute_process(COMMAND awk "BEGIN { exit !(${ratio} > 2) }" RESULT_VARIABLE far)
    if(NOT far EQUAL 0)
      message(FATAL_ERROR "read as the radius the Fig. 3 scene's T_MD/T_theory is ${ratio}, not several times 1")
    endif()
  else()
    execute_process(COMMAND awk "BEGIN { d = ${ratio} - 1; if (d < 0) d = -d; exit !(d < 4 * ${se} + 0.01) }"
                    RESULT_VARIABLE near)
    if(NOT near EQUAL 0)
      message(FATAL_ERROR "read with a the diameter the Fig. 3 scene's T_MD/T_theory is ${ratio} +- ${se}, not 1")
    endif()
  endif()
endforeach()
