# CLI tests of `roughcool dsmc`: series.csv with metadata, replicas independent of threads, snapshots.
# Run as: cmake -DEXE=... -DWORK=... -P cli_dsmc.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common --N 2000 --eps 0.9 --mu 0.5 --beta0 0.5 --seed 4)
set(command dsmc)
include(${CMAKE_CURRENT_LIST_DIR}/cli/run_helpers.cmake)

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
