# CLI tests of `roughcool report`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
# roughcool report (the quick-start job): runs, and rejects bad input with one line and exit code 2.
roughcool_cli_test(report_short 0 "report fig2: eps=0.9" report --N 500 --dsmc-N 500 --tau-max 1 --replicas 1 --no-plots -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report)
roughcool_cli_test(report_bad_scene 2 "scene = fig99 is out of range" report --scene fig99)
roughcool_cli_test(report_bad_replicas 2 "replicas = 0 is out of range" report --replicas 0 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_bad)
roughcool_cli_test(report_bad_eps 2 "eps = 2 is out of range" report --eps 2)
roughcool_cli_test(report_json 0 "\"T_theory\":" report --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots --json -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_json)
roughcool_cli_test(report_dsmc_N_negative 2 "dsmc-N = -1 is out of range" report --dsmc-N -1)
roughcool_cli_test(report_smooth_no_nan 0 "spin kurtosis undefined" report --mu 0 --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_smooth)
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
          report --mu 0 --N 400 --dsmc-N 0 --tau-max 0.2 --replicas 1 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_gnuplot
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# One replica has no standard error: JSON null and empty CSV cells, never a 0 that reads as an exact value.
roughcool_cli_test(report_one_replica_se_null 0 "\"T_se\":null,.*\"R_se\":null" report --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots --json -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_se_null)
roughcool_cli_file_test(report_one_replica_csv_se_empty ${CMAKE_CURRENT_BINARY_DIR}/cli_report_se_csv/comparison.csv "\n0\\.5,[^,]+,,[^,]+,,"
                        report --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_se_csv)
# Without DSMC (--dsmc-N 0) its columns are empty and its ratios "-", never a measured-looking 0.
roughcool_cli_file_test(report_no_dsmc_csv_empty ${CMAKE_CURRENT_BINARY_DIR}/cli_report_no_dsmc/comparison.csv "\n0\\.5,([^,]+,){6},,,,\n"
                        report --N 400 --dsmc-N 0 --tau-max 0.5 --replicas 2 --no-plots -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_no_dsmc)
# A report into the directory of an earlier one replaces all of it: no plot of the earlier report stays beside a
# report made without plots (the test writes a stale plot first, through a first report).
add_test(NAME cli_report_replaces_earlier
  COMMAND bash -c "set -e; d=cli_report_replace; rm -rf $d; mkdir -p $d; echo stale > $d/cooling.png; echo keep > $d/notes.txt; \
    $<TARGET_FILE:roughcool> report --N 400 --dsmc-N 0 --tau-max 0.5 --replicas 1 --no-plots -o $d >/dev/null; \
    test ! -e $d/cooling.png && test -e $d/notes.txt && test -e $d/report.md"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# Refused input never costs an earlier report: every option is checked before its files are replaced.
add_test(NAME cli_report_refused_keeps_earlier
  COMMAND bash -c "set -e; d=cli_report_refused; rm -rf $d; mkdir -p $d; echo earlier > $d/report.md; \
    ! $<TARGET_FILE:roughcool> report --N 100 --tau-max 1e30 -o $d 2>/dev/null; \
    ! $<TARGET_FILE:roughcool> report --N 100 --tau-max 1 --dsmc-N 1000000000 -o $d 2>/dev/null; \
    grep -q earlier $d/report.md && test ! -e $d/sim"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
roughcool_cli_test(report_dsmc_N_names_its_flag 2 "^roughcool: error: --dsmc-N: dsmc_N = " report --N 100 --tau-max 1 --dsmc-N 1000000000 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_dsmc_N)
