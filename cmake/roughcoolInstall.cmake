# Installs the libraries with an exported package so that find_package(roughcool) works.
include(CMakePackageConfigHelpers)
set(roughcool_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/roughcool)
install(EXPORT roughcoolTargets NAMESPACE roughcool:: DESTINATION ${roughcool_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/roughcoolConfig.cmake.in
  ${PROJECT_BINARY_DIR}/roughcoolConfig.cmake INSTALL_DESTINATION ${roughcool_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/roughcoolConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/roughcoolConfig.cmake ${PROJECT_BINARY_DIR}/roughcoolConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/roughcoolFindCVODE.cmake
        DESTINATION ${roughcool_cmake_dir})
