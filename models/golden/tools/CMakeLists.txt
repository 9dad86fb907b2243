# Accuracy and FPGA-agreement tools: golden model + OpenCV, no SystemC.
# Both executables land in the top of the build tree (build/svp-accuracy,
# build/svp-fpga-agreement) and default --shared to SVP_SHARED_DIR.
foreach(tool svp-accuracy svp-fpga-agreement)
  string(REPLACE "-" "_" src ${tool})
  add_executable(${tool} ${src}.cpp)
  target_link_libraries(${tool} PRIVATE svp_golden ${OpenCV_LIBS})
  target_compile_definitions(${tool} PRIVATE SVP_SHARED_DIR="${SVP_SHARED_DIR}")
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
