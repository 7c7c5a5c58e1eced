# SPDX-License-Identifier: MIT
# Runs the real motioncuts-cli binary, so exit codes and stderr are tested as users see them.
motioncuts_add_test(motioncuts_cli_test
  SOURCES motioncuts_cli_test.cpp
  LIBS motioncuts::core_io motioncuts::core_eval)
target_compile_definitions(motioncuts_cli_test PRIVATE MOTIONCUTS_CLI_PATH="$<TARGET_FILE:motioncuts-cli>")
add_dependencies(motioncuts_cli_test motioncuts-cli)
