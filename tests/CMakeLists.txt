find_package(Catch2 2.13 REQUIRED CONFIG)
include(Catch)

# One Catch2 main for all test executables (compiling it once keeps the build short).
add_library(roughcool_catch_main STATIC catch_main.cpp)
target_link_libraries(roughcool_catch_main PUBLIC Catch2::Catch2)
target_compile_features(roughcool_catch_main PUBLIC cxx_std_20)

# The sanitized stage of continuous integration (.ci/run): the fast tests of the readers of outside bytes
# (checkpoints, snapshots, materials files and grids, option values), built by the target sanitize-ci and
# selected by the label sanitize-ci (docs/testing.md).
add_custom_target(sanitize-ci)

# roughcool_add_test(NAME SOURCES... LIBS ... [SANITIZE_CI all|<Catch tag>]): one executable per header under test.
# SANITIZE_CI: its tests, or those with the tag, belong to the sanitized stage of continuous integration.
function(roughcool_add_test name)
  cmake_parse_arguments(arg "" "SANITIZE_CI" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE roughcool_catch_main ${arg_LIBS})
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  math(EXPR timeout "300 * ${ROUGHCOOL_TEST_TIMEOUT_FACTOR}")
  # -w NoTests: a test name that ctest cannot pass to Catch (e.g. one with a ";") fails instead of running nothing.
  set(discover TEST_PREFIX "${name}: " EXTRA_ARGS -w NoTests)
  if(NOT arg_SANITIZE_CI)
    catch_discover_tests(${name} ${discover} PROPERTIES TIMEOUT ${timeout})
    return()
  endif()
  add_dependencies(sanitize-ci ${name})
  if(arg_SANITIZE_CI STREQUAL "all")
    catch_discover_tests(${name} ${discover} PROPERTIES TIMEOUT ${timeout} LABELS sanitize-ci)
  else()
    catch_discover_tests(${name} ${discover} TEST_SPEC "${arg_SANITIZE_CI}" TEST_LIST ${name}_ci_tests
                         PROPERTIES TIMEOUT ${timeout} LABELS sanitize-ci)
    catch_discover_tests(${name} ${discover} TEST_SPEC "~${arg_SANITIZE_CI}" PROPERTIES TIMEOUT ${timeout})
  endif()
endfunction()

roughcool_add_test(test_collision SOURCES test_collision.cpp LIBS roughcool::theory)
roughcool_add_test(test_hcs_quadrature SOURCES test_hcs_quadrature.cpp LIBS roughcool::theory)
roughcool_add_test(test_hcs_rates SOURCES test_hcs_rates.cpp LIBS roughcool::theory)
roughcool_add_test(test_hcs_montecarlo SOURCES test_hcs_montecarlo.cpp LIBS roughcool::theory)
roughcool_add_test(test_tagged_spinner SOURCES test_tagged_spinner.cpp LIBS roughcool::theory)
roughcool_add_test(test_sonine SOURCES test_sonine.cpp LIBS roughcool::theory)
roughcool_add_test(test_asymptotic SOURCES test_asymptotic.cpp LIBS roughcool::theory)
roughcool_add_test(test_phase_boundary SOURCES test_phase_boundary.cpp LIBS roughcool::theory)
roughcool_add_test(test_asymptotic_series SOURCES test_asymptotic_series.cpp LIBS roughcool::theory)
roughcool_add_test(test_shear_instability SOURCES test_shear_instability.cpp LIBS roughcool::theory)
roughcool_add_test(test_enskog SOURCES test_enskog.cpp LIBS roughcool::theory)

