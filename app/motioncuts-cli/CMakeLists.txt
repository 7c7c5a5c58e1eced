# SPDX-License-Identifier: MIT
# Subcommands live in a library so tests can call them in-process; main.cpp only dispatches.
add_library(motioncuts_cli_commands STATIC
    arguments.cpp
    clip_options.cpp
    info_command.cpp
    export_command.cpp
    segment_command.cpp
    evaluate_command.cpp
    evaluate_splices_command.cpp
    batch_command.cpp
    bench_command.cpp
    make_demo_command.cpp)
target_include_directories(motioncuts_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motioncuts_cli_commands PUBLIC motioncuts::core PRIVATE motioncuts::warnings)

add_executable(motioncuts-cli main.cpp)
target_link_libraries(motioncuts-cli PRIVATE motioncuts_cli_commands motioncuts::warnings)
