add_executable(stereo-vp src/main.cpp src/cmd_golden.cpp src/cmd_platform.cpp)
target_link_libraries(stereo-vp PRIVATE svp_golden CLI11::CLI11)
# build/stereo-vp, where SPEC section 12 says it is
set_target_properties(stereo-vp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
