# roughcool_add_library(NAME SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...] [EXTRA_INCLUDE dir])
# One library per folder: target roughcool_NAME with alias roughcool::NAME, public headers in NAME/include,
# C++20, warnings, and installation into the exported roughcoolTargets set.
function(roughcool_add_library name)
  cmake_parse_arguments(arg "" "EXTRA_INCLUDE" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target roughcool_${name})
  add_library(${target} ${arg_SOURCES})
  add_library(roughcool::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(arg_EXTRA_INCLUDE)
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${arg_EXTRA_INCLUDE}>)
  endif()
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC_LIBS} PRIVATE ${arg_PRIVATE_LIBS})
  install(TARGETS ${target} EXPORT roughcoolTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/roughcool DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
