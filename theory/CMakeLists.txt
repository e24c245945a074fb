configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/roughcool/version.hpp @ONLY)

add_library(roughcool_theory
  src/error.cpp
  src/material.cpp
  src/collision.cpp
  src/asymptotic.cpp
  src/phase_boundary.cpp
  src/hcs_rates.cpp
  src/hcs_quadrature.cpp
  src/hcs_montecarlo.cpp
  src/integrators.cpp
  src/cooling.cpp
)
add_library(roughcool::theory ALIAS roughcool_theory)
set_target_properties(roughcool_theory PROPERTIES EXPORT_NAME theory OUTPUT_NAME roughcool_theory)
target_compile_features(roughcool_theory PUBLIC cxx_std_20)
target_compile_options(roughcool_theory PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
target_include_directories(roughcool_theory PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(roughcool_theory
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE fmt::fmt GSL::gsl roughcool_sundials_cvode)

install(TARGETS roughcool_theory EXPORT roughcoolTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/roughcool DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/roughcool/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roughcool)
