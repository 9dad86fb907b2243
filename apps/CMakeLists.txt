# apps/: the tool standing on the platform (../platform/: description, elaboration, estimates):
#   run.cpp, regress.cpp, quality.cpp, match.cpp, reference_data.cpp  the applications' entry points
#   sweep/    stereo-vp sweep: grid, points, records, table, plots, merge, Slurm
#   explore/  stereo-vp explore: the Pareto search (pagmo2's NSGA-II), its output and Slurm
#   report/   stereo-vp report: the HTML page
#   main.cpp, cmd_*.cpp, commands.h  the command line (CLI11)
# Headers are included as "apps/...": the include root is the project's top folder.
add_library(svp_apps STATIC
  run.cpp regress.cpp quality.cpp reference_data.cpp match.cpp cli_options.cpp
  sweep/sweep.cpp sweep/grid.cpp sweep/table.cpp sweep/records.cpp sweep/plots.cpp sweep/merge.cpp sweep/slurm.cpp
  report/report_page.cpp report/html.cpp ${CMAKE_CURRENT_BINARY_DIR}/report_templates.cpp)
target_include_directories(svp_apps PUBLIC ${PROJECT_SOURCE_DIR})
# report/templates/: the report page's HTML and CSS (Mustache, Debian libkainjow-mustache-dev),
# compiled in as text (cmake/Embed.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/Embed.cmake)
file(GLOB _svp_report_templates CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/templates/*)
svp_embed_text(OUT ${CMAKE_CURRENT_BINARY_DIR}/report_templates.cpp NAMESPACE svp::report_templates
               FILES ${_svp_report_templates})
find_path(SVP_MUSTACHE_INCLUDE kainjow/mustache.hpp REQUIRED)
target_include_directories(svp_apps PRIVATE ${SVP_MUSTACHE_INCLUDE})
target_link_libraries(svp_apps PUBLIC svp_platform)
# regress: SHA-256 of the disparity frames (Debian libssl-dev), the shared/ folder of shared: inputs
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# report/html.cpp checks the page it writes with libxml2's HTML parser (Debian libxml2-dev)
find_package(LibXml2 REQUIRED)
target_link_libraries(svp_apps PRIVATE OpenSSL::Crypto CLI11::CLI11 LibXml2::LibXml2)

# stereo-vp explore: the Pareto search, pagmo2's NSGA-II (Debian libpagmo-dev; its CMake
# config in /usr/lib/x86_64-linux-gnu/cmake/pagmo finds Boost and Eigen3 itself)
find_package(pagmo REQUIRED)
add_library(svp_explore STATIC explore/explore.cpp explore/space.cpp explore/search.cpp
  explore/output.cpp explore/slurm.cpp)
target_link_libraries(svp_explore PUBLIC svp_apps PRIVATE Pagmo::pagmo CLI11::CLI11)

add_executable(stereo-vp main.cpp cmd_golden.cpp cmd_platform.cpp cmd_accuracy.cpp cmd_agreement.cpp)
# (--shared's default: svp::default_shared_dir, platform/src/util/install_paths.h)
# --version: the project version and the commit it was built from
find_package(Git QUIET)
set(SVP_GIT "unknown commit")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE SVP_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_source_files_properties(main.cpp PROPERTIES COMPILE_DEFINITIONS "SVP_VERSION=\"${PROJECT_VERSION} ${SVP_GIT}\"")
target_link_libraries(stereo-vp PRIVATE svp_explore svp_apps svp_golden CLI11::CLI11)
# build/stereo-vp, where SPEC section 12 says it is
set_target_properties(stereo-vp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Unity builds (issue 23 item 3): the apps' files each instantiate the same nlohmann::json,
# CLI11, std::filesystem and OpenCV templates; compiled a few files per translation unit they
# are instantiated once per batch. -DSVP_UNITY=OFF: one translation unit per file.
option(SVP_UNITY "unity builds of the apps' targets (svp_apps, svp_explore, stereo-vp)" ON)
# The sources other targets add to every target linking them (sc_main's stub, the sanitizer
# defaults) stay files of their own: in a library's batch, sc_main would come twice.
if(SVP_UNITY)
  set_target_properties(svp_apps svp_explore stereo-vp PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/models/common/src/sc_main_stub.cpp
    ${PROJECT_SOURCE_DIR}/sanitizers/defaults.cpp ${PROJECT_SOURCE_DIR}/sanitizers/systemc_asan.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

