find_package(Catch2 2.13 REQUIRED CONFIG)
include(Catch)

# One Catch2 main for all test executables (compiling it once keeps the build short).
add_library(roughcool_catch_main STATIC catch_main.cpp)
target_link_libraries(roughcool_catch_main PUBLIC Catch2::Catch2)
target_compile_features(roughcool_catch_main PUBLIC cxx_std_20)

# roughcool_add_test(NAME SOURCES... LIBS ...): one executable per header under test.
function(roughcool_add_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE roughcool_catch_main ${arg_LIBS})
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  # -w NoTests: a test name that ctest cannot pass to Catch (e.g. one with a ";") fails instead of running nothing.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS -w NoTests PROPERTIES TIMEOUT 300)
endfunction()

roughcool_add_test(test_collision SOURCES test_collision.cpp LIBS roughcool::theory)
roughcool_add_test(test_hcs_quadrature SOURCES test_hcs_quadrature.cpp LIBS roughcool::theory)
roughcool_add_test(test_hcs_rates SOURCES test_hcs_rates.cpp LIBS roughcool::theory)
roughcool_add_test(test_hcs_montecarlo SOURCES test_hcs_montecarlo.cpp LIBS roughcool::theory)
roughcool_add_test(test_asymptotic SOURCES test_asymptotic.cpp LIBS roughcool::theory)
roughcool_add_test(test_phase_boundary SOURCES test_phase_boundary.cpp LIBS roughcool::theory)
roughcool_add_test(test_asymptotic_series SOURCES test_asymptotic_series.cpp LIBS roughcool::theory)

roughcool_add_test(test_integrators SOURCES test_integrators.cpp LIBS roughcool::theory Threads::Threads)
roughcool_add_test(test_cooling SOURCES test_cooling.cpp LIBS roughcool::theory)
roughcool_add_test(test_small_mu SOURCES test_small_mu.cpp LIBS roughcool::theory)
roughcool_add_test(test_diagnostics SOURCES test_diagnostics.cpp LIBS roughcool::compare)
roughcool_add_test(test_report SOURCES test_report.cpp LIBS roughcool::compare)
roughcool_add_test(test_derivation SOURCES test_derivation.cpp LIBS roughcool::compare)

# Packaging: find_package(roughcool) from an installed tree.
add_test(NAME package_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/run.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer ${CMAKE_CURRENT_BINARY_DIR}/package_consumer_work)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "consumer: a_T = .* ok")

# CLI checks: roughcool_cli_test(NAME CODE PATTERN ARGS...) runs `roughcool ARGS...` and expects exit CODE and
# output matching PATTERN (for CODE 2: exactly one line on stderr, nothing on stdout).
function(roughcool_cli_test name code pattern)
  add_test(NAME cli_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh ${code} ${pattern} -- $<TARGET_FILE:roughcool> ${ARGN})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 120)
endfunction()
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/numeric_limits.cmake)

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
roughcool_cli_test(fig7_runs 0 "^mu,tau,T,R" fig7 --points 3 --mu-list 0.1,inf)
roughcool_cli_test(fig7_empty_range 2 "tau-min" fig7 --tau-min 10 --tau-max 1)

