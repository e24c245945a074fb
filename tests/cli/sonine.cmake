# CLI tests of `roughcool sonine`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
# The paper's Fig. 2 material: a stationary state with small cumulants; the closure holds.
roughcool_cli_test(sonine_fig2 0 "\"theta\":0\\.74833466[0-9]*,\"a20\":-0\\.0102243[0-9]*,\"a02\":0\\.126231[0-9]*,\"a11\":0\\.0463718[0-9]*,\"reason\":null,\"closure_breaks\":false,\"closure_reason\":null,\"gaussian_theta\":0\\.7653252[0-9]*,"
  sonine --eps 0.9 --mu 0.5 --beta0 0.5 --json)
# Provenance: the material, model, method and tolerance are in the output.
roughcool_cli_test(sonine_provenance 0 "\"command\":\"sonine\",\"eps\":0\\.9,\"mu\":\"inf\",\"beta0\":0\\.5,.*\"model\":\"first Sonine.*\"rel_tol\":1e-12,"
  sonine --eps 0.9 --mu inf --beta0 0.5 --json)
# mu = 0: no torque, no spin: theta, a02, a11 are null and the output says why; a20 is the smooth-sphere value.
roughcool_cli_test(sonine_mu0_no_spin 0 "\"theta\":null,\"a20\":-0\\.01456039[0-9]*,\"a02\":null,\"a11\":null,\"reason\":\"no spin"
  sonine --eps 0.9 --mu 0 --json)
# Intermediate phase near the fold: the only stationary solution repels; no state, and the closure breaks.
roughcool_cli_test(sonine_unstable 0 "\"theta\":null,.*\"reason\":\"no stable stationary state.*\"closure_breaks\":true"
  sonine --eps 0.9 --mu 0.12 --beta0 0.5 --json)
# Strong dissipation: a stationary state whose a02 exceeds the bound: the output says the closure breaks.
roughcool_cli_test(sonine_cumulant_bound 0 "\"closure_breaks\":true,\"closure_reason\":\"\\|a02\\| = 1\\.28 > 1"
  sonine --eps 0.5 --mu inf --beta0 0 --json)
# Trajectories: CSV with the columns, from the time options.
roughcool_cli_test(sonine_trajectory 0 "^10000,2\\.657559[0-9]*e-06,"
  sonine --eps 0.9 --mu 0.5 --beta0 0.5 --tau-max 1e4 --points 5)
# Bad input: one line naming the option and its range, exit 2.
roughcool_cli_test(sonine_bad_eps 2 "--eps: eps = 1\\.5 is out of range: allowed \\[0, 1\\]" sonine --eps 1.5)
roughcool_cli_test(sonine_bad_tol 2 "--rel-tol: rel-tol = 0 is out of range: allowed \\[1e-14, 1e-2\\]" sonine --rel-tol 0)
roughcool_cli_test(sonine_bad_r0 2 "--R0: R0 = 0 is out of range: allowed \\(0, 1e6\\]" sonine --R0 0 --tau-max 10)
roughcool_cli_test(sonine_bad_mu 2 "--mu" sonine --mu -1)
# docs/sonine.md: every command in it is run and every line shown below it must be in its output.
add_test(NAME cli_sonine_doc_current
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/doc_console.sh $<TARGET_FILE:roughcool> ${PROJECT_SOURCE_DIR}/docs/sonine.md)
set_tests_properties(cli_sonine_doc_current PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "all [0-9]+ commands print")
# DSMC against the Sonine theory at six states (docs/sonine.md, Sec. 7; the table there is this script at
# N = 100000 x 8 replicas); here 20000 x 2 replicas, about 10 s.
add_test(NAME cli_sonine_dsmc
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sonine_dsmc.sh $<TARGET_FILE:roughcool> 20000 2
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_sonine_dsmc PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "closer to DSMC than the Gaussian one at all 6 states")
# The three cheapest of those states (constant beta0 = 0.5 and -0.5, and Coulomb friction with a floor) at 30000 x 4
# replicas: the Sonine values within 4 DSMC standard errors plus the first Sonine approximation's truncation
# allowance, and a02 resolved from the Gaussian 0 (about 8 s of CPU).
add_test(NAME cli_sonine_dsmc_standard_errors
  COMMAND env SE_TOLERANCE=1 SONINE_DSMC_OUT=sonine_dsmc_se bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sonine_dsmc.sh
          $<TARGET_FILE:roughcool> 30000 4 "0.9 inf 0.5 -1" "0.9 inf -0.5 -1" "0.8 1.0 0.2 -0.3"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_sonine_dsmc_standard_errors PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "within 4 standard errors plus the truncation allowance")
# A trajectory whose cumulant runs away stops and says so in its metadata.
roughcool_cli_test(sonine_trajectory_breaks 0 "# closure: a cumulant reached [0-9.]+, beyond 1: the closure breaks"
  sonine --eps 0.9 --mu 0.12 --beta0 0.5 --tau-max 1e4 --points 5)
roughcool_cli_test(sonine_trajectory_json 0 "\"columns\":\\[\"tau\",\"T\",\"R\",\"a20\",\"a02\",\"a11\"\\]"
  sonine --eps 0.9 --mu inf --beta0 0.5 --tau-max 10 --points 3 --json)
# q = 1e-12 (inside the material's range) ran for minutes and q = 1e-4 failed late on the quadrature's tolerance:
# refused up front with the range the Sonine theory resolves.
roughcool_cli_test(sonine_tiny_q_refused 2 "--q: q = 1e-12 is out of range: allowed \\[1e-3, 2/3\\] for the Sonine theory" sonine --q 1e-12)
roughcool_cli_test(sonine_q_1e-4_refused 2 "--q: q = 0.0001 is out of range: allowed \\[1e-3, 2/3\\]" sonine --q 1e-4 --R0 1)
roughcool_cli_test(sonine_q_1e-3_runs 0 "a20" sonine --q 1e-3)
# --tau-max 1e300 was refused naming no option and quoting a point inside the grid (tau = 1412537544622.7554).
roughcool_cli_test(sonine_tau_max_range 2 "--tau-max: tau-max = 1e\\+300 is out of range: allowed \\(--tau-min, 1e12\\]" sonine --tau-max 1e300)
# The help states the ranges the command accepts, not the material's wider ones.
roughcool_cli_test(sonine_help_states_its_q_range 0 "--q FLOAT=0\\.4 +reduced moment of inertia q = 4I/\\(m a\\^2\\), in \\[1e-3, 2/3\\]" sonine --help)
roughcool_cli_test(sonine_help_states_tau_max_limit 0 "> tau-min, at most 1e12" sonine --help)
