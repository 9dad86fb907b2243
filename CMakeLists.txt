cmake_minimum_required(VERSION 3.16)
project(stereo-vp VERSION 0.3 LANGUAGES CXX)

# Debian's libsystemc-dev was built as C++17: its API symbol
# (sc_api_version_2_3_4_cxx201703L) only links from C++17 code.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # x86-64-v2 is the baseline; the golden SIMD kernel (Highway) compiles its
  # own SSSE3..AVX-512 versions and picks one at run time.
  add_compile_options(-march=x86-64-v2)
endif()
add_compile_options(-Wall -Wextra)
# -DSVP_SANITIZE=address,undefined|thread, -DSVP_FUZZ=ON (clang): sanitizer and fuzzing builds
include(cmake/Sanitizers.cmake)
# -DSVP_TLM_CHECK=ON: the TLM-2.0 base-protocol checker at every binding
# (models/common/include/svp/vp/tlm_check.h); on in the ASan+UBSan tree of
# scripts/sanitize.sh, so `make sanitize` runs the whole suite checked.
option(SVP_TLM_CHECK "check the TLM-2.0 base protocol at every initiator-target binding" OFF)
if(SVP_TLM_CHECK)
  add_compile_definitions(SVP_TLM_CHECK)
  message(STATUS "stereo-vp: TLM-2.0 base-protocol checks")
endif()
# ccache when the machine has it (rebuilds across worktrees); CI builds without it.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
# (videoio only in the video input module: models/CMakeLists.txt)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

enable_testing()
# install() destinations (bin, share, lib/<multiarch>, share/man): cmake/Install.cmake, `make deb`
include(GNUInstallDirs)
include(GoogleTest)

set(SVP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder with reference/ (tests skip without it)")

add_subdirectory(models)
# sanitizer run-time defaults (sanitizers/defaults.cpp) in every executable; empty without SVP_SANITIZE
target_link_libraries(svp_golden PUBLIC svp_sanitizer_defaults)
if(SVP_SANITIZE MATCHES "address")
  # ASan's view of the main stack after sc_start (SystemC 2.3.4's unannotated coroutine abort)
  target_sources(svp_models INTERFACE ${CMAKE_SOURCE_DIR}/sanitizers/systemc_asan.cpp)
endif()
add_subdirectory(sw)
add_subdirectory(platform)
add_subdirectory(apps)
add_subdirectory(tests)
# the stereo_vp Python module (optional: skipped with a message without pybind11/numpy)
add_subdirectory(python)
# libFuzzer targets (SVP_FUZZ=ON) and, in every build, the replay tests of fuzz/regressions/
add_subdirectory(fuzz)
# precompiled headers of the SystemC/OpenCV-heavy targets (cmake/Pch.cmake; -DSVP_PCH=OFF: none)
include(cmake/Pch.cmake)
svp_precompile(systemc.h svp_models)
svp_precompile(platform.h svp_platform svp-fuzz-replay)
svp_precompile(apps.h svp_apps svp_explore stereo-vp)
svp_precompile(vp_tests.h model_tests vp_tests)
svp_precompile(golden_tests.h golden_tests)
# install() rules and the Debian package (CPack's DEB generator): `make deb`, docs/install.md
include(cmake/Install.cmake)
