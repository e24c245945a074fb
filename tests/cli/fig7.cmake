# CLI tests of `roughcool fig7`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
roughcool_cli_test(fig7_runs 0 "^mu,tau,T,R" fig7 --points 3 --mu-list 0.1,inf)
roughcool_cli_test(fig7_empty_range 2 "tau-min" fig7 --tau-min 10 --tau-max 1)
roughcool_cli_test(fig7_no_single_mu 2 "--mu" fig7 --mu 0.5)
# An empty value was read as 0 (exit 0): it must be refused, naming the option.
roughcool_cli_test(fig7_empty_mu_list_refused 2 "--mu-list: an empty value is not allowed" fig7 --mu-list <empty>)
# rtol was [1e-15, 0.5] here and (0, 1) in the library: the library's range is the one.
roughcool_cli_test(fig7_rtol_range_is_the_library_one 2 "--rtol: rtol = 1 is out of range: allowed \\[1e-13, 0.5\\]" fig7 --rtol 1 --points 3)
# A trailing comma left an empty item that was dropped silently.
roughcool_cli_test(fig7_trailing_comma_refused 2 "--mu-list: an empty item in the list '0\\.1,0\\.2,' is not allowed" fig7 --mu-list 0.1,0.2,)
roughcool_cli_test(fig7_mu_list_negative_zero_item 0 "mu" fig7 --mu-list=0.1,-0 --points 2)
# One block per mu, the time grid in each.
roughcool_plot_test(fig7 5,5,5 fig7 --mu-list 0.05,0.5,inf --points 5)
# A time beyond the doubles is --tau-max's to bring down, not an internal "tau = 5.2e156".
roughcool_cli_test(fig7_tau_max_1e200_names_tau_max 2 "^roughcool: error: --tau-max: tau-max = 1e\\+200 is out of range: allowed \\(--tau-min, about" fig7 --tau-max 1e200)
