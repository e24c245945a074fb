# CLI tests of `roughcool ratio`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
# Phase commands (docs/phase.md): bad input exits with code 2 and one line on stderr.
roughcool_cli_test(phase_ratio_eps_above_1 2 "error:" ratio --eps 1.5 --mu 0.2)
roughcool_cli_test(phase_ratio_beta0_minus_1 2 "error:" ratio --beta0 -1 --mu 0.2)
roughcool_cli_test(phase_ratio_q_too_big 2 "error:" ratio --q 0.7)
roughcool_cli_test(phase_ratio_beta_min_floor 2 "error:" ratio --beta-min 0)
# The commands shown in docs/phase.md, with the key fields of their output.
add_test(NAME "cli: ratio intermediate json" COMMAND roughcool ratio --eps 0.9 --mu 0.15 --beta0 0.5 --json)
set_tests_properties("cli: ratio intermediate json" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"stability\":\\[\"stable\",\"unstable\"\\],\"phase\":\"intermediate\",\"critical_ratio\":[0-9]")
add_test(NAME "cli: ratio mu inf" COMMAND roughcool ratio --eps 0.9 --mu inf --beta0 0.5 --json)
set_tests_properties("cli: ratio mu inf" PROPERTIES PASS_REGULAR_EXPRESSION "\"phase\":\"rough\"")
# An empty value was read as 0 (exit 0): it must be refused, naming the option.
roughcool_cli_test(ratio_empty_eps_refused 2 "--eps: an empty value is not allowed.* expected: .*in \\[0, 1\\]" ratio --eps <empty>)
roughcool_cli_test(ratio_empty_mu_refused 2 "--mu: an empty value is not allowed" ratio --mu <empty>)
roughcool_cli_test(ratio_empty_beta0_refused 2 "--beta0: an empty value is not allowed" ratio --beta0 <empty>)
