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
roughcool_add_test(test_integrators SOURCES test_integrators.cpp LIBS roughcool::theory Threads::Threads)
