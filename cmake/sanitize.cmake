# ROUGHCOOL_SANITIZE: build everything with AddressSanitizer and UndefinedBehaviorSanitizer, stopping at the
# first report (no recovery), so that a test that triggers one fails.
option(ROUGHCOOL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (GCC or Clang)" OFF)
set(roughcool_sanitize_flags -fsanitize=address -fsanitize=undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# ROUGHCOOL_FUZZ: the libFuzzer targets of tests/fuzz (Clang only). Everything is built with the sanitizers and
# libFuzzer's coverage instrumentation; the fuzz programs link libFuzzer's main.
option(ROUGHCOOL_FUZZ "Build the libFuzzer targets (Clang; implies ROUGHCOOL_SANITIZE)" OFF)

if(ROUGHCOOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROUGHCOOL_FUZZ needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(ROUGHCOOL_SANITIZE OR ROUGHCOOL_FUZZ)
  set(roughcool_sanitized ON)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "ROUGHCOOL_SANITIZE needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(${roughcool_sanitize_flags})
  add_link_options(${roughcool_sanitize_flags})
endif()

# roughcool_export_sanitize(TARGETS...): a program linking an installed sanitized library needs the sanitizer
# runtimes, so the exported targets carry the flags (only in the installed package: the build tree has them
# globally).
function(roughcool_export_sanitize)
  if(NOT roughcool_sanitized)
    return()
  endif()
  foreach(target IN LISTS ARGN)
    target_compile_options(${target} INTERFACE "$<INSTALL_INTERFACE:${roughcool_sanitize_flags}>")
    target_link_options(${target} INTERFACE "$<INSTALL_INTERFACE:${roughcool_sanitize_flags}>")
  endforeach()
endfunction()

# ROUGHCOOL_TEST_TIMEOUT_FACTOR: the time limit of every test is multiplied by it. Programs built with the
# sanitizers run 2 to 3 times slower, and more on a loaded machine, so a sanitized build defaults to 4.
if(roughcool_sanitized)
  set(roughcool_default_timeout_factor 4)
else()
  set(roughcool_default_timeout_factor 1)
endif()
set(ROUGHCOOL_TEST_TIMEOUT_FACTOR ${roughcool_default_timeout_factor} CACHE STRING
    "Multiplies the time limit (TIMEOUT) of every test (a whole number, 1 or more)")
if(NOT ROUGHCOOL_TEST_TIMEOUT_FACTOR MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "ROUGHCOOL_TEST_TIMEOUT_FACTOR = '${ROUGHCOOL_TEST_TIMEOUT_FACTOR}': a whole number, 1 or more")
endif()

# roughcool_scale_test_timeouts(): at the end of a directory's tests, multiplies their TIMEOUT by the factor.
function(roughcool_scale_test_timeouts)
  if(ROUGHCOOL_TEST_TIMEOUT_FACTOR EQUAL 1)
    return()
  endif()
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    get_test_property(${test} TIMEOUT timeout)
    if(timeout)
      math(EXPR timeout "${timeout} * ${ROUGHCOOL_TEST_TIMEOUT_FACTOR}")
      set_tests_properties(${test} PROPERTIES TIMEOUT ${timeout})
    endif()
  endforeach()
endfunction()

# roughcool_mpi_test_environment(TESTS...): the tests that start programs with mpirun. Open MPI does not free what
# it allocates in MPI_Init; in a sanitized build LeakSanitizer is told to pass over those leaks (and only those:
# tests/sanitize/lsan.supp).
function(roughcool_mpi_test_environment)
  if(NOT roughcool_sanitized)
    return()
  endif()
  set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitize/lsan.supp:fast_unwind_on_malloc=0:print_suppressions=0")
endfunction()
