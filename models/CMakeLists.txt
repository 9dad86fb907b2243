add_subdirectory(golden)

# The SystemC/TLM-2.0 models, one folder per hardware block.
add_library(svp_models STATIC
  ddr/ddr.cpp interconnect/interconnect.cpp hls_ctrl/hls_ctrl.cpp
  sgm/sgm_block.cpp remap/remap_hls.cpp vga/vga_scanout.cpp
  remap/remap_kind.cpp sgm/sgm_kind.cpp vga/vga_kind.cpp
  camera/camera.cpp camera/frame_source.cpp intc/gic.cpp cpu/arm_cpu.cpp cpu/remote_port.cpp
  common/src/timeline.cpp common/src/regbank.cpp common/src/tlm_check.cpp common/src/hazard.cpp ps7/zynq_ps.cpp)
target_include_directories(svp_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} common/include)
target_link_libraries(svp_models PUBLIC svp_golden svp_firmware PkgConfig::SYSTEMC ${CMAKE_DL_LIBS})

add_subdirectory(median)

# The video input (cv::VideoCapture) in a module of its own, loaded when
# `run --video` needs it: OpenCV's videoio and its ~100 libraries would
# otherwise be relocated at every process start (camera/video_module.h).
# (opencv_videoio: an imported target of the top-level find_package(OpenCV))
add_library(svp_video MODULE camera/video_module.cpp)
target_include_directories(svp_video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(svp_video PRIVATE opencv_core opencv_videoio)
set_target_properties(svp_video PROPERTIES PREFIX "lib" OUTPUT_NAME svp_video LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(svp_models svp_video)
# installed: PREFIX/lib/<multiarch>/stereo-vp/libsvp_video.so, relative to PREFIX/bin/stereo-vp
file(RELATIVE_PATH SVP_VIDEO_MODULE_REL "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}/stereo-vp/libsvp_video.so")
target_compile_definitions(svp_models PRIVATE SVP_VIDEO_MODULE="$<TARGET_FILE:svp_video>")
set_source_files_properties(camera/frame_source.cpp PROPERTIES COMPILE_DEFINITIONS SVP_VIDEO_MODULE_REL="${SVP_VIDEO_MODULE_REL}")

# Every executable that links the models gets the (unused) sc_main stub.
add_library(svp_sc_main INTERFACE)
target_sources(svp_sc_main INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/src/sc_main_stub.cpp)
target_link_libraries(svp_models PUBLIC svp_sc_main)

# Unit tests of the models, each next to its block (one testbench per forked child).
add_executable(model_tests hls_ctrl/test_hls_ctrl.cpp common/test_link.cpp common/test_regbank.cpp common/test_tlm_check.cpp common/test_axi.cpp interconnect/test_interconnect.cpp
  ddr/test_ddr.cpp ps7/test_ps7.cpp sgm/test_sgm_block.cpp camera/test_frame_source.cpp camera/test_camera.cpp)
target_include_directories(model_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# (videoio only to write the test's video)
target_link_libraries(model_tests PRIVATE svp_models svp_util GTest::gtest_main opencv_videoio)
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)