# roughcool rates: the three methods run and print what they promise; bad input is one line and exit code 2.
roughcool_cli_test(rates_json 0 "\"dT_dtau\":.*\"dR_dtau\":.*\"dlnT_dtau\":.*\"reduced\":\\{\"a_T\":" rates --json)
roughcool_cli_test(rates_haff 0 "\"a_T\":-0\\.25,\"a_R\":0\\.0" rates --mu 0 --eps 0 --R 3 --json)
roughcool_cli_test(rates_csv 0 "^T,R,alpha,dT_dtau,dR_dtau,dlnT_dtau,a_T,a_R$" rates --R 0.4)
roughcool_cli_test(rates_quadrature 0 "\"method\":\"quadrature\".*\"error_estimate\"" rates --method quadrature --beta-min 0 --json)
roughcool_cli_test(rates_montecarlo 0 "\"seed\":7.*\"std_error\":\\{\"dT_dtau\":" rates --method montecarlo --samples 1000 --seed 7 --json)
# sqrt(1e-300) a_T = 1e-150 * (-0.199): finite although T^{3/2} underflows
roughcool_cli_test(rates_tiny_T 0 "\"dlnT_dtau\":-1\\.[0-9]+e-151" rates --T 1e-300 --json)
roughcool_cli_test(rates_T_zero 2 "T = 0 is out of range: allowed \\(0, inf\\)" rates --T 0)
roughcool_cli_test(rates_T_negative 2 "T = -1 is out of range" rates --T -1)
roughcool_cli_test(rates_T_nan 2 "T = nan is out of range" rates --T nan)
roughcool_cli_test(rates_R_negative 2 "R = -0.5 is out of range: allowed \\[0, inf\\)" rates --R -0.5)
roughcool_cli_test(rates_R_nan 2 "R = nan is out of range" rates --R nan)
roughcool_cli_test(rates_unknown_method 2 "method = simpson is out of range: allowed closed, quadrature or montecarlo" rates --method simpson)
roughcool_cli_test(rates_eps_range 2 "eps = 1.5 is out of range: allowed \\[0, 1\\]" rates --eps 1.5)
roughcool_cli_test(rates_kappa_needs_montecarlo 2 "kappa = 1 is out of range" rates --kappa 1)
roughcool_cli_test(rates_samples_range 2 "samples = 1 is out of range" rates --method montecarlo --samples 1)
# The commands shown in docs/rates.md, exactly as written there.
roughcool_cli_test(docs_rates_closed 0 "\"method\":\"closed\"" rates --R 0.4 --method closed --json)
roughcool_cli_test(docs_rates_quadrature 0 "\"method\":\"quadrature\"" rates --R 0.4 --method quadrature --json)
roughcool_cli_test(docs_rates_montecarlo 0 "\"samples\":1000000,\"seed\":7" rates --R 0.4 --method montecarlo --samples 1000000 --seed 7 --json)
# Phase commands (docs/phase.md): bad input exits with code 2 and one line on stderr.
roughcool_cli_test(phase_ratio_eps_above_1 2 "error:" ratio --eps 1.5 --mu 0.2)
roughcool_cli_test(phase_ratio_beta0_minus_1 2 "error:" ratio --beta0 -1 --mu 0.2)
roughcool_cli_test(phase_ratio_q_too_big 2 "error:" ratio --q 0.7)
roughcool_cli_test(phase_ratio_beta_min_floor 2 "error:" ratio --beta-min 0)
roughcool_cli_test(phase_mu1_eps_negative 2 "error:" mu1 --eps -0.1)
roughcool_cli_test(phase_mu1_beta0_above_1 2 "error:" mu1 --beta0 1.01)
roughcool_cli_test(phase_mu1_q_zero 2 "error:" mu1 --q 0)
roughcool_cli_test(phase_phase_points_1 2 "error:" phase --points 1)
roughcool_cli_test(phase_phase_eps_range_above_1 2 "error:" phase --eps-max 1.2)
roughcool_cli_test(phase_phase_eps_range_below_0 2 "error:" phase --eps-min -0.2)
roughcool_cli_test(phase_phase_eps_range_empty 2 "error:" phase --eps-min 0.6 --eps-max 0.5)
roughcool_cli_test(phase_phase_beta0_bad 2 "error:" phase --beta0 -1.5)
roughcool_cli_test(phase_fig5_x_min_1 2 "error:" fig5 --x-min 1)
roughcool_cli_test(phase_fig6_points_1 2 "error:" fig6 --points 1)
roughcool_cli_test(phase_phase_ok 0 "^eps,mu1,mu2" phase --points 5)
# The commands shown in docs/phase.md, with the key fields of their output.
add_test(NAME "cli: ratio intermediate json" COMMAND roughcool ratio --eps 0.9 --mu 0.15 --beta0 0.5 --json)
set_tests_properties("cli: ratio intermediate json" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"stability\":\\[\"stable\",\"unstable\"\\],\"phase\":\"intermediate\",\"critical_ratio\":[0-9]")
add_test(NAME "cli: ratio mu inf" COMMAND roughcool ratio --eps 0.9 --mu inf --beta0 0.5 --json)
set_tests_properties("cli: ratio mu inf" PROPERTIES PASS_REGULAR_EXPRESSION "\"phase\":\"rough\"")
add_test(NAME "cli: mu1 json" COMMAND roughcool mu1 --eps 0.9 --beta0 0.5 --json)
# Herbst, Huthmann & Zippelius (2000), Fig. 5 caption: mu1 = 0.10237 at eps = 0.9, beta0 = 0.5 (5 digits)
set_tests_properties("cli: mu1 json" PROPERTIES PASS_REGULAR_EXPRESSION "\"mu1\":0\\.10236[5-9]|\"mu1\":0\\.10237[0-4]")
add_test(NAME "cli: fig6 inf marker" COMMAND roughcool fig6 --points 3)
set_tests_properties("cli: fig6 inf marker" PROPERTIES PASS_REGULAR_EXPRESSION "\n0,inf," FAIL_REGULAR_EXPRESSION "nan")
add_test(NAME "cli: fig5" COMMAND roughcool fig5 --points 5)
set_tests_properties("cli: fig5" PROPERTIES PASS_REGULAR_EXPRESSION "x,g\\(mu=" FAIL_REGULAR_EXPRESSION "nan")
roughcool_cli_test(phase_vary_beta0 0 "^beta0,mu1,mu2" phase --vary beta0 --eps 0.9 --points 5)
roughcool_cli_test(phase_vary_beta0_min_bad 2 "error:" phase --vary beta0 --beta0-min -1)
roughcool_cli_test(phase_vary_beta0_range_empty 2 "error:" phase --vary beta0 --beta0-min 0.5 --beta0-max 0.2)
roughcool_cli_test(phase_vary_bad 2 "error:" phase --vary mu)
roughcool_cli_test(phase_fig5_eps_1_default_mu 2 "error:" fig5 --eps 1)

