add_library(svp_platform STATIC
  src/platform_config.cpp src/resources.cpp src/soc.cpp src/report.cpp src/power.cpp src/run.cpp src/regress.cpp src/sweep.cpp src/hwh.cpp src/signals.cpp src/platform_params.cpp src/topology.cpp)
target_include_directories(svp_platform PUBLIC src)
target_link_libraries(svp_platform PUBLIC svp_models svp_firmware yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(svp_platform PUBLIC SVP_PLATFORM_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# regress: SHA-256 of the disparity frames (Debian libssl-dev), the shared/ folder of shared: inputs
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(svp_platform PRIVATE OpenSSL::Crypto CLI11::CLI11)
# --platform design.hwh: the Vivado hardware handoff is XML (Debian libxml2-dev)
find_package(LibXml2 REQUIRED)
target_link_libraries(svp_platform PRIVATE LibXml2::LibXml2)
set_source_files_properties(src/regress.cpp PROPERTIES COMPILE_DEFINITIONS SVP_SHARED_DIR="${SVP_SHARED_DIR}")

add_executable(stereo-vp src/main.cpp src/cmd_golden.cpp src/cmd_platform.cpp)
# --version: the project version and the commit it was built from
find_package(Git QUIET)
set(SVP_GIT "unknown commit")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE SVP_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_source_files_properties(src/main.cpp PROPERTIES COMPILE_DEFINITIONS "SVP_VERSION=\"${PROJECT_VERSION} ${SVP_GIT}\"")
target_link_libraries(stereo-vp PRIVATE svp_platform svp_golden CLI11::CLI11)
# build/stereo-vp, where SPEC section 12 says it is
set_target_properties(stereo-vp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
