# The Python module's tests, run by ctest: pytest on each test file, the example script, the install.
# Nothing is written into the source tree (no bytecode, no pytest cache).
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest, scipy" RESULT_VARIABLE roughcool_pytest_rc
                OUTPUT_QUIET ERROR_QUIET)
set(roughcool_python_env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
if(TARGET roughcool)
  list(APPEND roughcool_python_env ROUGHCOOL_EXE=$<TARGET_FILE:roughcool>)
endif()

# What the README promises after the build.
add_test(NAME python_import
  COMMAND ${CMAKE_COMMAND} -E env ${roughcool_python_env} ${Python3_EXECUTABLE} -c
          "import roughcool; print('roughcool', roughcool.__version__)")
set_tests_properties(python_import PROPERTIES PASS_REGULAR_EXPRESSION "^roughcool ${PROJECT_VERSION}")

if(NOT roughcool_pytest_rc EQUAL 0)
  message(STATUS "roughcool: Python tests not added (${Python3_EXECUTABLE} lacks pytest or scipy; "
                 "Debian 12: apt-get install python3-pytest python3-scipy)")
  return()
endif()
foreach(name rates cool phase sim analyze tail sonine)
  add_test(NAME python_test_${name}
    COMMAND ${CMAKE_COMMAND} -E env ${roughcool_python_env} ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_test_${name} PROPERTIES TIMEOUT 300)
endforeach()

# The example makes its figure (in the build tree); the examples of docs/python.md print what the page shows.
add_test(NAME python_example
  COMMAND ${CMAKE_COMMAND} -E env ${roughcool_python_env} ${Python3_EXECUTABLE}
          ${CMAKE_CURRENT_SOURCE_DIR}/examples/cooling_and_phase.py ${CMAKE_CURRENT_BINARY_DIR}/cooling_and_phase.png
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_example PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "wrote .*cooling_and_phase.png")
add_test(NAME python_docs
  COMMAND ${CMAKE_COMMAND} -E env ${roughcool_python_env} ${Python3_EXECUTABLE} -m doctest
          ${PROJECT_SOURCE_DIR}/docs/python.md
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_docs PROPERTIES TIMEOUT 300)
# The shell commands of docs/python.md, as shown, from a directory laid out like the source tree after the README's
# build (build/ the build tree, python/ the sources): the figure goes into the build tree. The page has no roughcool
# command, so the program is not needed.
add_test(NAME python_docs_commands
  COMMAND bash -c "rm -rf docs_commands && mkdir docs_commands && cd docs_commands && \
ln -s '${PROJECT_BINARY_DIR}' build && ln -s '${CMAKE_CURRENT_SOURCE_DIR}' python && \
DOC_SHELL=1 bash '${PROJECT_SOURCE_DIR}/tests/cli/doc_console.sh' no-roughcool-command '${PROJECT_SOURCE_DIR}/docs/python.md'"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_docs_commands PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "all 2 commands print")

# `cmake --install` puts an importable package under the prefix.
add_test(NAME python_install
  COMMAND bash -c "rm -rf \"$1\" && cmake --install \"$2\" --prefix \"$1\" --component python >/dev/null && \
cd \"$1\" && PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=\"$1/$3\" \"$4\" -c 'import roughcool; print(roughcool.__file__)'"
          _ ${CMAKE_CURRENT_BINARY_DIR}/install_test ${PROJECT_BINARY_DIR} ${ROUGHCOOL_PYTHON_INSTALL_DIR}
          ${Python3_EXECUTABLE})
set_tests_properties(python_install PROPERTIES PASS_REGULAR_EXPRESSION "install_test/.*roughcool/__init__.py")
