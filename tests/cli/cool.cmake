# CLI tests of `roughcool cool`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
# roughcool cool / fig7: bad input is one line and exit code 2; good input writes the table.
roughcool_cli_test(cool_default 0 "^tau,T,R,R_over_T" cool --points 3)
roughcool_cli_test(cool_records_metadata 0 "# method: gsl-rk8pd" cool --points 3)
roughcool_cli_test(cool_json 0 "\"columns\":\\[\"tau\",\"T\",\"R\",\"R_over_T\"\\]" cool --points 3 --json)
roughcool_cli_test(cool_eps_range 2 "eps = 1.5 is out of range: allowed \\[0, 1\\]" cool --eps 1.5)
roughcool_cli_test(cool_beta0_range 2 "beta0 = -1 is out of range" cool --beta0 -1)
roughcool_cli_test(cool_mu_negative 2 "mu = -0.1 is out of range" cool --mu -0.1)
roughcool_cli_test(cool_mu_nan 2 "mu = nan is out of range" cool --mu nan)
roughcool_cli_test(cool_q_range 2 "q = 0.9 is out of range: allowed \\(0, 2/3\\]" cool --q 0.9)
roughcool_cli_test(cool_beta_min_range 2 "beta_min = 0.7 is out of range: allowed \\[-1, beta0\\]" cool --beta-min 0.7)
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
roughcool_cli_test(cool_rtol_range_is_the_library_one 2 "--rtol: rtol = 1 is out of range: allowed \\(0, 1\\)" cool --rtol 1)
# An empty item in --tau (also in the --tau=LIST form) was dropped silently.
roughcool_cli_test(cool_tau_empty_list_item_refused 2 "--tau: an empty item in the list '1,,2' is not allowed" cool --tau=1,,2)
