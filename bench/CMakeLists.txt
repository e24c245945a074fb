add_executable(bench_phase bench_phase.cpp)
target_link_libraries(bench_phase PRIVATE roughcool::theory)
target_compile_features(bench_phase PRIVATE cxx_std_20)
