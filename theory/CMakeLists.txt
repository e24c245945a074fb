# roughcool::theory — the collision rule, HCS rates, cooling curves, asymptotic states and phase boundaries.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/roughcool/version.hpp @ONLY)

roughcool_add_library(theory
  SOURCES
    src/error.cpp
    src/material.cpp
    src/collision.cpp
    src/asymptotic.cpp
    src/phase_boundary.cpp
    src/hcs_rates.cpp
    src/hcs_quadrature.cpp
    src/hcs_montecarlo.cpp
    src/tagged_spinner.cpp
    src/sonine.cpp
    src/integrators.cpp
    src/ode_rk4.cpp
    src/ode_cvode.cpp
    src/ode_gsl.cpp
    src/small_mu.cpp
    src/cooling.cpp
    src/provenance.cpp
    src/output_file.cpp
    src/shear_instability.cpp
  PUBLIC_LIBS Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json
  PRIVATE_LIBS fmt::fmt GSL::gsl Threads::Threads roughcool_sundials_cvode
  EXTRA_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/roughcool/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roughcool)
