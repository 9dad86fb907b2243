# The golden algorithms: plain C++ and OpenCV, no SystemC. The SIMD kernel
# (src/sgm_kernel.cpp) uses Highway and no OpenCV.
find_package(hwy REQUIRED)
add_library(svp_golden STATIC
  src/config.cpp src/census.cpp src/sgm.cpp src/sgm_kernel.cpp src/remap.cpp src/image_io.cpp
  src/eval.cpp src/scene.cpp src/input_limits.cpp src/params.cpp)
target_include_directories(svp_golden PUBLIC include)
# Highway re-includes the kernel once per target by the path "src/sgm_kernel.cpp".
target_include_directories(svp_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(svp_golden PUBLIC ${OpenCV_LIBS} Threads::Threads hwy::hwy)

add_subdirectory(tests)
add_subdirectory(tools)
