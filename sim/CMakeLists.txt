# roughcool::sim — event-driven simulator (issue 4). Depends on theory's collision rule only.
add_library(roughcool_sim
  src/simulation.cpp
  src/snapshot.cpp
  src/run.cpp
  src/dsmc.cpp
)
add_library(roughcool::sim ALIAS roughcool_sim)
set_target_properties(roughcool_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME roughcool_sim)
target_compile_features(roughcool_sim PUBLIC cxx_std_20)
target_compile_options(roughcool_sim PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
target_include_directories(roughcool_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(roughcool_sim
  PUBLIC roughcool::theory
  PRIVATE fmt::fmt Threads::Threads)

install(TARGETS roughcool_sim EXPORT roughcoolTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/roughcool DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
