# platform/: the SoC's description and what is computed from it (the tool that stands on it,
# run, sweep, explore, regress and the command line, is ../apps/). platform/src by role:
#   util/  small utilities, no SystemC: the process pool (sweep, regress, the tests and the
#          fuzz harness fork through it), stop signals, progress lines
#   elab/  elaboration and estimates: the platform description, topology, the SoC, resources,
#          power, throughput, the report
# (the one atomic file writer is svp::write_bytes/write_text, models/golden image_io.h:
# the golden tools write through it too)
add_library(svp_util STATIC src/util/process_pool.cpp src/util/signals.cpp src/util/install_paths.cpp)
target_include_directories(svp_util PUBLIC src)
# where the platform files are (util/install_paths.h): PREFIX/share/stereo-vp relative to an
# installed PREFIX/bin/stereo-vp, else these sources; and the build tree's default --shared
file(RELATIVE_PATH SVP_DATADIR_REL "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/stereo-vp")
set_source_files_properties(src/util/install_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "SVP_PLATFORM_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\";SVP_SHARED_DIR=\"${SVP_SHARED_DIR}\";SVP_DATADIR_REL=\"${SVP_DATADIR_REL}\"")
target_link_libraries(svp_util PUBLIC svp_golden)

add_library(svp_platform STATIC
  src/elab/platform_config.cpp src/elab/platform_params.cpp src/elab/topology.cpp src/elab/hwh.cpp src/elab/profile.cpp
  src/elab/ip_kind.cpp src/elab/soc.cpp src/elab/resources.cpp src/elab/power.cpp src/elab/throughput.cpp src/elab/report.cpp)
target_include_directories(svp_platform PUBLIC src)
target_link_libraries(svp_platform PUBLIC svp_util)
target_link_libraries(svp_platform PUBLIC svp_models svp_firmware yaml-cpp nlohmann_json::nlohmann_json)
# --platform design.hwh: the Vivado hardware handoff is XML (Debian libxml2-dev)
find_package(LibXml2 REQUIRED)
target_link_libraries(svp_platform PRIVATE LibXml2::LibXml2)
