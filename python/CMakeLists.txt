# The Python module `roughcool` (pybind11): built when pybind11, the Python headers and NumPy are found for one
# interpreter, into build/python/roughcool/ (PYTHONPATH=build/python), installed into the interpreter's
# site-packages. Debian 12: apt-get install pybind11-dev python3-dev python3-numpy (cmake/install-deps.sh).

# The interpreter: the one given (-DPython3_EXECUTABLE=...), else the first of `python3` on PATH and
# /usr/bin/python3 that imports numpy (a pyenv or conda python3 on PATH often has no numpy; the system one does).
if(NOT Python3_EXECUTABLE)
  find_program(roughcool_path_python3 NAMES python3 NO_CACHE)
  foreach(candidate IN ITEMS ${roughcool_path_python3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "Python interpreter of the roughcool module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "roughcool: Python module not built (needs a python3 with numpy, its headers and pybind11; "
                 "on Debian 12 run: sudo cmake/install-deps.sh)")
  return()
endif()
message(STATUS "roughcool: Python module for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, "
               "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")

# The module links the static libraries into a shared object.
set_target_properties(roughcool_theory roughcool_sim roughcool_compare PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(roughcool_python_dir ${PROJECT_BINARY_DIR}/python/roughcool)
pybind11_add_module(roughcool_python MODULE NO_EXTRAS
  src/module.cpp
  src/bind_theory.cpp
  src/bind_sim.cpp
  src/bind_tail.cpp
  src/bind_sonine.cpp)
target_link_libraries(roughcool_python PRIVATE roughcool::theory roughcool::sim roughcool::compare fmt::fmt)
target_compile_options(roughcool_python PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
set_target_properties(roughcool_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${roughcool_python_dir})

# The pure-Python part of the package, copied next to the extension whenever it changes.
set(roughcool_python_files roughcool/__init__.py)
set(roughcool_python_copies)
foreach(f IN LISTS roughcool_python_files)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/python/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${PROJECT_BINARY_DIR}/python/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND roughcool_python_copies ${PROJECT_BINARY_DIR}/python/${f})
endforeach()
add_custom_target(roughcool_python_package ALL DEPENDS ${roughcool_python_copies})
add_dependencies(roughcool_python roughcool_python_package)

# Installation: into the interpreter's site-packages when that lies under CMAKE_INSTALL_PREFIX (Debian's
# /usr/bin/python3 with the default prefix /usr/local: /usr/local/lib/python3.X/dist-packages), else into
# lib/python3.X/site-packages under the prefix (add it to PYTHONPATH, or set ROUGHCOOL_PYTHON_INSTALL_DIR).
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE roughcool_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${roughcool_platlib}" NORMALIZE roughcool_platlib_under_prefix)
if(roughcool_platlib_under_prefix)
  file(RELATIVE_PATH roughcool_default_site "${CMAKE_INSTALL_PREFIX}" "${roughcool_platlib}")
else()
  set(roughcool_default_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(ROUGHCOOL_PYTHON_INSTALL_DIR "${roughcool_default_site}" CACHE STRING
    "Where `cmake --install` puts the Python package (relative: under the install prefix)")
install(TARGETS roughcool_python LIBRARY DESTINATION ${ROUGHCOOL_PYTHON_INSTALL_DIR}/roughcool COMPONENT python)
install(FILES ${roughcool_python_files} DESTINATION ${ROUGHCOOL_PYTHON_INSTALL_DIR}/roughcool COMPONENT python)

if(ROUGHCOOL_BUILD_TESTS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/tests/tests.cmake)
  roughcool_scale_test_timeouts()
endif()
