# SPDX-License-Identifier: MIT
# The editor is motioncuts::ui; this executable parses the command line, starts it, and holds
# the modes that drive a finished window from outside: --screenshot and the benchmarks.
add_executable(motioncuts main.cpp
    screenshot_runner.h screenshot_runner.cpp
    response_benchmark.h response_benchmark.cpp
    library_benchmark.h library_benchmark.cpp
    gui_stall_meter.h gui_stall_meter.cpp)
target_link_libraries(motioncuts PRIVATE motioncuts::ui motioncuts::warnings)
target_compile_definitions(motioncuts PRIVATE MOTIONCUTS_APP_VERSION="${PROJECT_VERSION}")
target_include_directories(motioncuts PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(motioncuts PROPERTIES AUTOMOC ON)
