# The golden algorithms: plain C++ and OpenCV, no SystemC.
add_library(svp_golden STATIC
  src/config.cpp src/census.cpp src/sgm.cpp src/remap.cpp src/image_io.cpp
  src/eval.cpp src/scene.cpp src/input_limits.cpp)
target_include_directories(svp_golden PUBLIC include)
target_link_libraries(svp_golden PUBLIC ${OpenCV_LIBS} Threads::Threads)

add_subdirectory(tests)
add_subdirectory(tools)
