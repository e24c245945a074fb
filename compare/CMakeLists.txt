# roughcool::compare — theory against simulation: Gaussian-breakdown diagnostics and reports.
add_library(roughcool_compare
  src/diagnostics.cpp
  src/report.cpp
  src/derivation.cpp
)
add_library(roughcool::compare ALIAS roughcool_compare)
set_target_properties(roughcool_compare PROPERTIES EXPORT_NAME compare OUTPUT_NAME roughcool_compare)
target_compile_features(roughcool_compare PUBLIC cxx_std_20)
target_compile_options(roughcool_compare PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
target_include_directories(roughcool_compare PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(roughcool_compare
  PUBLIC roughcool::theory roughcool::sim
  PRIVATE fmt::fmt)

install(TARGETS roughcool_compare EXPORT roughcoolTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/roughcool DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
