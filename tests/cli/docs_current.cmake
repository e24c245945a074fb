# docs/cli.md is written by `roughcool help-markdown`; this fails when the committed page is not what the program
# prints now. Run as: cmake -DEXE=... -DDOC=.../docs/cli.md -P docs_current.cmake
execute_process(COMMAND ${EXE} help-markdown OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "roughcool help-markdown exited with ${rc}")
endif()
file(READ ${DOC} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "docs/cli.md is not current: run `roughcool help-markdown > docs/cli.md` and commit it")
endif()
message(STATUS "docs/cli.md is current")
