# CLI tests of the roughcool command itself, included from tests/CMakeLists.txt.
# An unknown command said "A subcommand is required"; it must say that the command is unknown and list them.
roughcool_cli_test(unknown_command_is_named 2 "unknown command 'foo': the commands are .*cool.*rates" foo)
# docs/cli.md is the program's own reference: it must be what `roughcool help-markdown` prints now.
add_test(NAME cli_docs_cli_md_current
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DDOC=${PROJECT_SOURCE_DIR}/docs/cli.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs_current.cmake)
