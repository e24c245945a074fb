# CLI tests of `roughcool dsmc`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
# roughcool dsmc: bad input is one line and exit code 2.
roughcool_cli_test(dsmc_N_1 2 "N = 1 is out of range" dsmc --N 1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_tau_max_0 2 "tau-max = 0 is out of range" dsmc --tau-max 0 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_replicas_0 2 "replicas = 0 is out of range" dsmc --replicas 0 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_eps_range 2 "eps = 1.5 is out of range" dsmc --eps 1.5 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_R0_negative 2 "R0 = -1 is out of range" dsmc --R0 -1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_cohesion_negative 2 "cohesion = -1 is out of range" dsmc --cohesion -1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_unwritable 2 "output directory" dsmc --tau-max 1 --out /proc/roughcool-cannot-write)
roughcool_cli_test(dsmc_json 0 "\"final\":\\[" dsmc --N 200 --tau-max 1 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_json)
roughcool_cli_test(dsmc_tau_max_huge 2 "tau-max = 1e\\+19 is out of range" dsmc --tau-max 1e19 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_huge)
# An empty value was read as 0 (exit 0): it must be refused, naming the option.
roughcool_cli_test(dsmc_empty_eps_refused 2 "--eps: an empty value is not allowed" dsmc --eps <empty> --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_empty_mu_refused 2 "--mu: an empty value is not allowed" dsmc --mu <empty> --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_empty_beta0_refused 2 "--beta0: an empty value is not allowed" dsmc --beta0 <empty> --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
# An output directory that cannot be made was reported without the operating system's reason.
roughcool_cli_test(dsmc_output_directory_names_reason 2 "cannot create output directory '/proc/roughcool-cannot-write': [A-Z][a-z]" dsmc --tau-max 1 --out /proc/roughcool-cannot-write)
# The same work estimate holds for DSMC, for all replicas together.
roughcool_cli_test(dsmc_elastic_cost_refused 2 "tau-max = 1e\\+18 is out of range: allowed \\(0, 1\\.33e\\+11\\] for 100 particles x 1 replicas" dsmc --N 100 --eps 1 --mu 0 --tau-max 1e18 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_cost)
roughcool_cli_test(dsmc_epoch_tiny_refused 2 "epoch = 1e-300 is out of range: allowed \\[0\\.01, 1e6\\]" dsmc --N 100 --tau-max 1 --epoch 1e-300 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_epoch)
