# SPDX-License-Identifier: MIT
# cmake -DBUILD_DIR=... -DPREFIX=... (see tests/install/CMakeLists.txt) -P install_test.cmake
# Installs BUILD_DIR into a fresh PREFIX, checks the installed tree, then configures, builds
# and runs the consumer project against the installed MotionCuts package.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "failed (${rc}): ${command}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})

# The files a desktop and a CMake user need.
file(GLOB config ${PREFIX}/lib*/cmake/MotionCuts/MotionCutsConfig.cmake ${PREFIX}/lib/*/cmake/MotionCuts/MotionCutsConfig.cmake)
if(NOT config)
  message(FATAL_ERROR "no lib/cmake/MotionCuts/MotionCutsConfig.cmake in ${PREFIX}")
endif()
set(expected
    include/motioncuts/core/io/clip_loader.h
    include/motioncuts/core/engine/segmentation_engine.h
    share/doc/motioncuts/copyright
    share/motioncuts/data/demo.amc share/motioncuts/data/demo.asf share/motioncuts/data/demo_groundtruth.csv)
set(app share/applications/io.github.motioncuts.MotionCuts)
set(metainfo share/metainfo/io.github.motioncuts.MotionCuts.metainfo.xml)
set(mime share/mime/packages/io.github.motioncuts.MotionCuts.xml)
if(HAVE_CLI)
  list(APPEND expected bin/motioncuts-cli)
  if(HAVE_MAN)
    list(APPEND expected share/man/man1/motioncuts-cli.1.gz)
  endif()
endif()
if(HAVE_EDITOR)
  list(APPEND expected bin/motioncuts ${app}.desktop ${metainfo} ${mime}
      share/icons/hicolor/scalable/apps/motioncuts.svg)
  if(HAVE_MAN)
    list(APPEND expected share/man/man1/motioncuts.1.gz)
  endif()
endif()
foreach(file IN LISTS expected)
  if(NOT EXISTS ${PREFIX}/${file})
    message(FATAL_ERROR "not installed: ${PREFIX}/${file}")
  endif()
endforeach()
file(GLOB_RECURSE stray RELATIVE ${PREFIX} ${PREFIX}/include/core/* ${PREFIX}/share/doc/MotionCuts/*)
if(stray)
  message(FATAL_ERROR "installed outside the package's folders: ${stray}")
endif()

# The installed programs run from the prefix; the editor answers without a display.
if(HAVE_CLI)
  run(${PREFIX}/bin/motioncuts-cli --version)
  if(NOT out MATCHES "^motioncuts-cli [0-9]+\\.[0-9]+")
    message(FATAL_ERROR "motioncuts-cli --version printed: ${out}")
  endif()
  run(${PREFIX}/bin/motioncuts-cli info ${PREFIX}/share/motioncuts/data/demo.amc)
  set(cli_info "${out}")
endif()
if(HAVE_EDITOR)
  run(${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${PREFIX}/bin/motioncuts --version)
endif()
# The desktop files are valid where the validators are installed (Debian desktop-file-utils,
# appstream, shared-mime-info).
if(HAVE_EDITOR)
  find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
  find_program(APPSTREAMCLI appstreamcli)
  find_program(UPDATE_MIME_DATABASE update-mime-database)
  if(DESKTOP_FILE_VALIDATE)
    run(${DESKTOP_FILE_VALIDATE} ${PREFIX}/${app}.desktop)
  endif()
  if(APPSTREAMCLI)
    run(${APPSTREAMCLI} validate --no-net ${PREFIX}/${metainfo})
  endif()
  if(UPDATE_MIME_DATABASE)
    run(${CMAKE_COMMAND} -E env PKGSYSTEM_ENABLE_FSYNC=0 ${UPDATE_MIME_DATABASE} ${PREFIX}/share/mime)
    if(NOT EXISTS ${PREFIX}/share/mime/application/x-motioncuts-project.xml)
      message(FATAL_ERROR "update-mime-database did not register application/x-motioncuts-project")
    endif()
  endif()
endif()

# A consumer project: find_package(MotionCuts) from the prefix alone.
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
run(${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
run(${CONSUMER_BUILD}/consumer ${DEMO})
if(NOT out MATCHES "^([1-9][0-9]*) frames\n$")
  message(FATAL_ERROR "consumer printed: ${out}")
endif()
set(frames ${CMAKE_MATCH_1})
if(DEFINED cli_info AND NOT cli_info MATCHES "\nframes: ${frames}\n")
  message(FATAL_ERROR "consumer read ${frames} frames, motioncuts-cli info says:\n${cli_info}")
endif()
message(STATUS "installed tree complete; consumer read ${frames} frames of ${DEMO}")
