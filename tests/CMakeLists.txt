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
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 300)
endfunction()

roughcool_add_test(test_collision SOURCES test_collision.cpp LIBS roughcool::theory)
roughcool_add_test(test_integrators SOURCES test_integrators.cpp LIBS roughcool::theory)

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
