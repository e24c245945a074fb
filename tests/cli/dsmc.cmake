# CLI tests of `roughcool dsmc`.
# Included from tests/CMakeLists.txt this file registers the tests (roughcool_cli_test is defined there); run as
# `cmake -DEXE=... -DWORK=... -P` it is the scripted test below, which runs several commands in sequence.
if(NOT CMAKE_SCRIPT_MODE_FILE)
# roughcool dsmc: bad input is one line and exit code 2.
roughcool_cli_test(dsmc_N_leading_blank_not_an_integer 2 "--N: N =  5 is not an integer" dsmc --N " 5" --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_N_1 2 "N = 1 is out of range" dsmc --N 1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_N_2_refused 2 "--N: N = 2 is out of range: allowed an integer in \\[3, 2\\^30\\]" dsmc --N 2 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_help_says_why_3_spheres 0 ">= 3: two spheres alone keep their spin difference" dsmc --help)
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
roughcool_cli_test(dsmc_elastic_cost_refused 2 "tau-max = 1e\\+18 is out of range: allowed \\(0, 2\\.67e\\+11\\] for 100 particles x 1 replica \\(about 1e\\+13 collisions at most, by Eq. \\(18\\)" dsmc --N 100 --eps 1 --mu 0 --tau-max 1e18 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_cost)
roughcool_cli_test(dsmc_epoch_tiny_refused 2 "epoch = 1e-300 is out of range: allowed \\[0\\.01, 1e6\\]" dsmc --N 100 --tau-max 1 --epoch 1e-300 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_epoch)
# Grouped pairing: group sizes and re-draw intervals out of range, and a pairing that does not exist.
roughcool_cli_test(dsmc_group_small_refused 2 "group = 10 is out of range: allowed \\[64, 1\\.07374e\\+09\\] particles" dsmc --pairing grouped --group 10 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_regroup_large_refused 2 "regroup = 1000 is out of range: allowed \\[0\\.01, 100\\]" dsmc --pairing grouped --regroup 1000 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_test(dsmc_pairing_unknown_refused 2 "pairing" dsmc --pairing random --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_bad)
roughcool_cli_file_test(dsmc_grouped_metadata ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_grouped/series.csv "# pairing: grouped" dsmc --N 2000 --pairing grouped --group 500 --tau-max 2 --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_grouped)
# The long runs of docs/dsmc.md ("What DSMC tells ..."): 8 replicas of 20000 particles to tau = 1e6 in the Fig. 2
# scene (T about 1 % below Eq. (18), R/T steady at 0.740) and the Fig. 8 scene (R/T grows by three decades).
foreach(scene fig2 fig8)
  add_test(NAME cli_dsmc_docs_long_run_${scene}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/dsmc_figures.sh $<TARGET_FILE:roughcool> ${scene}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_dsmc_docs_long_run_${scene} PROPERTIES TIMEOUT 300)
endforeach()
# The grouped-pairing check of docs/dsmc.md: grouped against uniform pairing in the Fig. 2 scene.
add_test(NAME cli_dsmc_docs_grouped_pairing
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/dsmc_grouped.sh $<TARGET_FILE:roughcool>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_dsmc_docs_grouped_pairing PROPERTIES TIMEOUT 300)
add_test(NAME cli_dsmc COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc
         -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(cli_dsmc PROPERTIES TIMEOUT 120)
roughcool_cli_test(dsmc_points_per_decade_1e9_range 2 "points-per-decade = 1e9 is out of range: allowed an integer in \\[1, 1000\\]"
                   dsmc --points-per-decade 1e9 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_ppd_1e9)
roughcool_plot_test(dsmc @plot_dsmc/series.csv dsmc --N 2000 --tau-max 100 --replicas 2 --threads 1 --out plot_dsmc --force)
# Cohesion is not in Eq. (18): no theory curve, and the title says why.
roughcool_plot_test(dsmc_cohesion @plot_dsmc_cohesion/series.csv
                    dsmc --N 1000 --tau-max 10 --cohesion 0.3 --out plot_dsmc_cohesion --force)
roughcool_cli_test(plot_dsmc_not_png 2 "--plot: 'x' is not a file name ending in .png" dsmc --N 200 --tau-max 10 --out plot_never --force --plot x)
# A directory holding a sim run: dsmc, which cannot resume, does not offer --resume.
add_test(NAME cli_dsmc_taken_directory_no_resume_offered
  COMMAND bash -c "rm -rf dsmc_taken && $<TARGET_FILE:roughcool> sim --N 200 --tau-max 1 --out dsmc_taken >/dev/null 2>&1 && $<TARGET_FILE:roughcool> dsmc --N 200 --tau-max 1 --out dsmc_taken 2>&1 | head -1"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_dsmc_taken_directory_no_resume_offered PROPERTIES PASS_REGULAR_EXPRESSION
  "replace its files or choose another directory \\(--force, or another --out\\)" FAIL_REGULAR_EXPRESSION "resume")
# A run expected to take more than a minute says so before it starts: its collisions and about how long they take
# (killed after 5 s: only the first line matters).
add_test(NAME cli_dsmc_announces_a_long_run
  COMMAND bash -c "timeout -s KILL 5 $<TARGET_FILE:roughcool> dsmc --N 1000000 --tau-max 1e12 --force --out cli_dsmc_long 2>&1 >/dev/null | head -1"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_dsmc_announces_a_long_run PROPERTIES PASS_REGULAR_EXPRESSION
  "^dsmc: about 1\\.[0-9]e\\+08 collisions in all \\(by Eq. \\(18\\) at eps = 0.9, mu = 0.5, beta0 = 0.5\\), at 1e\\+06 collisions per second on one core: some [0-9]+ min")
return()
endif()

# CLI tests of `roughcool dsmc`: series.csv with metadata, replicas independent of threads, snapshots.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common --N 2000 --eps 0.9 --mu 0.5 --beta0 0.5 --seed 4)
set(command dsmc)
include(${CMAKE_CURRENT_LIST_DIR}/run_helpers.cmake)

run_ok(${common} --tau-max 20 --snapshot-tau 1,20 --out ${WORK}/one)
file(STRINGS ${WORK}/one/series.csv header REGEX "^tau,")
file(STRINGS ${WORK}/one/series.csv method REGEX "^# method: DSMC \\(homogeneous Boltzmann-Enskog\\)")
file(STRINGS ${WORK}/one/series.csv seed REGEX "^# seed: 4$")
if(NOT header STREQUAL "tau,T,R,collisions_per_particle" OR method STREQUAL "" OR seed STREQUAL "")
  message(FATAL_ERROR "series.csv lacks its header or metadata: '${header}' '${method}' '${seed}'")
endif()
file(GLOB snaps ${WORK}/one/snapshot_*.h5)
list(LENGTH snaps nsnaps)
# HDF5 (docs/snapshots.md): the provenance text is one attribute, stored as it is; 48 bytes per particle of
# velocities and spins and 8 of ids at least, and no positions.
file(SIZE ${WORK}/one/snapshot_001_tau_20.h5 size)
math(EXPR beyond_arrays "${size} - 56 * 2000")
file(STRINGS ${WORK}/one/snapshot_001_tau_20.h5 prov_program REGEX "^command: dsmc$")
file(STRINGS ${WORK}/one/snapshot_001_tau_20.h5 prov_seed REGEX "^seed: 4$")
file(STRINGS ${WORK}/one/snapshot_001_tau_20.h5 prov_eps REGEX "^eps: 0.9$")
file(STRINGS ${WORK}/one/snapshot_001_tau_20.h5 positions REGEX "position")
if(NOT nsnaps EQUAL 2 OR beyond_arrays LESS 64 OR prov_program STREQUAL ""
   OR prov_seed STREQUAL "" OR prov_eps STREQUAL "" OR NOT positions STREQUAL "")
  message(FATAL_ERROR "expected 2 snapshots with provenance, got ${nsnaps} (${size} bytes: '${prov_program}')")
endif()

run_ok(${common} --tau-max 10 --replicas 3 --threads 1 --out ${WORK}/rep1)
run_ok(${common} --tau-max 10 --replicas 3 --threads 2 --out ${WORK}/rep2)
file(SHA256 ${WORK}/rep1/series.csv r1)
file(SHA256 ${WORK}/rep2/series.csv r2)
file(STRINGS ${WORK}/rep1/series.csv header REGEX "^tau,")
if(NOT r1 STREQUAL r2 OR NOT header STREQUAL "tau,T,T_se,R,R_se,collisions_per_particle,collisions_per_particle_se")
  message(FATAL_ERROR "replica means depend on the thread count or lack standard errors")
endif()

# Refused up front (these used to run for ever): N beyond the machine's memory, R0 above its limit, replicas
# above theirs; and a first grid point after the end, which used to be accepted.
run_bad("N beyond memory" --N 1e9 --tau-max 1 --out ${WORK}/bad)
run_bad("R0 above the limit" --R0 1e300 --tau-max 1 --out ${WORK}/bad)
run_bad("replicas above the limit" --N 200 --replicas 100000000 --tau-max 1 --out ${WORK}/bad)
run_bad("tau-first after tau-max" --tau-first 100 --tau-max 1 --out ${WORK}/bad)
if(EXISTS ${WORK}/bad)
  message(FATAL_ERROR "a refused run left its output directory behind")
endif()
# A new run into the directory of another run is refused; --force replaces its files.
run_bad("directory of another run" ${common} --tau-max 5 --out ${WORK}/one)
# DSMC leaves no checkpoint: the refusal must not offer to resume the run.
execute_process(COMMAND ${EXE} dsmc ${common} --tau-max 5 --out ${WORK}/one ERROR_VARIABLE err)
if(err MATCHES "resume" OR NOT err MATCHES "replace its files")
  message(FATAL_ERROR "the refusal of a DSMC directory offers the wrong remedy: '${err}'")
endif()
run_ok(${common} --tau-max 5 --force --out ${WORK}/one)
file(GLOB left ${WORK}/one/snapshot_*.h5)
if(NOT left STREQUAL "")
  message(FATAL_ERROR "--force left the other run's snapshots: ${left}")
endif()
