# CLI tests of the roughcool command itself, included from tests/CMakeLists.txt.
# An unknown command said "A subcommand is required"; it must say that the command is unknown and list them.
roughcool_cli_test(unknown_command_is_named 2 "unknown command 'foo': the commands are .*cool.*rates" foo)
