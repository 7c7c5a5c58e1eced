# SPDX-License-Identifier: MIT
# The `motioncuts` Python module (pybind11) and its pytest suite (tests/python).
#
# Built against Debian's interpreter by default: /usr/bin/python3 is the Python whose numpy,
# scipy and pytest come from the Debian packages .ci/setup installs. A different first
# `python3` on PATH (pyenv, a venv without numpy) would otherwise be found first; pass
# -DPython_EXECUTABLE=... to choose another one.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for and tested with")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# Found after Python, pybind11 uses that interpreter (its FindPython mode).
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: in a Release build pybind11 would add GCC's -flto, whose objects lld (the linker
# chosen above) cannot read: the module then linked without PyInit_motioncuts.
pybind11_add_module(motioncuts_python MODULE NO_EXTRAS motioncuts_module.cpp)
target_link_libraries(motioncuts_python PRIVATE motioncuts::core motioncuts::warnings)
# `import motioncuts` with PYTHONPATH=<build>/python (the editor's target is `motioncuts`).
set(MOTIONCUTS_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set_target_properties(motioncuts_python PROPERTIES
    OUTPUT_NAME motioncuts
    LIBRARY_OUTPUT_DIRECTORY ${MOTIONCUTS_PYTHON_DIR})
target_compile_definitions(motioncuts_python PRIVATE MOTIONCUTS_VERSION="${PROJECT_VERSION}")

if(MOTIONCUTS_BUILD_TESTS)
  # The README's ```python block and the CLI's answers are part of what the tests check.
  add_test(NAME python
      COMMAND ${Python_EXECUTABLE} -m pytest ${PROJECT_SOURCE_DIR}/tests/python -q -p no:cacheprovider
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(python PROPERTIES
      ENVIRONMENT "PYTHONPATH=${MOTIONCUTS_PYTHON_DIR};MOTIONCUTS_SHARED_DATA=${MOTIONCUTS_SHARED_DATA};MOTIONCUTS_SOURCE_DIR=${PROJECT_SOURCE_DIR};MOTIONCUTS_CLI=$<TARGET_FILE:motioncuts-cli>"
      TIMEOUT 900)
endif()
