# CLI tests of the roughcool command itself, included from tests/CMakeLists.txt.
# An unknown command said "A subcommand is required"; it must say that the command is unknown and list them.
roughcool_cli_test(unknown_command_is_named 2 "unknown command 'foo': the commands are .*cool.*rates" foo)
# docs/cli.md is the program's own reference: it must be what `roughcool help-markdown` prints now.
add_test(NAME cli_docs_cli_md_current
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DDOC=${PROJECT_SOURCE_DIR}/docs/cli.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs_current.cmake)
# An empty first word said "A subcommand is required" (a list would drop the empty argument: add_test keeps it).
add_test(NAME cli_empty_command_word_lists_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 2 "unknown command '': the commands are .*cool" --
                 $<TARGET_FILE:roughcool> "")
# The same command and options as the pages show them: every --plot line of the documentation draws its image
# (run in a scratch directory).
add_test(NAME cli_plot_docs_commands
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/doc_plots.sh $<TARGET_FILE:roughcool> ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_test.sh
          ${CMAKE_CURRENT_BINARY_DIR}/plot_docs ${PROJECT_SOURCE_DIR}/docs
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_plot_docs_commands PROPERTIES TIMEOUT 300)
# CLI11's own words reached the user: "A subcommand is required", "The following argument was not expected: extra",
# "--eps: 1 required FLOAT missing", "--eps: At Most 1 required but received 2".
roughcool_cli_test(no_command_lists_commands 2 "^roughcool: error: no command given: the commands are .*cool.* \\(roughcool --help says what each does\\)")
roughcool_cli_test(unexpected_positional_named 2 "unexpected argument 'extra' for cool: cool takes options only \\(roughcool cool --help\\)" cool extra)
roughcool_cli_test(unknown_option_named 2 "unknown option '--bogus' for cool \\(its options: roughcool cool --help\\)" cool --bogus 1)
roughcool_cli_test(option_value_missing 2 "--eps: a value is missing after it" cool --eps)
roughcool_cli_test(option_given_twice 2 "--eps: given more than once. give it once \\(roughcool cool --help\\)" cool --eps 1 --eps 0.5)
# The README's sim and analyze commands, as it shows them.
add_test(NAME cli_readme_commands
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_readme -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme.cmake)
set_tests_properties(cli_readme_commands PROPERTIES TIMEOUT 300)
