# SPDX-License-Identifier: MIT
# What `cmake --install` puts beside the core's CMake package (core/CMakeLists.txt):
#   bin/motioncuts, bin/motioncuts-cli                              component runtime
#   share/motioncuts/data/demo.{amc,asf}, demo_groundtruth.csv      (ui/data_paths.cpp looks in
#                                                                    ../share/motioncuts/data)
#   share/applications, share/metainfo, share/mime/packages, share/icons/hicolor/scalable/apps
#   share/man/man1/motioncuts.1.gz, motioncuts-cli.1.gz (help2man, from --help)
#   share/doc/motioncuts/copyright
# The shaders and the window icon are compiled into the editor (Qt resources).

# The AppStream release entry for PROJECT_VERSION: bump together with project(VERSION).
set(MOTIONCUTS_RELEASE_DATE 2026-12-17)
set(app_id io.github.motioncuts.MotionCuts)

install(FILES ${PROJECT_SOURCE_DIR}/data/demo.amc ${PROJECT_SOURCE_DIR}/data/demo.asf
    ${PROJECT_SOURCE_DIR}/data/demo_groundtruth.csv
    DESTINATION ${CMAKE_INSTALL_DATADIR}/motioncuts/data COMPONENT runtime)
if(TARGET motioncuts-cli)
  install(TARGETS motioncuts-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
endif()
if(TARGET motioncuts)
  install(TARGETS motioncuts RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
  install(FILES desktop/${app_id}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
  configure_file(desktop/${app_id}.metainfo.xml.in ${app_id}.metainfo.xml @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${app_id}.metainfo.xml
      DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT runtime)
  install(FILES desktop/${app_id}.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages COMPONENT runtime)
  install(FILES icons/motioncuts.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
      COMPONENT runtime)
endif()
configure_file(copyright copyright @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/motioncuts COMPONENT runtime)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/motioncuts-dev
    COMPONENT development)

# Man pages from each program's --help, at build time (Debian help2man). The editor answers
# --help and --version before it creates any GUI object; offscreen keeps it display-free anyway.
find_program(HELP2MAN help2man)
find_program(GZIP gzip)
option(MOTIONCUTS_MAN_PAGES "Generate man pages with help2man" ON)
if(MOTIONCUTS_MAN_PAGES AND (NOT HELP2MAN OR NOT GZIP))
  message(WARNING "help2man or gzip not found: no man pages (Debian: apt-get install help2man)")
  set(MOTIONCUTS_MAN_PAGES OFF)
endif()
if(MOTIONCUTS_MAN_PAGES)
  set(man_pages "")
  set(man ${CMAKE_CURRENT_BINARY_DIR}/man)
  file(MAKE_DIRECTORY ${man})
  if(TARGET motioncuts-cli)
    add_custom_command(OUTPUT ${man}/motioncuts-cli.1.gz
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:motioncuts-cli>
            -DBASE=${CMAKE_CURRENT_SOURCE_DIR}/man/motioncuts-cli.h2m -DOUTPUT=${man}/motioncuts-cli.h2m
            -P ${CMAKE_CURRENT_SOURCE_DIR}/man/command_help.cmake
        COMMAND ${HELP2MAN} --no-info --section=1 --include=${man}/motioncuts-cli.h2m
            --output=${man}/motioncuts-cli.1 $<TARGET_FILE:motioncuts-cli>
        COMMAND ${GZIP} -9nf ${man}/motioncuts-cli.1
        DEPENDS motioncuts-cli man/motioncuts-cli.h2m man/command_help.cmake
        COMMENT "Generating the motioncuts-cli(1) man page" VERBATIM)
    list(APPEND man_pages ${man}/motioncuts-cli.1.gz)
  endif()
  if(TARGET motioncuts)
    add_custom_command(OUTPUT ${man}/motioncuts.1.gz
        COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
            ${HELP2MAN} --no-info --section=1 --include=${CMAKE_CURRENT_SOURCE_DIR}/man/motioncuts.h2m
            --output=${man}/motioncuts.1 $<TARGET_FILE:motioncuts>
        COMMAND ${GZIP} -9nf ${man}/motioncuts.1
        DEPENDS motioncuts man/motioncuts.h2m
        COMMENT "Generating the motioncuts(1) man page" VERBATIM)
    list(APPEND man_pages ${man}/motioncuts.1.gz)
  endif()
  add_custom_target(motioncuts_man_pages ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
endif()
