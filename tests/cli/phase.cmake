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