roughcool_add_test(test_simulation SOURCES test_simulation.cpp LIBS roughcool::sim)
roughcool_add_test(test_run SOURCES test_run.cpp LIBS roughcool::sim)
roughcool_add_test(test_snapshot SOURCES test_snapshot.cpp LIBS roughcool::sim)
roughcool_add_test(test_protocol SOURCES test_protocol.cpp LIBS roughcool::sim)
add_test(NAME cli_sim COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_sim
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_sim.cmake)
set_tests_properties(cli_sim PROPERTIES TIMEOUT 300)
roughcool_add_test(test_dsmc SOURCES test_dsmc.cpp LIBS roughcool::sim)
add_test(NAME cli_output COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_output
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_output.cmake)
set_tests_properties(cli_output PROPERTIES TIMEOUT 60)

add_test(NAME cli_dsmc COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_dsmc.cmake)
set_tests_properties(cli_dsmc PROPERTIES TIMEOUT 120)
# roughcool dsmc: bad input is one line and exit code 2.
roughcool_cli_test(dsmc_N_1 2 "N = 1 is out of range" dsmc --N 1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_tau_max_0 2 "tau-max = 0 is out of range" dsmc --tau-max 0 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_replicas_0 2 "replicas = 0 is out of range" dsmc --replicas 0 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_eps_range 2 "eps = 1.5 is out of range" dsmc --eps 1.5 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_R0_negative 2 "R0 = -1 is out of range" dsmc --R0 -1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_cohesion_negative 2 "cohesion = -1 is out of range" dsmc --cohesion -1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_unwritable 2 "output directory" dsmc --tau-max 1 --out /proc/roughcool-cannot-write)

# roughcool report (the quick-start job): runs, and rejects bad input with one line and exit code 2.
roughcool_cli_test(report_short 0 "report fig2: eps=0.9" report --N 500 --dsmc-N 500 --tau-max 1 --replicas 1 --no-plots -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report)
roughcool_cli_test(report_bad_scene 2 "scene = fig99 is out of range" report --scene fig99)
roughcool_cli_test(report_bad_replicas 2 "replicas = 0 is out of range" report --replicas 0 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_bad)
roughcool_cli_test(report_bad_eps 2 "eps = 2 is out of range" report --eps 2)
roughcool_cli_test(derive_fig2 0 "steps agree within their tolerance" derive --samples 100000)
roughcool_cli_test(derive_bad_ratio 2 "ratio = -1 is out of range" derive --ratio -1)
roughcool_cli_test(report_json 0 "\"T_theory\":" report --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots --json -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_json)
roughcool_cli_test(dsmc_json 0 "\"final\":\\[" dsmc --N 200 --tau-max 1 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_json)
roughcool_cli_test(sim_json 0 "\"final\":\\[" sim --N 200 --tau-max 0.5 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_json)

# Counts and seeds are checked on their text: "-1" must not wrap around to 2^64 - 1 (derive --samples -1 hung).
roughcool_cli_test(derive_samples_negative 2 "samples = -1 is out of range" derive --samples -1)
roughcool_cli_test(sim_seed_negative 2 "seed = -1 is out of range" sim --seed -1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_seed)
roughcool_cli_test(report_dsmc_N_negative 2 "dsmc-N = -1 is out of range" report --dsmc-N -1)
roughcool_cli_test(fig5_points_huge 2 "points = 1e8 is out of range" fig5 --points 1e8)
roughcool_cli_test(sim_N_scientific 0 "\"N\":100," sim --N 1e2 --tau-max 0.1 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_N_1e2)
# Smooth spheres: every rotational quantity is exactly 0 - no 0/0 may turn a step into NaN and "NO".
roughcool_cli_test(derive_smooth 0 "steps agree within their tolerance" derive --mu 0 --samples 100000)
roughcool_cli_test(derive_elastic_smooth 0 "steps agree within their tolerance" derive --mu 0 --eps 1 --samples 100000)
roughcool_cli_test(fig6_smooth_zero 0 "^0.5,0,inf" fig6 --mu 0,0.5 --points 3)
roughcool_cli_test(report_smooth_no_nan 0 "spin kurtosis undefined" report --mu 0 --N 400 --dsmc-N 400 --tau-max 0.5 --replicas 1 --no-plots -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_smooth)
roughcool_cli_test(dsmc_tau_max_huge 2 "tau-max = 1e\\+19 is out of range" dsmc --tau-max 1e19 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_huge)
roughcool_cli_test(fig7_no_single_mu 2 "--mu" fig7 --mu 0.5)
roughcool_cli_test(derive_provenance 0 "^samples: 100000$" derive --samples 100000)
