# CLI tests of `roughcool sweep`, included from tests/CMakeLists.txt.
set(sweep_bad ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_bad)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad_number.csv "name,eps,mu,beta0\na,0.9,0.5,0.5\nb,0.9,abc,0.5\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad_range.csv "name,eps,mu,beta0,q\na,0.9,0.5,0.5,0.9\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad_fields.csv "name,eps,mu,beta0\na,0.9,0.5\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sweep_no_beta0.csv "name,eps,mu\na,0.9,0.5\n")
# A malformed materials file or grid: one line naming the row (line) and the column (field), exit 2.
roughcool_cli_test(sweep_materials_dev_zero 2 "cannot read the materials file '/dev/zero': it is not a regular file" sweep --materials /dev/zero --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_never)
roughcool_cli_test(sweep_materials_directory 2 "cannot read the materials file '/': it is a directory" sweep --materials / --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_never)
roughcool_cli_test(sweep_materials_bad_number 2 "sweep_bad_number.csv: line 3, column mu: 'abc' is not a number"
                   sweep --materials sweep_bad_number.csv --out ${sweep_bad})
roughcool_cli_test(sweep_materials_bad_range 2 "sweep_bad_range.csv: line 2, column q: q = 0.9 is out of range"
                   sweep --materials sweep_bad_range.csv --out ${sweep_bad})
roughcool_cli_test(sweep_materials_bad_fields 2 "sweep_bad_fields.csv: line 2: 3 fields, the header has 4"
                   sweep --materials sweep_bad_fields.csv --out ${sweep_bad})
roughcool_cli_test(sweep_materials_no_beta0 2 "line 1: the header has no column 'beta0'"
                   sweep --materials sweep_no_beta0.csv --out ${sweep_bad})
roughcool_cli_test(sweep_materials_missing 2 "cannot read the materials file 'no-such.csv': No such file or directory"
                   sweep --materials no-such.csv --out ${sweep_bad})
roughcool_cli_test(sweep_grid_bad_field 2 "--grid 'eps=0.5:x:3': field HI = 'x' is not a finite number"
                   sweep --grid eps=0.5:x:3 --out ${sweep_bad})
roughcool_cli_test(sweep_grid_out_of_range 2 "--grid 'mu=0.1,-1': mu = -1 is out of range"
                   sweep --grid mu=0.1,-1 --out ${sweep_bad})
roughcool_cli_test(sweep_grid_and_option 2 "--mu is also a --grid axis"
                   sweep --grid mu=0.1,0.2 --mu 0.3 --out ${sweep_bad})
roughcool_cli_test(sweep_needs_points 2 "sweep needs its points: --materials FILE or --grid"
                   sweep --out ${sweep_bad})
roughcool_cli_test(sweep_materials_excludes_grid 2 "--materials excludes --grid"
                   sweep --materials sweep_bad_number.csv --grid mu=0.1 --out ${sweep_bad})
roughcool_cli_test(sweep_replicas_not_theory 2 "--replicas is not an option of --engine theory"
                   sweep --grid mu=0.1,0.2 --replicas 2 --out ${sweep_bad})
roughcool_cli_test(sweep_phi_not_dsmc 2 "--phi is not an option of --engine dsmc"
                   sweep --engine dsmc --grid mu=0.1,0.2 --phi 0.2 --out ${sweep_bad})
roughcool_cli_test(sweep_tau_max_zero 2 "--tau-max: tau-max = 0 is out of range"
                   sweep --engine dsmc --grid mu=0.1,0.2 --tau-max 0 --out ${sweep_bad})
roughcool_cli_test(sweep_engine_unknown 2 "engine = md is out of range: allowed theory, dsmc or sim"
                   sweep --engine md --grid mu=0.1 --out ${sweep_bad})
roughcool_cli_test(sweep_plot_one_beta0 2 "the points have different beta0 or q, and the phase-diagram plot is drawn"
                   sweep --grid beta0=0.1,0.2 --plot --out ${sweep_bad})

# Serial against `mpirun -n 3` (theory and DSMC), a sweep stopped by --max-tasks and one killed by a signal
# resume to the same table, the phase-diagram plot. Without MPI the serial parts still run.
find_package(MPI COMPONENTS C QUIET)
add_test(NAME cli_sweep_serial_mpi_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep.sh $<TARGET_FILE:roughcool> ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep
          "${MPIEXEC_EXECUTABLE}")
set_tests_properties(cli_sweep_serial_mpi_resume PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "sweep tests: ok")

# Every command of docs/sweep.md, in a scratch directory holding the page's materials file: the serial ones, the
# mpirun one as shown (-n 9, oversubscribed), the Slurm batch script with srun an MPI launch of 3 processes, and the
# comparisons of their tables (cmp).
add_test(NAME cli_sweep_docs
  COMMAND bash -c "rm -rf docs_sweep && mkdir docs_sweep && cp '${PROJECT_SOURCE_DIR}/docs/sweep-materials.csv' docs_sweep/ && cd docs_sweep && DOC_SHELL=1 DOC_MPIEXEC='${MPIEXEC_EXECUTABLE}' bash '${CMAKE_CURRENT_SOURCE_DIR}/cli/doc_console.sh' '$<TARGET_FILE:roughcool>' '${PROJECT_SOURCE_DIR}/docs/sweep.md'"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_sweep_docs PROPERTIES TIMEOUT 300)
roughcool_mpi_test_environment(cli_sweep_serial_mpi_resume cli_sweep_docs)

# The event-driven engine: a rough-phase point (eps 0.9, beta0 0.5, mu 0.8 > mu2 = 0.2294, Eq. (27)) keeps R/T
# bounded, as the theory expects; the tail theory has spins above a threshold escape (finite mu, no floor), but a
# typical sample of 300 has none above it: bounded with the tail too.
roughcool_cli_file_test(sweep_sim_rough_bounded ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_sim/results.csv
                        "^mu=0.8,.*,0,rough,.*,bounded,bounded,yes,yes,[0-9.]+,.*,bounded,yes$"
                        sweep --engine sim --grid mu=0.8 --N 300 --tau-max 100 --replicas 2 --force
                        --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_sim)
