# Benchmarks: built with the project, never run by ctest. Results and commands: docs/bench/*.md.
add_executable(bench_integrators bench_integrators.cpp)
target_link_libraries(bench_integrators PRIVATE roughcool::theory fmt::fmt Boost::headers)
target_compile_options(bench_integrators PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
