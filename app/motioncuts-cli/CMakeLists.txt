# SPDX-License-Identifier: MIT
# Subcommands live in a library so tests can call them in-process; main.cpp only dispatches.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(motioncuts_cli_commands STATIC
    command_line.cpp
    clip_options.cpp
    segmentation_options.cpp
    terminal_progress.cpp
    json_report.cpp
    info_command.cpp
    export_command.cpp
    segment_command.cpp
    evaluate_command.cpp
    evaluate_splices_command.cpp
    batch_command.cpp
    library_command.cpp
    export_library_command.cpp
    bench_command.cpp
    make_demo_command.cpp)
target_include_directories(motioncuts_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motioncuts_cli_commands PUBLIC motioncuts::core motioncuts::core_library CLI11::CLI11 nlohmann_json::nlohmann_json
    PRIVATE motioncuts::warnings)
# --version reports the project's version, so it cannot drift from CMakeLists.txt.
target_compile_definitions(motioncuts_cli_commands PRIVATE MOTIONCUTS_VERSION="${PROJECT_VERSION}")
add_library(motioncuts::cli_commands ALIAS motioncuts_cli_commands)

add_executable(motioncuts-cli main.cpp)
target_link_libraries(motioncuts-cli PRIVATE motioncuts_cli_commands motioncuts::warnings)
# Start-up: a dynamically linked binary spends ~3 ms (2-core EPYC VM) before main() loading
# libstdc++ and resolving its symbols; linked statically, `--version` costs about what
# /bin/true costs. The release presets turn this on; the test and sanitizer builds do not.
if(MOTIONCUTS_STATIC_CLI AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(motioncuts-cli PRIVATE -static)
endif()
