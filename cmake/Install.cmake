# install() rules and the Debian package (issue 24 item 1; docs/install.md).
#
#   PREFIX/bin/stereo-vp                          the tool
#   PREFIX/share/stereo-vp/                       zedboard.yml, zc706.yml, devices/, profiles/
#                                                 (found relative to the executable: util/install_paths.h)
#   PREFIX/LIBDIR/stereo-vp/libsvp_video.so       the video input module (run --video)
#   PREFIX/share/man/man1/stereo-vp.1.gz          the man page, from --help (help2man)
#   PREFIX/SVP_PYTHON_INSTALL_DIR/stereo_vp/      the Python module (python/CMakeLists.txt)
#
# `make deb` (cpack -G DEB in the build tree) packs them with PREFIX=/usr: the Python module
# then lands in /usr/lib/python3/dist-packages, where Debian's python3 finds it.
# The reference data (shared/) is not installed: an installed stereo-vp takes --shared DIR or
# $SVP_SHARED_DIR for accuracy, agreement, regress and run --quality.

# `make install` and cpack's preinstall step do not build `all` first: the package test runs
# cpack while other tests run, and must not relink what they run (build first: make deb does)
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
install(TARGETS stereo-vp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS svp_video LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/stereo-vp)
install(FILES platform/zedboard.yml platform/zc706.yml DESTINATION ${CMAKE_INSTALL_DATADIR}/stereo-vp)
install(DIRECTORY platform/devices platform/profiles DESTINATION ${CMAKE_INSTALL_DATADIR}/stereo-vp
        FILES_MATCHING PATTERN "*.yml")

# The man page: help2man over `stereo-vp --help` / `--version` (Debian help2man, scripts/install-deps.sh)
find_program(HELP2MAN help2man)
find_program(GZIP gzip)
if(NOT SVP_SANITIZE STREQUAL "")
  # an instrumented build is no package: its binary is not run at build time for the man page
  message(STATUS "stereo-vp man page: not made under SVP_SANITIZE=${SVP_SANITIZE}")
elseif(HELP2MAN AND GZIP)
  set(SVP_MAN ${CMAKE_BINARY_DIR}/stereo-vp.1.gz)
  add_custom_command(OUTPUT ${SVP_MAN}
    # run as `stereo-vp` from PATH, so the usage line names the command, not the build folder
    COMMAND ${CMAKE_COMMAND} -E env "PATH=$<TARGET_FILE_DIR:stereo-vp>:/usr/bin:/bin"
            ${HELP2MAN} --no-info --section=1 --source=stereo-vp
            "--name=virtual platform of a stereo-vision SoC (SystemC/TLM-2.0)"
            --output=${CMAKE_BINARY_DIR}/stereo-vp.1 stereo-vp
    COMMAND ${GZIP} -9nf ${CMAKE_BINARY_DIR}/stereo-vp.1
    DEPENDS stereo-vp
    COMMENT "stereo-vp.1.gz (help2man from --help)" VERBATIM)
  add_custom_target(svp_man ALL DEPENDS ${SVP_MAN})
  install(FILES ${SVP_MAN} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "stereo-vp man page: skipped (needs help2man: scripts/install-deps.sh installs it)")
endif()

# The Debian package: `make deb`, or `cpack -G DEB` in the build tree
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME stereo-vp)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "virtual platform of a stereo-vision SoC (SystemC/TLM-2.0)")
set(CPACK_PACKAGE_DESCRIPTION "The stereo-vp tool simulates the ZedBoard/ZC706 stereo-vision SoC \
(camera, rectification, SGM, VGA) in SystemC/TLM-2.0 with its golden models, and the stereo_vp \
Python module runs the golden models on numpy arrays.")
set(CPACK_PACKAGE_CONTACT "stereo-vp maintainers <stereo-vp@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)               # stereo-vp_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)                # Depends from dpkg-shlibdeps over the ELF files
if(SVP_DEB_PY_DEPENDS)  # python/CMakeLists.txt: the python3 the module is built for, numpy
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${SVP_DEB_PY_DEPENDS}")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-cffi")  # stereo_vp.pynq's Xlnk buffers
endif()
set(CPACK_STRIP_FILES ON)
include(CPack)

# The package built, unpacked into a temporary root and run from there (tests/install/deb.sh):
# the plain build only (a sanitizer build is no package), with the module and the man page.
if(SVP_SANITIZE STREQUAL "" AND TARGET stereo_vp_core)
  add_test(NAME install_deb COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/deb.sh ${CMAKE_BINARY_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(install_deb PROPERTIES TIMEOUT 120)
endif()
