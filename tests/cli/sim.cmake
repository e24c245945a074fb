# CLI tests of `roughcool sim`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
roughcool_cli_test(sim_json 0 "\"final\":\\[" sim --N 200 --tau-max 0.5 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_json)
roughcool_cli_test(sim_seed_negative 2 "seed = -1 is out of range" sim --seed -1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_seed)
roughcool_cli_test(sim_N_scientific 0 "\"N\":100," sim --N 1e2 --tau-max 0.1 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_N_1e2)
# --queue is an enum option like every other: an unknown name lists the allowed ones.
roughcool_cli_test(sim_unknown_queue_lists_names 2 "--queue: queue = list is out of range: allowed calendar or heap" sim --queue list --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_bad_queue)
# Runs whose cost has no bound are refused before they start (they ran for minutes): tau-max beyond 1e18, an
# equilibration beyond 1e6 collisions per particle.
roughcool_cli_test(sim_tau_max_unbounded 2 "tau-max = 1e\\+23 is out of range: allowed \\(0, 1e\\+18\\]" sim --N 100 --tau-max 1e23 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_unbounded)
roughcool_cli_test(sim_equilibration_unbounded 2 "equilibration = 1000000000000 is out of range: allowed \\[0, 1e\\+06\\]" sim --N 100 --tau-max 1 --equilibration 1e12 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_unbounded)
# A count written in scientific notation is read as a count and checked against its limit.
roughcool_cli_test(sim_replicas_scientific_limit 2 "replicas = 1e8 is out of range: allowed an integer in \\[1, 10000\\]" sim --N 100 --tau-max 1 --replicas 1e8 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_replicas)
# A run shorter than the default first grid point (0.01) is not refused for a --tau-first the user never gave.
roughcool_cli_test(sim_short_run_default_tau_first 0 "\"final\":\\[0\\.001," sim --N 100 --tau-max 0.001 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_short)
# A run whose work has no practical end is refused up front with the longest run within the budget: elastic spheres
# do not cool, so the collisions grow in proportion to tau (1e18 ran for minutes).
roughcool_cli_test(sim_elastic_cost_refused 2 "tau-max = 1e\\+18 is out of range: allowed \\(0, 1\\.33e\\+11\\] for 100 particles x 1 replicas at eps = 1" sim --N 100 --eps 1 --mu 0 --tau-max 1e18 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_cost)
# The shear-instability length in the metadata (docs/theory.md Sec. 5, docs/sim.md): the Fig. 2 scene at the default
# phi = 0.101 and smooth eps = 0.9 spheres in the same box, as the docs print them.
foreach(check "start 1\\.7458" "hcs 1\\.4143")
  string(REPLACE " " ";" parts "${check}")
  list(GET parts 0 which)
  list(GET parts 1 value)
  roughcool_cli_file_test(sim_L_over_Lc_${which} ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_lc_${which}/timeseries.csv
                          "^# L_over_Lc_${which}: ${value}" sim --N 3250 --tau-max 0.01 --force
                          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_lc_${which})
endforeach()
roughcool_cli_file_test(sim_L_over_Lc_smooth ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_lc_smooth/timeseries.csv
                        "^# L_over_Lc_start: 0\\.909" sim --N 3250 --mu 0 --tau-max 0.01 --force
                        --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_lc_smooth)
