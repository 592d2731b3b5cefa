# SPDX-License-Identifier: BSD-3-Clause
# What `cmake --install` lays out and `cpack -G DEB` packages: the
# executable, the desktop entry, the MIME types, the icon, a man page made
# from --help at build time (so it never drifts), the AppStream metadata and
# its screenshot, the changelog, the copyright file, and the docs.
include(GNUInstallDirs)

option(QUATVIEW_DESKTOP_FILES
       "Build the man page and icon sizes for install (needs help2man and rsvg-convert)" ON)

set(desktop_dir ${PROJECT_SOURCE_DIR}/app/desktop)
install(TARGETS quatview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The installed binary without the compiler's .comment note (what dh_strip
# drops in a Debian build; cpack's strip keeps it).
if(CMAKE_OBJCOPY)
  install(CODE "execute_process(COMMAND ${CMAKE_OBJCOPY} --remove-section=.comment
                \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/quatview\")")
endif()
# The desktop entry's MIME types and their definitions come from the format
# table (data/meshio/MeshFormats.h), written by a tool of the build.
add_executable(make_desktop_files ${desktop_dir}/make_desktop_files.cpp)
target_link_libraries(make_desktop_files PRIVATE quatview_meshio)
quatview_target_options(make_desktop_files)
set(desktop_out ${PROJECT_BINARY_DIR}/desktop)
add_custom_command(OUTPUT ${desktop_out}/quatview.desktop ${desktop_out}/quatview.xml
  COMMAND ${CMAKE_COMMAND} -E make_directory ${desktop_out}
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:make_desktop_files>
          ${desktop_dir}/quatview.desktop.in ${desktop_dir}/quatview-mime.xml.in ${desktop_out}
  DEPENDS make_desktop_files ${desktop_dir}/quatview.desktop.in ${desktop_dir}/quatview-mime.xml.in
  COMMENT "Desktop entry and MIME types from the format table")
add_custom_target(quatview_desktop_entry ALL
  DEPENDS ${desktop_out}/quatview.desktop ${desktop_out}/quatview.xml)
install(FILES ${desktop_out}/quatview.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${desktop_out}/quatview.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES ${desktop_dir}/quatview.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# Debian's machine-readable copyright file: quatview's licence, the colormap
# data's, and those of the libraries it links.
install(FILES ${desktop_dir}/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
# lintian's overrides for the package (each with its reason).
install(FILES ${desktop_dir}/lintian-overrides DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides
        RENAME quatview)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md")

if(QUATVIEW_DESKTOP_FILES)
  find_program(QUATVIEW_HELP2MAN help2man)
  find_program(QUATVIEW_RSVG_CONVERT rsvg-convert)
  if(NOT QUATVIEW_HELP2MAN OR NOT QUATVIEW_RSVG_CONVERT)
    message(FATAL_ERROR "The man page and icons need help2man and rsvg-convert "
                        "(apt-get install help2man librsvg2-bin), or configure with "
                        "-DQUATVIEW_DESKTOP_FILES=OFF")
  endif()
  set(generated ${PROJECT_BINARY_DIR}/desktop)
  set(outputs "")
  foreach(px 16 24 32 48 64 128 256)
    set(png ${generated}/icons/${px}x${px}/quatview.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}/icons/${px}x${px}
      COMMAND ${QUATVIEW_RSVG_CONVERT} -w ${px} -h ${px} -o ${png} ${desktop_dir}/quatview.svg
      DEPENDS ${desktop_dir}/quatview.svg
      COMMENT "Icon ${px}x${px}")
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${px}x${px}/apps)
    list(APPEND outputs ${png})
  endforeach()
  # help2man runs `quatview --help` and `--version`, which need no display;
  # a sanitizer build's leak report must not fail it. Installed gzipped, as
  # Debian policy wants (gzip -9n: no name or time stamp, the same bytes on
  # every build).
  find_program(QUATVIEW_GZIP gzip REQUIRED)
  set(man ${generated}/quatview.1)
  add_custom_command(OUTPUT ${man}.gz
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            ${QUATVIEW_HELP2MAN} --no-info --section=1
            "--name=mesh inspector with a quaternion virtual trackball"
            --include=${desktop_dir}/quatview.h2m --output=${man} $<TARGET_FILE:quatview>
    COMMAND ${QUATVIEW_GZIP} -9nf ${man}
    DEPENDS quatview ${desktop_dir}/quatview.h2m
    COMMENT "Man page quatview.1.gz from --help")
  install(FILES ${man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  list(APPEND outputs ${man}.gz)

  # The AppStream screenshot: a batch render of the sample, 16:9 at the size
  # software centres show.
  set(shot_w 1248)
  set(shot_h 702)
  set(screenshot ${generated}/screenshots/quatview-${PROJECT_VERSION}.png)
  add_custom_command(OUTPUT ${screenshot}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}/screenshots
    COMMAND ${desktop_dir}/render-screenshot.sh $<TARGET_FILE:quatview> ${screenshot}
            ${shot_w}x${shot_h}
    DEPENDS quatview ${desktop_dir}/render-screenshot.sh
    COMMENT "AppStream screenshot from a batch render of the sample")
  install(FILES ${screenshot} DESTINATION ${CMAKE_INSTALL_DATADIR}/quatview/screenshots)
  list(APPEND outputs ${screenshot})

  # The Debian changelog and the AppStream metadata, from CHANGELOG.md; the
  # script refuses a changelog whose newest release is not PROJECT_VERSION.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(release_outputs ${generated}/changelog.gz ${generated}/io.github.quatview.metainfo.xml)
  add_custom_command(OUTPUT ${release_outputs}
    COMMAND ${Python3_EXECUTABLE} ${desktop_dir}/make_release_files.py
            ${PROJECT_SOURCE_DIR}/CHANGELOG.md ${PROJECT_VERSION} ${desktop_out}/quatview.desktop
            ${desktop_dir}/io.github.quatview.metainfo.xml.in ${generated} ${shot_w} ${shot_h}
    COMMAND ${QUATVIEW_GZIP} -9nf ${generated}/changelog
    DEPENDS ${desktop_dir}/make_release_files.py ${PROJECT_SOURCE_DIR}/CHANGELOG.md
            ${desktop_out}/quatview.desktop ${desktop_dir}/io.github.quatview.metainfo.xml.in
    COMMENT "Debian changelog and AppStream metadata from CHANGELOG.md")
  install(FILES ${generated}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(FILES ${generated}/io.github.quatview.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  list(APPEND outputs ${release_outputs})
  add_custom_target(quatview_desktop_files ALL DEPENDS ${outputs})
endif()

# cpack -G DEB: quatview_<version>_amd64.deb, Depends from the libraries the
# executable links (dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME quatview)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "mesh inspector with a quaternion virtual trackball")
set(CPACK_PACKAGE_DESCRIPTION
    "quatview opens OBJ, OFF, PLY, STL and OpenMesh files in a Qt window with VTK\n"
    "render views, navigated by a quaternion virtual trackball. Objects can be\n"
    "picked and moved in view space, sheared and scaled; camera sessions are\n"
    "recorded, replayed and exported to images, video or a ParaView script.")
set(QUATVIEW_PACKAGE_MAINTAINER "quatview developers <maintainers@quatview.invalid>"
    CACHE STRING "The Maintainer field of the Debian package")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${QUATVIEW_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Offscreen rendering of batch mode on a machine without a display.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb, xauth, paraview")
set(CPACK_STRIP_FILES ON)
include(CPack)
