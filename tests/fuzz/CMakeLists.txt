# Fuzz targets of every reader of outside bytes (docs/testing.md). Each target is one source defining
# LLVMFuzzerTestOneInput; it is built twice:
#  * fuzz_replay_<target> (every build): replay_main.cpp feeds it each file of corpus/<target> (the test
#    fuzz_replay_<target>) and each input of regressions/<target>/ that once failed (one test each, named
#    fuzz_regression_<target>_<what broke>); the count it prints may follow what the sanitizers print (a warning, the
#    suppressions used);
#  * fuzz_<target> (ROUGHCOOL_FUZZ=ON, Clang): linked with libFuzzer, for fuzzing; the test fuzz_run_<target>
#    makes a short run of it, as docs/testing.md shows, with new inputs kept in the build tree.
set(roughcool_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

# roughcool_fuzz_target(NAME [SOURCES...] [INCLUDES...] LIBS ...)
function(roughcool_fuzz_target name)
  cmake_parse_arguments(arg "" "" "SOURCES;INCLUDES;LIBS" ${ARGN})
  add_executable(fuzz_replay_${name} fuzz_${name}.cpp replay_main.cpp ${arg_SOURCES})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${arg_LIBS})
  target_include_directories(fuzz_replay_${name} PRIVATE ${arg_INCLUDES})
  target_compile_options(fuzz_replay_${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  add_dependencies(sanitize-ci fuzz_replay_${name})
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_replay_${name} ${roughcool_fuzz_dir}/corpus/${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "(^|\n)replayed [1-9]"
                       ENVIRONMENT TMPDIR=${CMAKE_CURRENT_BINARY_DIR} LABELS sanitize-ci)
  file(GLOB regressions ${roughcool_fuzz_dir}/regressions/${name}/*)
  foreach(input IN LISTS regressions)
    get_filename_component(what ${input} NAME)
    add_test(NAME fuzz_regression_${name}_${what} COMMAND fuzz_replay_${name} ${input}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(fuzz_regression_${name}_${what} PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "(^|\n)replayed 1 "
                         ENVIRONMENT TMPDIR=${CMAKE_CURRENT_BINARY_DIR} LABELS sanitize-ci)
  endforeach()
  if(ROUGHCOOL_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp ${arg_SOURCES})
    target_link_libraries(fuzz_${name} PRIVATE ${arg_LIBS})
    target_include_directories(fuzz_${name} PRIVATE ${arg_INCLUDES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(new_inputs ${CMAKE_CURRENT_BINARY_DIR}/corpus-${name})
    add_test(NAME fuzz_run_${name}
             COMMAND bash -c "mkdir -p '${new_inputs}' && exec \"$0\" -runs=2000 '${new_inputs}' '${roughcool_fuzz_dir}/corpus/${name}'"
                     $<TARGET_FILE:fuzz_${name}>
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(fuzz_run_${name} PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "Done 2000 runs"
                         ENVIRONMENT TMPDIR=${CMAKE_CURRENT_BINARY_DIR})
  endif()
endfunction()

roughcool_fuzz_target(snapshot LIBS roughcool::sim)
roughcool_fuzz_target(snapshot_hdf5 LIBS roughcool::sim HDF5::HDF5)
roughcool_fuzz_target(snapshot_hdf5_layout LIBS roughcool::sim HDF5::HDF5)
roughcool_fuzz_target(checkpoint_file LIBS roughcool::sim)
roughcool_fuzz_target(checkpoint LIBS roughcool::sim)
# The option parsing of the command line, compiled from its source (apps/ is a program, not a library).
roughcool_fuzz_target(cli_numbers SOURCES ${PROJECT_SOURCE_DIR}/apps/cli_common.cpp
                      INCLUDES ${PROJECT_SOURCE_DIR}/apps LIBS roughcool::theory CLI11::CLI11 fmt::fmt)
roughcool_fuzz_target(sweep_spec LIBS roughcool::compare)

# The checkpoint regressions that `roughcool sim --resume` must refuse (one line, exit 2, the run's files kept).
foreach(what hotter_than_its_start_ran_without_end nan_velocity_gave_internal_error velocity_scale_beyond_double_range_ran_without_end
             sphere_outside_its_cell_was_accepted)
  add_test(NAME cli_resume_${what}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool>
                   -DINPUT=${roughcool_fuzz_dir}/regressions/checkpoint/resume_${what}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_resume_${what} -P ${roughcool_fuzz_dir}/resume_refused.cmake)
  set_tests_properties(cli_resume_${what} PROPERTIES TIMEOUT 120)
endforeach()

# A snapshot whose HDF5 file, behind a valid frame, would make the HDF5 library loop forever: refused in one line.
add_test(NAME cli_analyze_hdf5_global_heap_free_space_of_size_zero_hung_the_library
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 2 "is corrupt \\(the global heap of its HDF5 file\\)"
                 -- $<TARGET_FILE:roughcool> analyze
                 ${roughcool_fuzz_dir}/regressions/snapshot/framed_hdf5_global_heap_free_space_of_size_zero_hung_the_library
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_analyze_hdf5_global_heap_free_space_of_size_zero_hung_the_library PROPERTIES TIMEOUT 60)

add_executable(fuzz_make_corpus make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE roughcool::sim)

# The commands of docs/testing.md.
add_test(NAME docs_testing_commands
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DBIN=${PROJECT_BINARY_DIR} -DFUZZ=${ROUGHCOOL_FUZZ}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_commands.cmake)
set_tests_properties(docs_testing_commands PROPERTIES TIMEOUT 300 ENVIRONMENT TMPDIR=${CMAKE_CURRENT_BINARY_DIR})

roughcool_scale_test_timeouts()
