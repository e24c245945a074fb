# CLI tests of `roughcool sim`.
# Included from tests/CMakeLists.txt this file registers the tests (roughcool_cli_test is defined there); run as
# `cmake -DEXE=... -DWORK=... -P` it is the scripted test below, which runs several commands in sequence.
if(NOT CMAKE_SCRIPT_MODE_FILE)
roughcool_cli_test(sim_json 0 "\"final\":\\[" sim --N 200 --tau-max 0.5 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_json)
roughcool_cli_test(sim_seed_negative 2 "--seed: '-1' is not an integer in \\[0, 2\\^64 - 1\\]" sim --seed -1 --tau-max 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_seed)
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
roughcool_cli_test(sim_elastic_cost_refused 2 "tau-max = 1e\\+18 is out of range: allowed \\(0, 2\\.67e\\+11\\] for 100 particles x 1 replica \\(about 1e\\+13 collisions at most, by Eq. \\(18\\) at eps = 1, mu = 0, beta0 = 0\\.5\\)" sim --N 100 --eps 1 --mu 0 --tau-max 1e18 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_cost)
# Both readings of the paper's density run by name, and every output says which packing fraction and reading it has.
roughcool_cli_file_test(sim_paper_density_diameter ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_diameter/timeseries.csv
                        "^# phi_reading: the paper's rho = 0\\.101 read with a the diameter \\(paper density 'diameter', phi = rho/8\\)"
                        sim --N 400 --paper-density diameter --tau-max 0.1 --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_diameter)
roughcool_cli_file_test(sim_paper_density_radius ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_radius/timeseries.csv
                        "^# phi_reading: the paper's rho = 0\\.101 read with a the radius \\(paper density 'radius', phi = rho\\)"
                        sim --N 400 --paper-density radius --tau-max 0.1 --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_radius)
# The default packing fraction is the diameter reading, as in report and paper (the reading the paper's figures
# support, docs/compare.md), and says so; a chosen one says it is chosen.
roughcool_cli_test(sim_default_phi_reading 0 "\"phi\":0\\.012625,\"phi_reading\":\"the paper's rho = 0\\.101 read with a the diameter"
                   sim --N 400 --tau-max 0.1 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_default_reading)
roughcool_cli_test(sim_chosen_phi_reading 0 "\"phi_reading\":\"chosen"
                   sim --N 400 --phi 0.05 --tau-max 0.1 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_chosen_reading)
roughcool_cli_test(sim_phi_and_paper_density 2 "--phi and --paper-density both set the packing fraction"
                   sim --N 400 --phi 0.05 --paper-density radius --tau-max 0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_both)
roughcool_cli_test(sim_paper_density_unknown 2 "paper-density"
                   sim --N 400 --paper-density volume --tau-max 0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_unknown)
# DSMC and Eq. (18) say that the packing fraction does not enter them.
roughcool_cli_test(dsmc_phi_reading 0 "\"phi_reading\":\"the packing fraction does not enter: DSMC is spatially homogeneous"
                   dsmc --N 200 --tau-max 0.1 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/cli_dsmc_reading)
roughcool_cli_test(cool_phi_reading 0 "\"phi_reading\":\"the packing fraction does not enter: tau"
                   cool --json)
# The shear-instability length in the metadata (docs/theory.md Sec. 5, docs/sim.md): the Fig. 2 scene at
# phi = 0.101 (--paper-density radius) and smooth eps = 0.9 spheres in the same box, as the docs print them.
foreach(check "start 1\\.7458" "hcs 1\\.4143")
  string(REPLACE " " ";" parts "${check}")
  list(GET parts 0 which)
  list(GET parts 1 value)
  roughcool_cli_file_test(sim_L_over_Lc_${which} ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_lc_${which}/timeseries.csv
                          "^# L_over_Lc_${which}: ${value}" sim --paper-density radius --N 3250 --tau-max 0.01 --force
                          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_lc_${which})
endforeach()
roughcool_cli_file_test(sim_L_over_Lc_smooth ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_lc_smooth/timeseries.csv
                        "^# L_over_Lc_start: 0\\.909" sim --paper-density radius --N 3250 --mu 0 --tau-max 0.01 --force
                        --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_lc_smooth)
