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

# Every `motioncuts-cli ...` line of README.md's sh blocks, run against the built binary.
motioncuts_add_test(readme_examples_test
  SOURCES readme_examples_test.cpp
  PROPERTIES TIMEOUT 600)
target_compile_definitions(readme_examples_test PRIVATE MOTIONCUTS_CLI_PATH="$<TARGET_FILE:motioncuts-cli>"
    MOTIONCUTS_README_PATH="${PROJECT_SOURCE_DIR}/README.md")
add_dependencies(readme_examples_test motioncuts-cli)
# The tests are discovered from README.md when the binary is built: rebuild it when README.md changes.
set_source_files_properties(readme_examples_test.cpp PROPERTIES OBJECT_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)

# export, segment and batch in-process through every injected write fault.
motioncuts_add_test(cli_write_faults_test
  SOURCES cli_write_faults_test.cpp
  LIBS motioncuts::core_io motioncuts::cli_commands)