roughcool_add_test(test_integrators SOURCES test_integrators.cpp LIBS roughcool::theory Threads::Threads)
roughcool_add_test(test_cooling SOURCES test_cooling.cpp LIBS roughcool::theory)
roughcool_add_test(test_small_mu SOURCES test_small_mu.cpp LIBS roughcool::theory)
roughcool_add_test(test_enum_names SOURCES test_enum_names.cpp LIBS roughcool::compare roughcool::sim roughcool::theory)
roughcool_add_test(test_provenance SOURCES test_provenance.cpp LIBS roughcool::theory)
roughcool_add_test(test_output_file SOURCES test_output_file.cpp LIBS roughcool::theory)
roughcool_add_test(test_diagnostics SOURCES test_diagnostics.cpp LIBS roughcool::compare)
roughcool_add_test(test_report SOURCES test_report.cpp LIBS roughcool::compare)
roughcool_add_test(test_run_cost SOURCES test_run_cost.cpp LIBS roughcool::compare)
roughcool_add_test(test_derivation SOURCES test_derivation.cpp LIBS roughcool::compare)
roughcool_add_test(test_sweep SOURCES test_sweep.cpp LIBS roughcool::compare SANITIZE_CI [input])
roughcool_add_test(test_plot SOURCES test_plot.cpp LIBS roughcool::compare)
roughcool_add_test(test_paper SOURCES test_paper.cpp LIBS roughcool::compare)
roughcool_add_test(test_paper_figures SOURCES test_paper_figures.cpp LIBS roughcool::compare)
# The libraries and the program compute: the numbers the paper prints live in docs/paper-printed-values.csv, which
# the build reads; none of them may be typed into theory/, sim/, compare/ or apps/.
add_test(NAME paper_printed_values_only_in_docs
  COMMAND bash -c "! grep -rnF -e 0.10237 -e 0.22942 -e 0.14349 -e 0.26366 -e 0.12340 theory sim compare apps"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Packaging: find_package(roughcool) from an installed tree.
add_test(NAME package_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/run.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer ${CMAKE_CURRENT_BINARY_DIR}/package_consumer_work)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "consumer: a_T = .* ok")

# CLI checks: roughcool_cli_test(NAME CODE PATTERN ARGS...) runs `roughcool ARGS...` and expects exit CODE and
# output matching PATTERN (for CODE 2: exactly one line on stderr, nothing on stdout).
# An argument written <empty> is passed as the empty string (CMake drops empty list elements).
function(roughcool_cli_test name code pattern)
  add_test(NAME cli_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh ${code} ${pattern} -- $<TARGET_FILE:roughcool> ${ARGN}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 120)
endfunction()
# roughcool_cli_file_test(NAME FILE PATTERN ARGS...): `roughcool ARGS...` exits 0 and writes FILE (removed first),
# whose text matches PATTERN.
function(roughcool_cli_file_test name file pattern)
  add_test(NAME cli_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 0 ^ --file ${file} ${pattern} -- $<TARGET_FILE:roughcool>
            ${ARGN}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 120)
endfunction()
# --plot FILE.png of every command that has it: the image is a PNG (signature, size), nothing reaches stderr, and
# the script beside it holds the expected numbers of data rows - the number of points asked for, or the rows of
# the table the command wrote (tests/cli/plot_test.sh).
function(roughcool_plot_test name rows)
  add_test(NAME cli_plot_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_test.sh plot_${name}.png ${rows} -- $<TARGET_FILE:roughcool>
            ${ARGN} --plot plot_${name}.png
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_plot_${name} PROPERTIES TIMEOUT 120)
endfunction()
# One file per command (and output.cmake: where any command's output goes).
foreach(command main cool fig5 fig6 fig7 mu1 phase ratio rates derive report sim dsmc analyze tail sonine sweep output paper)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cli/${command}.cmake)
endforeach()



roughcool_add_test(test_simulation SOURCES test_simulation.cpp LIBS roughcool::sim)
roughcool_add_test(test_run SOURCES test_run.cpp LIBS roughcool::sim SANITIZE_CI all)
roughcool_add_test(test_snapshot SOURCES test_snapshot.cpp LIBS roughcool::sim SANITIZE_CI all)
roughcool_add_test(test_snapshot_hdf5 SOURCES test_snapshot_hdf5.cpp LIBS roughcool::sim HDF5::HDF5 SANITIZE_CI all)
roughcool_add_test(test_analyze SOURCES test_analyze.cpp LIBS roughcool::compare)
roughcool_add_test(test_protocol SOURCES test_protocol.cpp LIBS roughcool::sim SANITIZE_CI all)
roughcool_add_test(test_dsmc SOURCES test_dsmc.cpp LIBS roughcool::sim)

# Fuzz targets and the replay of their corpus (tests/fuzz).
add_subdirectory(fuzz)

roughcool_scale_test_timeouts()
