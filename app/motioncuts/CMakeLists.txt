# SPDX-License-Identifier: MIT
# The editor is motioncuts::ui; this executable only parses the command line and starts it.
add_executable(motioncuts main.cpp)
target_link_libraries(motioncuts PRIVATE motioncuts::ui motioncuts::warnings)
target_compile_definitions(motioncuts PRIVATE MOTIONCUTS_APP_VERSION="${PROJECT_VERSION}")
set_target_properties(motioncuts PROPERTIES AUTOMOC ON)
