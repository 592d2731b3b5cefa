# SPDX-License-Identifier: BSD-3-Clause
# The installed program (cmake --install, the desktop entry, MIME types, the
# man page) and the Debian package, each check its own entry. Not in the
# sanitizer build: what is installed there is not what users get.
if(NOT QUATVIEW_SANITIZE AND QUATVIEW_DESKTOP_FILES)
  foreach(check layout runs-anywhere desktop-entry mime man-page appstream deb lintian)
    add_test(NAME install.${check}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${check} ${PROJECT_BINARY_DIR}
              ${PROJECT_SOURCE_DIR})
    # One `cmake --install` of the build tree at a time (it writes the
    # tree's install_manifest.txt).
    set_tests_properties(install.${check} PROPERTIES LABELS "install" SKIP_RETURN_CODE 77
                         TIMEOUT 300 RESOURCE_LOCK quatview_build_install)
  endforeach()
  # cpack runs the whole install and strips: alone, not beside the others.
  set_tests_properties(install.deb install.lintian PROPERTIES RUN_SERIAL TRUE)
endif()