# The smooth-sphere figures of docs/sim.md ("Tests"): T above Haff's law at eps = 0.9, 8 replicas to tau = 100.
add_test(NAME cli_sim_docs_smooth_above_haff
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_figures.sh $<TARGET_FILE:roughcool>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_sim_docs_smooth_above_haff PROPERTIES TIMEOUT 300)
add_test(NAME cli_sim COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_sim
         -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(cli_sim PROPERTIES TIMEOUT 300)
# Counts beyond an int said "Could not convert" without the range.
roughcool_cli_test(sim_threads_1e9_range 2 "--threads: threads = 1e9 is out of range: allowed an integer in \\[0, 1024\\]"
                   sim --threads 1e9 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_threads_1e9)
roughcool_plot_test(sim @plot_sim/timeseries.csv sim --N 200 --tau-max 10 --out plot_sim --force)
roughcool_plot_test(sim_replicas @plot_sim_replicas/timeseries.csv
                    sim --N 200 --tau-max 10 --replicas 2 --threads 1 --out plot_sim_replicas --force)
roughcool_cli_test(plot_sim_missing_directory_before_the_run 2 "--plot: cannot write" sim --N 200 --tau-max 1e4 --out plot_never --force --plot /nonexistent-dir/x.png)
# docs/sim.md: the late state of the default material at phi = 0.101 is a flow, not a cluster (the commands as the page
# shows them).
add_test(NAME cli_sim_docs_late_flow_not_cluster
  COMMAND bash -c "set -e; rm -rf def1e6; $<TARGET_FILE:roughcool> sim --paper-density radius --tau-max 1e6 --snapshot-tau 1e4,1e6 --out def1e6 >/dev/null; $<TARGET_FILE:roughcool> analyze def1e6/snapshot_001_tau_1e+06.h5 | grep -E '^spatial[.](flow_energy_fraction|cell_density_variance|S_kmin|local_temperature_ratio) ' | tr '\\n' ' '"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_sim_docs_late_flow_not_cluster PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
  "flow_energy_fraction = 0[.]479[0-9]* .*S_kmin = 1[.]87[0-9]* .*cell_density_variance = 0[.]92[0-9]* .*local_temperature_ratio = 0[.]51[0-9]*")
# docs/sim.md: friction cools elastic rough spheres, so the budget of Eq. (18) lets this run (Haff's law with eps = 1
# refused it as 1e18 collisions per particle; it takes about a second).
roughcool_cli_test(sim_elastic_rough_long_run_within_budget 0 "\"tau_max\":1e\\+?18" sim --eps 1 --tau-max 1e18 --out sim_eps1_long --force --json)
# A run whose files could not be written at the end (timeseries.csv a directory) left its checkpoint, and the rerun
# was refused with --force as the way out, which runs it again: the message says --resume writes them, and it does.
add_test(NAME cli_sim_failed_write_resumes_without_rerun
  COMMAND bash -c "rm -rf failed_write && mkdir -p failed_write/timeseries.csv && { $<TARGET_FILE:roughcool> sim --N 200 --tau-max 1 --out failed_write 2>&1 >/dev/null; echo \" exit=$?\"; } && rmdir failed_write/timeseries.csv && $<TARGET_FILE:roughcool> sim --N 200 --tau-max 1 --out failed_write --resume >/dev/null && echo resumed=$(grep -c '^1,' failed_write/timeseries.csv)"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_sim_failed_write_resumes_without_rerun PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "the same command with --resume writes the files without running again.* exit=2.*resumed=1")
return()
endif()

# CLI tests of `roughcool sim`: restart identity byte for byte, replicas, bad input exits 2 without losing files,
# a collapsing run exits 1 but keeps the rows measured before the collapse.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common --N 500 --eps 0.8 --mu 0.5 --beta0 0.5 --equilibration 30 --epoch 5 --seed 3 --checkpoint-every 0)

set(command sim)
include(${CMAKE_CURRENT_LIST_DIR}/run_helpers.cmake)

# Straight run to tau_b = 150 versus a run to tau_a = 30 resumed to tau_b.
run_ok(${common} --tau-max 150 --out ${WORK}/straight)
run_ok(${common} --tau-max 30 --out ${WORK}/resumed)
run_ok(${common} --tau-max 150 --out ${WORK}/resumed --resume)
file(SHA256 ${WORK}/straight/timeseries.csv h1)
file(SHA256 ${WORK}/resumed/timeseries.csv h2)
if(NOT h1 STREQUAL h2)
  message(FATAL_ERROR "resumed time series differs from the uninterrupted one")
endif()

# With the default checkpoint interval (60 s) a short run still leaves the checkpoint of its last
# synchronisation point, so it can be extended: the extension equals the straight run.
set(common_default_ckpt --N 500 --eps 0.8 --mu 0.5 --beta0 0.5 --equilibration 30 --epoch 5 --seed 3)
run_ok(${common_default_ckpt} --tau-max 30 --out ${WORK}/extended)
run_ok(${common_default_ckpt} --tau-max 150 --out ${WORK}/extended --resume)
file(SHA256 ${WORK}/extended/timeseries.csv h3)
if(NOT h1 STREQUAL h3)
  message(FATAL_ERROR "a short run extended with --resume differs from the straight run")
endif()

# A run shorter than the default first grid point (tau_max 0.005 < 0.01) starts its series at tau_max; resumed to a
# longer tau_max with the defaults it was refused ("written with tau-first = 0.005, not 0.01"). Its rows (tau = 0)
# are on the longer run's grid, so it resumes, and ends as the straight run does.
run_ok(${common_default_ckpt} --tau-max 0.1 --out ${WORK}/below_first_straight)
run_ok(${common_default_ckpt} --tau-max 0.005 --out ${WORK}/below_first)
run_ok(${common_default_ckpt} --tau-max 0.1 --out ${WORK}/below_first --resume)
file(SHA256 ${WORK}/below_first_straight/timeseries.csv h4)
file(SHA256 ${WORK}/below_first/timeseries.csv h5)
if(NOT h4 STREQUAL h5)
  message(FATAL_ERROR "a run shorter than the first grid point, extended with --resume, differs from the straight run")
endif()
# Where the run has rows the grid must be the writer's: another --points-per-decade is refused, naming the options.
run_refused("a resume on another grid" "does not match this time grid.*points-per-decade and tau-first"
            ${common_default_ckpt} --tau-max 150 --points-per-decade 3 --out ${WORK}/extended --resume)
# A resume with another queue or seed says both by name ("queue = 0, not 1"; "a different seed").
run_refused("a resume with another queue" "written with queue = calendar, not heap: resume with queue = calendar"
            ${common_default_ckpt} --tau-max 150 --queue heap --out ${WORK}/extended --resume)
string(REPLACE "--seed;3" "--seed;4" other_seed "${common_default_ckpt}")
run_refused("a resume with another seed" "written with seed = 3, not 4: resume with seed = 3"
            ${other_seed} --tau-max 150 --out ${WORK}/extended --resume)

# A killed run leaves its rows up to the last checkpoint in timeseries.csv, marked as still running; resumed,
# it completes. (eps = 0.999 cools slowly: ~8e6 collisions, several seconds; killed by SIGKILL as soon as its file
# holds two rows, within 60 s: a fixed delay is too short for a sanitized build or a loaded machine. At phi = 0.101
# the equilibration is shorter than in the dilute default box.)
set(slow --N 1000 --paper-density radius --eps 0.999 --mu 0 --tau-max 1e6 --seed 2 --checkpoint-every 0
    --out ${WORK}/killed)
set(rows_file ${WORK}/killed/timeseries.csv)
execute_process(COMMAND bash -c "\"$0\" sim \"$@\" & pid=$!
  for i in $(seq 1200); do [ \"$(grep -sc '^[0-9]' '${rows_file}')\" -ge 2 ] 2>/dev/null && break; sleep 0.05; done
  kill -KILL $pid; wait $pid" ${EXE} ${slow} RESULT_VARIABLE rc)
file(STRINGS ${WORK}/killed/timeseries.csv partial REGEX "^# stopped_by: still running")
file(STRINGS ${WORK}/killed/timeseries.csv prows REGEX "^[0-9]")
list(LENGTH prows np)
if(rc EQUAL 0 OR partial STREQUAL "" OR np LESS 2)
  message(FATAL_ERROR "a killed run (exit ${rc}) left no partial series (${np} rows, '${partial}')")
endif()
run_ok(${slow} --resume)
file(STRINGS ${WORK}/killed/timeseries.csv done REGEX "^# stopped_by: tau_max$")
file(STRINGS ${WORK}/killed/timeseries.csv frows REGEX "^[0-9]")
list(LENGTH frows nf)
if(done STREQUAL "" OR NOT nf GREATER np)
  message(FATAL_ERROR "the resumed run did not complete the series (${nf} rows after ${np})")
endif()

# Replicas: mean file with standard errors, identical whatever the thread count.
run_ok(${common} --tau-max 10 --replicas 3 --threads 1 --out ${WORK}/rep1)
run_ok(${common} --tau-max 10 --replicas 3 --threads 2 --out ${WORK}/rep2)
file(SHA256 ${WORK}/rep1/timeseries.csv r1)
file(SHA256 ${WORK}/rep2/timeseries.csv r2)
file(STRINGS ${WORK}/rep1/timeseries.csv header REGEX "^tau,")
if(NOT r1 STREQUAL r2 OR NOT header STREQUAL "tau,T,T_se,R,R_se,collisions_per_particle,collisions_per_particle_se")
  message(FATAL_ERROR "replica means depend on the thread count or lack standard errors")
endif()
# Each replica file counts its own collisions; the means file counts all of them (their sum).
function(collisions_of file out)
  file(STRINGS ${file} line REGEX "^# collisions: ")
  string(REGEX REPLACE "^# collisions: " "" n "${line}")
  set(${out} ${n} PARENT_SCOPE)
endfunction()
collisions_of(${WORK}/rep1/timeseries.csv all)
set(sum 0)
foreach(k 000 001 002)
  collisions_of(${WORK}/rep1/replica_${k}/timeseries.csv n${k})
  math(EXPR sum "${sum} + ${n${k}}")
endforeach()
if(NOT sum EQUAL all OR NOT n000 LESS all OR NOT n001 LESS all OR NOT n002 LESS all)
  message(FATAL_ERROR "collisions: replicas ${n000} ${n001} ${n002} (sum ${sum}) against ${all} in the means file")
endif()

# Bad input: one line, exit 2.
run_bad("N < 2" --N 1 --tau-max 1 --out ${WORK}/bad)
run_bad("phi <= 0" --phi 0 --tau-max 1 --out ${WORK}/bad)
run_bad("phi below min_phi" --phi 1e-6 --tau-max 1 --out ${WORK}/bad)
run_bad("too dense" --phi 0.55 --tau-max 1 --out ${WORK}/bad)
run_bad("tau_max <= 0" --tau-max 0 --out ${WORK}/bad)
run_bad("tc < 0" --tc -1 --tau-max 1 --out ${WORK}/bad)
run_bad("replicas < 1" --replicas 0 --tau-max 1 --out ${WORK}/bad)
run_bad("unwritable directory" --tau-max 1 --out /proc/roughcool-cannot-write)
run_bad("missing checkpoint" ${common} --tau-max 1 --out ${WORK}/empty --resume)
# A corrupt checkpoint is refused and the files already written stay as they were.
file(SHA256 ${WORK}/resumed/timeseries.csv before)
execute_process(COMMAND sh -c "printf 'Z' | dd of='${WORK}/resumed/checkpoint.bin' bs=1 seek=200 conv=notrunc 2>/dev/null")
run_bad("corrupt checkpoint" ${common} --tau-max 200 --out ${WORK}/resumed --resume)
file(SHA256 ${WORK}/resumed/timeseries.csv after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "a failed resume changed the existing time series")
endif()

# docs/sim.md, "The t_c model and inelastic collapse": eps = 0.05 collapses without t_c, runs with it.
# A failing command must exit 1 with exactly one line on stderr, matching `pattern`.
function(expect_one_line_failure pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" nl)
  if(NOT rc EQUAL 1 OR NOT nl EQUAL -1 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "expected exit 1 with one line matching '${pattern}', got ${rc}: ${err}")
  endif()
endfunction()
expect_one_line_failure("^roughcool: error: inelastic collapse.*tau = 0.24128"
                        ${EXE} sim --paper-density radius --eps 0.05 --mu 0.5 --beta0 0.5 --tau-max 1e4 --out ${WORK}/c0)
# The collapsed run still writes its time series: every grid row before tau = 0.2413 (the last is 0.1995), none
# after, and the metadata say why and where it stopped.
file(STRINGS ${WORK}/c0/timeseries.csv rows REGEX "^[0-9]")
file(STRINGS ${WORK}/c0/timeseries.csv last REGEX "^0.1995")
file(STRINGS ${WORK}/c0/timeseries.csv later REGEX "^0.25")
file(STRINGS ${WORK}/c0/timeseries.csv why REGEX "^# stopped_by: inelastic collapse$")
file(STRINGS ${WORK}/c0/timeseries.csv where REGEX "^# stopped_at_tau: 0.24128")
file(STRINGS ${WORK}/c0/timeseries.csv msg REGEX "^# stop_message: inelastic collapse: the collision rate diverged")
list(LENGTH rows nrows)
if(NOT nrows EQUAL 15 OR last STREQUAL "" OR NOT later STREQUAL "" OR why STREQUAL "" OR where STREQUAL ""
   OR msg STREQUAL "")
  message(FATAL_ERROR "the collapsed run's time series lacks its rows or its stop metadata (${nrows} rows)")
endif()
# Replicas: N = 500, eps = 0.1, mu = 0 collapses in stream 0 at tau = 1.92 (the library test's case); with
# tau_max = 5 the other two reach the end. Exit 1; every replica file is written; the means end where replica 0 did.
expect_one_line_failure("1 of 3 replicas collapsed; replica 0: inelastic collapse"
                        ${EXE} sim --paper-density radius --N 500 --eps 0.1 --mu 0 --tau-max 5 --replicas 3 --out ${WORK}/c2)
file(STRINGS ${WORK}/c2/timeseries.csv means REGEX "^[0-9]")
file(STRINGS ${WORK}/c2/replica_000/timeseries.csv r0 REGEX "^[0-9]")
file(STRINGS ${WORK}/c2/replica_001/timeseries.csv r1 REGEX "^[0-9]")
file(STRINGS ${WORK}/c2/timeseries.csv which REGEX "^# collapsed_replicas: \\[0\\]$")
file(STRINGS ${WORK}/c2/replica_001/timeseries.csv end1 REGEX "^# stopped_by: tau_max$")
list(LENGTH means nm)
list(LENGTH r0 n0)
list(LENGTH r1 n1)
if(NOT nm EQUAL n0 OR NOT n0 LESS n1 OR nm LESS 10 OR which STREQUAL "" OR end1 STREQUAL "")
  message(FATAL_ERROR "collapsed replicas: means ${nm} rows, replica 0 ${n0}, replica 1 ${n1}; '${which}' '${end1}'")
endif()
run_ok(--paper-density radius --eps 0.05 --mu 0.5 --beta0 0.5 --tc 1e-3 --tau-max 1e4 --out ${WORK}/c1)
file(STRINGS ${WORK}/c1/timeseries.csv last REGEX "^10000,")
file(STRINGS ${WORK}/c1/timeseries.csv tce REGEX "^# tc_elastic_collisions: [1-9]")
if(last STREQUAL "" OR tce STREQUAL "")
  message(FATAL_ERROR "the t_c run of docs/sim.md did not reach tau = 1e4 with t_c-elastic collisions")
endif()

# Limits checked before any work: N beyond the machine's memory used to end in bad_alloc, 1e8 replicas ran
# for ever. Neither leaves a directory behind.
run_bad("N beyond memory" --N 1e9 --tau-max 1 --out ${WORK}/huge_N)
run_bad("replicas beyond the limit" --N 500 --replicas 100000000 --tau-max 1 --out ${WORK}/huge_replicas)
run_bad("tau-first beyond tau-max" --tau-first 100 --tau-max 1 --out ${WORK}/bad)
if(EXISTS ${WORK}/huge_N OR EXISTS ${WORK}/huge_replicas)
  message(FATAL_ERROR "a refused run left its output directory behind")
endif()

# Output directories (docs/sim.md, "Output directories"). A new run into the directory of another run is refused
# (it used to mix its files with the other run's), and with --force replaces them.
run_ok(${common} --tau-max 5 --snapshot-tau 2,5 --out ${WORK}/taken)
run_bad("directory of another run" ${common} --tau-max 3 --out ${WORK}/taken)
file(GLOB kept ${WORK}/taken/snapshot_*.h5)
list(LENGTH kept nkept)
run_ok(${common} --tau-max 3 --force --out ${WORK}/taken)
file(GLOB left ${WORK}/taken/snapshot_*.h5)
if(NOT nkept EQUAL 2 OR NOT left STREQUAL "")
  message(FATAL_ERROR "refusal kept ${nkept} of 2 snapshots; --force left '${left}' of the other run")
endif()
run_bad("--force with --resume" ${common} --tau-max 3 --force --resume --out ${WORK}/taken)
# Resuming with a tau-max below that of the run that wrote the checkpoint used to drop the later rows silently:
# with 12 collisions per particle per epoch the run to 150 checkpoints at tau ~ 35 (22 collisions per particle at
# tau = 150), so a resume to 100 was accepted and rewrote the series without the rows after 100.
set(sparse --N 500 --eps 0.8 --mu 0.5 --beta0 0.5 --equilibration 30 --epoch 12 --seed 3 --checkpoint-every 0)
run_ok(${sparse} --tau-max 150 --out ${WORK}/sparse)
file(SHA256 ${WORK}/sparse/timeseries.csv before)
run_bad("resume to a shorter tau-max" ${sparse} --tau-max 100 --out ${WORK}/sparse --resume)
file(SHA256 ${WORK}/sparse/timeseries.csv after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "a refused resume changed the finished run's time series")
endif()
# A run shorter than its first synchronisation point (5 collisions per particle) used to leave no checkpoint.
run_ok(${common} --tau-max 0.01 --out ${WORK}/short)
if(NOT EXISTS ${WORK}/short/checkpoint.bin)
  message(FATAL_ERROR "a run shorter than its first synchronisation point wrote no checkpoint")
endif()
run_ok(${common} --tau-max 150 --out ${WORK}/short --resume)
file(SHA256 ${WORK}/short/timeseries.csv h4)
if(NOT h1 STREQUAL h4)
  message(FATAL_ERROR "a run extended from its start's checkpoint differs from the straight run")
endif()
# A failed run used to leave an empty directory.
run_bad("resume without a checkpoint" ${common} --tau-max 1 --out ${WORK}/never --resume)
if(EXISTS ${WORK}/never)
  message(FATAL_ERROR "a failed run left an empty output directory")
endif()
# A checkpoint path that is a directory: a new run and a resume are refused with one line, and --force does not
# delete it either: a directory is never a run's file, whatever its name (--force deleted a user's directories named
# checkpoint.bin or timeseries.csv and files such as snapshot_mine.bin).
file(MAKE_DIRECTORY ${WORK}/ckdir/checkpoint.bin)
file(WRITE ${WORK}/ckdir/checkpoint.bin/notes.txt "the user's")
run_bad("checkpoint.bin is a directory" ${common} --tau-max 1 --out ${WORK}/ckdir)
run_bad("resume from a directory" ${common} --tau-max 1 --out ${WORK}/ckdir --resume)
run_bad("--force into a directory named checkpoint.bin" ${common} --tau-max 1 --force --out ${WORK}/ckdir)
if(NOT EXISTS ${WORK}/ckdir/checkpoint.bin/notes.txt)
  message(FATAL_ERROR "--force deleted a directory of the user's named checkpoint.bin")
endif()
# ... and refused before the work: this run (some 4e7 collisions) would take longer than run_bad's 30 s.
file(MAKE_DIRECTORY ${WORK}/ckdir_long/checkpoint.bin)
run_refused("checkpoint.bin is a directory, found before the run" "cannot write checkpoint '.*checkpoint.bin': it is a directory"
            --N 200000 --tau-max 1e5 --out ${WORK}/ckdir_long)
file(MAKE_DIRECTORY ${WORK}/userfiles/series.csv)
file(WRITE ${WORK}/userfiles/series.csv/important.txt "the user's")
file(WRITE ${WORK}/userfiles/snapshot_mine.bin "the user's")
run_ok(${common} --tau-max 1 --out ${WORK}/userfiles2)
file(COPY ${WORK}/userfiles2/checkpoint.bin DESTINATION ${WORK}/userfiles)
run_bad("another run's checkpoint" ${common} --tau-max 1 --out ${WORK}/userfiles)
execute_process(COMMAND ${EXE} sim ${common} --tau-max 1 --out ${WORK}/userfiles ERROR_VARIABLE err)
if(NOT err MATCHES "--resume, --force, or another --out")
  message(FATAL_ERROR "the refusal does not name the options that resolve it: '${err}'")
endif()
run_ok(${common} --tau-max 1 --force --out ${WORK}/userfiles)
if(NOT EXISTS ${WORK}/userfiles/series.csv/important.txt OR NOT EXISTS ${WORK}/userfiles/snapshot_mine.bin)
  message(FATAL_ERROR "--force deleted files of the user's that only share a run file's name")
endif()
