# The golden algorithms: plain C++ and OpenCV, no SystemC. The SIMD kernel
# (src/sgm_kernel.cpp) uses Highway and no OpenCV.
find_package(hwy REQUIRED)
add_library(svp_golden STATIC
  src/config.cpp src/census.cpp src/sgm.cpp src/sgm_kernel.cpp src/remap.cpp src/image_io.cpp
  src/eval.cpp src/scene.cpp src/input_limits.cpp src/params.cpp src/disparity.cpp src/board_sgm.cpp)
target_include_directories(svp_golden PUBLIC include)
# Highway re-includes the kernel once per target by the path "src/sgm_kernel.cpp".
target_include_directories(svp_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(svp_golden PUBLIC ${OpenCV_LIBS} Threads::Threads hwy::hwy)
# XML FileStorage files are checked well-formed by libxml2 before OpenCV reads them (src/remap.cpp)
find_package(LibXml2 REQUIRED)
target_link_libraries(svp_golden PRIVATE LibXml2::LibXml2)

add_subdirectory(tests)
