# SPDX-License-Identifier: MIT
# The installed tree and the CMake package, as a user of `cmake --install` sees them:
#   motioncuts_install           install this build into a fresh prefix, check its files, then
#                                build and run tests/install/consumer against find_package(MotionCuts)
#   motioncuts_as_subdirectory   configure a parent project holding MotionCuts as a subdirectory
set(work ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME motioncuts_install
    COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${CMAKE_BINARY_DIR}
        -DPREFIX=${work}/prefix
        -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
        -DCONSUMER_BUILD=${work}/consumer-build
        -DDEMO=${PROJECT_SOURCE_DIR}/data/demo.amc
        -DGENERATOR=${CMAKE_GENERATOR}
        -DCXX=${CMAKE_CXX_COMPILER}
        -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
        "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
        "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
        -DHAVE_CLI=$<TARGET_EXISTS:motioncuts-cli>
        -DHAVE_EDITOR=$<TARGET_EXISTS:motioncuts>
        -DHAVE_MAN=$<TARGET_EXISTS:motioncuts_man_pages>
        -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(motioncuts_install PROPERTIES TIMEOUT 600)
if(MOTIONCUTS_GL_TEST_ENVIRONMENT) # ASan: Qt's and Mesa's allocations are not ours to report
  set_property(TEST motioncuts_install APPEND PROPERTY ENVIRONMENT "${MOTIONCUTS_GL_TEST_ENVIRONMENT}")
endif()

add_test(NAME motioncuts_as_subdirectory
    COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/parent -B ${work}/parent-build
        -G ${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
        -DMOTIONCUTS_SOURCE_DIR=${PROJECT_SOURCE_DIR} --fresh)
set_tests_properties(motioncuts_as_subdirectory PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "MotionCuts as a subdirectory: core and CLI only"
    FAIL_REGULAR_EXPRESSION "CMake Error")
