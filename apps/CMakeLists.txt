add_executable(roughcool
  main.cpp
  cli_common.cpp
  output.cpp
  series_output.cpp
  cmd_cool.cpp
  cmd_fig7.cpp
  cmd_report.cpp
  cmd_derive.cpp
  cmd_rates.cpp
  cmd_ratio.cpp
  cmd_mu1.cpp
  cmd_phase.cpp
  cmd_fig5.cpp
  cmd_fig6.cpp
  cmd_sim.cpp
  cmd_dsmc.cpp
  cmd_analyze.cpp
  help_markdown.cpp
)
target_compile_features(roughcool PRIVATE cxx_std_20)
# CLI11 and nlohmann/json are header-only and dominate the compile time of every cmd_*.cpp.
target_precompile_headers(roughcool PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/format.h>)
target_compile_options(roughcool PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
target_link_libraries(roughcool PRIVATE roughcool::theory CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_link_libraries(roughcool PRIVATE roughcool::sim roughcool::compare)
install(TARGETS roughcool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
