# SPDX-License-Identifier: MIT
# Runs the real motioncuts-cli binary, so exit codes and stderr are tested as users see them;
# the command-line object is also linked so tests can list every declared option.
motioncuts_add_test(motioncuts_cli_test
  SOURCES motioncuts_cli_test.cpp
  LIBS motioncuts::core_io motioncuts::core_eval motioncuts::cli_commands)
target_compile_definitions(motioncuts_cli_test PRIVATE MOTIONCUTS_CLI_PATH="$<TARGET_FILE:motioncuts-cli>"
    MOTIONCUTS_VERSION="${PROJECT_VERSION}")
add_dependencies(motioncuts_cli_test motioncuts-cli)

motioncuts_add_test(terminal_progress_test
  SOURCES terminal_progress_test.cpp
  LIBS motioncuts::cli_commands)
