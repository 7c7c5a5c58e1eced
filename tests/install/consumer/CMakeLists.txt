# SPDX-License-Identifier: MIT
# A project outside MotionCuts that uses its installed core (tests/install/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)
project(MotionCutsConsumer LANGUAGES CXX)

find_package(MotionCuts 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE MotionCuts::core)
