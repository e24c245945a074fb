# CLI tests of `roughcool tail`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
# The paper's Fig. 2 material: the Gaussian theory's bulk is rough, yet a spin above the threshold escapes.
roughcool_cli_test(tail_fig2_escapes 0 "\"escapes\":true,\"reason\":null,\"threshold\":7\\.5[0-9]*,.*\"crossover_time\":[0-9.e+]+,"
  tail --eps 0.9 --mu 0.5 --beta0 0.5 --json)
# Constant beta: the impulse grows with the spin and nothing escapes; no threshold, no crossover, each said why.
roughcool_cli_test(tail_mu_inf_no_escape 0 "\"escapes\":false,\"reason\":\"the tangential impulse.*\"threshold\":null,.*\"crossover_time\":null,\"crossover_reason\":\"no sphere escapes\""
  tail --eps 0.9 --mu inf --beta0 0.5 --json)
# A floor at beta_min = -0.5 restores the spin-proportional impulse (Fig. 2 material).
roughcool_cli_test(tail_floor_no_escape 0 "\"escapes\":false" tail --eps 0.9 --mu 0.5 --beta0 0.5 --beta-min -0.5 --json)
# mu = 0: no torque, no spin: the question has no answer and the output says so.
roughcool_cli_test(tail_mu0_no_spin 0 "\"escapes\":null,\"reason\":\"mu = 0 without a floor: collisions exert no torque"
  tail --eps 0.9 --mu 0 --json)
# Finite samples: too small a sample typically holds no sphere above the threshold (Fig. 8 material).
roughcool_cli_test(tail_fig8_samples 0 "\"n\":10000\\.0,\"expected_escapees\":[0-9.e-]+,\"p_any\":[0-9.e-]+,\"crossover_time\":null,\"reason\":\"a typical sample of this size has no sphere above the threshold\""
  tail --eps 0.87 --mu 0.25 --beta0 0.43 --n 1e4 --json)
# Bad input: one line naming the parameter, exit 2.
roughcool_cli_test(tail_bad_eps 2 "eps = 1.5 is out of range" tail --eps 1.5)
roughcool_cli_test(tail_bad_n 2 "--n: n = 0 is out of range: allowed \\[1, 1e15\\]" tail --n 0)
roughcool_cli_test(tail_bad_spin 2 "spin = -1 is out of range" tail --spin -1)
roughcool_cli_test(tail_empty_n 2 "--n" tail --n 1e4,,1e5)
# docs/tail.md: every command in it is run and every line shown below it must be in its output.
add_test(NAME cli_tail_doc_current
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/doc_console.sh $<TARGET_FILE:roughcool> ${PROJECT_SOURCE_DIR}/docs/tail.md)
set_tests_properties(cli_tail_doc_current PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "all [0-9]+ commands print")
# The intermediate phase approaches its stable ratio only algebraically (near the fold): still a bulk to escape from.
roughcool_cli_test(tail_intermediate_phase 0 "\"escapes\":true,.*\"hcs\":\\{\"k\":0\\.62087726" tail --eps 0.9 --mu 0.12 --beta0 0.5 --n 1e6 --json)
# Smooth phase: the bulk's own rotation outlasts translation, so "escape" has no meaning; said so.
roughcool_cli_test(tail_smooth_phase 0 "\"escapes\":null,\"reason\":\"the bulk reaches no stationary R/T" tail --eps 0.9 --mu 1e-6 --beta0 0.5 --json)
# A bulk that does not cool (eps = 1, beta0 = 1, mu = inf conserves energy).
roughcool_cli_test(tail_no_cooling 0 "\"escapes\":null,\"reason\":\"the bulk does not cool" tail --eps 1 --mu inf --beta0 1 --json)
# The tail theory against DSMC (docs/tail.md, Sec. 7; the tables there are this script at 1e5 x 8 and 1e6 x 4 to
# tau = 1e6): here 20000 x 2 replicas to tau = 1e4 (about 5 s). The floor beta_min = -0.5, where the theory predicts
# no escape, must show no fast spinner in any snapshot.
add_test(NAME cli_tail_escape_dsmc
  COMMAND env FLOOR_MUST_BE_EMPTY=1 bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/escape_dsmc.sh $<TARGET_FILE:roughcool> 20000 2 100,1000,10000
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_tail_escape_dsmc PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "escape_dsmc: done")
# The refusal of a tiny mu named an R(0) the tail command does not take.
roughcool_cli_test(tail_tiny_mu_in_its_terms 2 "--mu: mu = 1e-300 is out of range: allowed 0 or \\[1e-150, inf\\): the bulk's cooling state, reached from R = 0" tail --mu 1e-300)
