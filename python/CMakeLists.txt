# The stereo_vp Python module (issue 12): pybind11 from Debian (pybind11-dev),
# Debian's python3 with python3-numpy. Optional: without them the rest of the
# project builds and this folder says why it was skipped.
#
# Built into the build tree as a package, used with PYTHONPATH=build/python:
#   build/python/stereo_vp/__init__.py     the Python API (match, remap, load_map, eval, run)
#   build/python/stereo_vp/_core*.so       the golden models on numpy arrays
#   build/python/stereo_vp/_build.py       where build/stereo-vp is (for run())
option(SVP_PYTHON "build the stereo_vp Python module (needs pybind11-dev, python3-dev, python3-numpy)" ON)
if(NOT SVP_PYTHON)
  message(STATUS "stereo_vp Python module: off (SVP_PYTHON=OFF)")
  return()
endif()
# Under a sanitizer the module's instrumented code would need the sanitizer's
# run time in Debian's python3, which is not built with it: the module and its
# tests are left to the plain build (make test runs them).
if(NOT SVP_SANITIZE STREQUAL "")
  message(STATUS "stereo_vp Python module: not built under SVP_SANITIZE=${SVP_SANITIZE} (python3 is not instrumented)")
  return()
endif()

# Debian's interpreter by default: python3-numpy and pybind11-dev are built for
# it, and a pyenv/conda python3 earlier on PATH usually has no numpy.
# -DPython3_EXECUTABLE=... chooses another.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "python3 the stereo_vp module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND OR NOT Python3_Development.Module_FOUND OR NOT Python3_NumPy_FOUND)
  message(STATUS "stereo_vp Python module: skipped (needs python3-dev and python3-numpy for ${Python3_EXECUTABLE}; scripts/install-deps.sh installs them)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "stereo_vp Python module: skipped (pybind11 not found: Debian pybind11-dev, scripts/install-deps.sh installs it)")
  return()
endif()
message(STATUS "stereo_vp Python module: ${Python3_EXECUTABLE} ${Python3_VERSION}, pybind11 ${pybind11_VERSION}")

# A position-independent build of the golden library for the shared module,
# from svp_golden's own sources, include folders and libraries: svp_golden
# itself (linked into the executables) keeps its flags, so the command line's
# code and speed do not change because the module exists.
get_target_property(_golden_sources svp_golden SOURCES)
get_target_property(_golden_dir svp_golden SOURCE_DIR)
get_target_property(_golden_includes svp_golden INCLUDE_DIRECTORIES)
get_target_property(_golden_iface_includes svp_golden INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(_golden_libs svp_golden LINK_LIBRARIES)
# Imported targets are visible only in the folder that found them: svp_golden's
# own find_package calls (models/golden/CMakeLists.txt) are repeated here.
find_package(hwy REQUIRED)
find_package(LibXml2 REQUIRED)
set(_golden_abs)
foreach(_s IN LISTS _golden_sources)
  if(IS_ABSOLUTE "${_s}")
    list(APPEND _golden_abs "${_s}")
  else()
    list(APPEND _golden_abs "${_golden_dir}/${_s}")
  endif()
endforeach()
add_library(svp_golden_pic STATIC ${_golden_abs})
target_include_directories(svp_golden_pic PRIVATE ${_golden_includes} INTERFACE ${_golden_iface_includes})
target_link_libraries(svp_golden_pic PUBLIC ${_golden_libs})
foreach(_p COMPILE_DEFINITIONS COMPILE_OPTIONS)
  get_target_property(_v svp_golden ${_p})
  if(_v)
    set_property(TARGET svp_golden_pic PROPERTY ${_p} ${_v})
  endif()
endforeach()
set_target_properties(svp_golden_pic PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

set(SVP_PY_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/stereo_vp)
# apps/match.cpp: the same entry point as `stereo-vp match`.
pybind11_add_module(stereo_vp_core MODULE NO_EXTRAS src/core.cpp ${CMAKE_SOURCE_DIR}/apps/match.cpp)
target_include_directories(stereo_vp_core PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(stereo_vp_core PRIVATE svp_golden_pic)
set_target_properties(stereo_vp_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${SVP_PY_PACKAGE})
# run() needs the executable; `make` builds both anyway, this keeps a
# `cmake --build build --target stereo_vp_core` usable too.
add_dependencies(stereo_vp_core stereo-vp)

# The pure-Python part, copied at configure time (CMake re-runs when it changes).
configure_file(stereo_vp/__init__.py ${SVP_PY_PACKAGE}/__init__.py COPYONLY)
# stereo_vp.pynq: PYNQ 2.4's API over the remote CPU port (python3 -m stereo_vp.pynq SCRIPT.py)
foreach(_f __init__.py __main__.py _port.py)
  configure_file(stereo_vp/pynq/${_f} ${SVP_PY_PACKAGE}/pynq/${_f} COPYONLY)
endforeach()
configure_file(stereo_vp/__init__.pyi ${SVP_PY_PACKAGE}/__init__.pyi COPYONLY)
configure_file(stereo_vp/py.typed ${SVP_PY_PACKAGE}/py.typed COPYONLY)
# _build.py: where the tool is. In the build tree, this build's stereo-vp; installed, the
# bin folder relative to the package's folder (PREFIX/lib/python3/dist-packages/stereo_vp ->
# PREFIX/bin), so a package unpacked into any root runs its own stereo-vp.
file(GENERATE OUTPUT ${SVP_PY_PACKAGE}/_build.py CONTENT
"# Generated by CMake (python/CMakeLists.txt): where this build's tool is.\nSTEREO_VP = '$<TARGET_FILE:stereo-vp>'\nBINDIR = None\nVERSION = '${PROJECT_VERSION}'\n")

# install(): the package where Debian's python3 finds it (PREFIX/lib/python3/dist-packages for
# PREFIX=/usr, the Debian package's prefix); pip (pyproject.toml) passes its own site-packages.
set(SVP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "where install() puts the stereo_vp package, relative to the prefix")
file(RELATIVE_PATH _bindir_rel "/p/${SVP_PYTHON_INSTALL_DIR}/stereo_vp" "/p/${CMAKE_INSTALL_BINDIR}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install/_build.py CONTENT
"# Generated by CMake (python/CMakeLists.txt): where the installed tool is, relative to this folder.\nSTEREO_VP = None\nBINDIR = '${_bindir_rel}'\nVERSION = '${PROJECT_VERSION}'\n")
install(TARGETS stereo_vp_core LIBRARY DESTINATION ${SVP_PYTHON_INSTALL_DIR}/stereo_vp)
install(FILES stereo_vp/__init__.py stereo_vp/__init__.pyi stereo_vp/py.typed ${CMAKE_CURRENT_BINARY_DIR}/install/_build.py
        DESTINATION ${SVP_PYTHON_INSTALL_DIR}/stereo_vp)
install(FILES stereo_vp/pynq/__init__.py stereo_vp/pynq/__main__.py stereo_vp/pynq/_port.py
        DESTINATION ${SVP_PYTHON_INSTALL_DIR}/stereo_vp/pynq)
# the Debian package's Depends for the module: the python3 it is built for (_core.cpython-3XY-*.so), numpy
math(EXPR _next_minor "${Python3_VERSION_MINOR} + 1")
set(SVP_DEB_PY_DEPENDS "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${_next_minor}), python3-numpy" PARENT_SCOPE)

# Tests from Python (plain unittest): one CTest per test class, so ctest -j runs them side by side.
function(svp_python_tests prefix module timeout)
  foreach(_case ${ARGN})
    add_test(NAME ${prefix}_${_case}
             COMMAND ${Python3_EXECUTABLE} -m unittest -v ${module}.Test${_case}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(${prefix}_${_case} PROPERTIES TIMEOUT ${timeout}
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;SVP_TEST_STEREO_VP=$<TARGET_FILE:stereo-vp>;SVP_SHARED_DIR=${SVP_SHARED_DIR}")
  endforeach()
endfunction()
svp_python_tests(python test_stereo_vp 120 Match HandWorked Mgm Stubs Docs Eval Remap Files Run Errors)
# the board's inputs for the Middlebury dumps: which resize its OpenCV ran (python/tests/test_board_inputs.py)
svp_python_tests(python test_board_inputs 300 BoardInputs)
# stereo_vp.pynq: PYNQ scripts in the authors' style run unmodified against the platform (python/tests/test_pynq.py)
svp_python_tests(pynq test_pynq 600 FiveBlocks RemapSgm StartedTogether CameraLoop Allocate InertIp Refusals)
# The README's notebook-style example runs end to end (into the build tree).
add_test(NAME python_example
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/notebook.py ${CMAKE_CURRENT_BINARY_DIR}/example-out)
set_tests_properties(python_example PROPERTIES TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
