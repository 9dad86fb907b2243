# Sanitizer and fuzzing builds (issue 11 items 3 and 4; README "Fuzzing and sanitizers").
#
#   -DSVP_SANITIZE=address,undefined   ASan + UBSan over the whole project (make sanitize)
#   -DSVP_SANITIZE=thread              TSan (make sanitize, threaded tests)
#   -DSVP_FUZZ=ON                      libFuzzer targets of fuzz/ (clang only; make fuzz);
#                                      implies address,undefined when SVP_SANITIZE is empty
#
# The flags go on every target of the project (the Debian libraries it links
# are not instrumented). Run-time options (suppression file, halt on the first
# UBSan report) are compiled into each executable by sanitizers/defaults.cpp,
# so plain `ctest` in a sanitizer build tree uses them; the environment
# (ASAN_OPTIONS, LSAN_OPTIONS, ...) still overrides them.
set(SVP_SANITIZE "" CACHE STRING "sanitizers for the whole build: address,undefined | thread | empty (none)")
option(SVP_FUZZ "build the libFuzzer targets of fuzz/ (needs clang: -DCMAKE_CXX_COMPILER=clang++-14)" OFF)

if(SVP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SVP_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(SVP_SANITIZE STREQUAL "")
    set(SVP_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  endif()
endif()

add_library(svp_sanitizer_defaults INTERFACE)
if(NOT SVP_SANITIZE STREQUAL "")
  string(REPLACE "," ";" _svp_san_list "${SVP_SANITIZE}")
  foreach(s IN LISTS _svp_san_list)
    if(NOT s MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "SVP_SANITIZE: unknown sanitizer '${s}' (address, undefined, thread)")
    endif()
  endforeach()
  if("thread" IN_LIST _svp_san_list AND "address" IN_LIST _svp_san_list)
    message(FATAL_ERROR "SVP_SANITIZE: thread and address cannot be combined (two build trees)")
  endif()
  if(SVP_FUZZ AND "thread" IN_LIST _svp_san_list)
    message(FATAL_ERROR "SVP_FUZZ=ON runs under ASan+UBSan, not TSan")
  endif()
  # Line tables and frame pointers: a report's frames name function, file and line, which is
  # all a sanitizer report prints; full -g (types, variables for a debugger) took 10-15 % more
  # compile time per file (sgm_kernel.cpp 117 -> 107 s, report_page.cpp 63 -> 55 s, clang 14,
  # issue 23 item 3). -O stays as CMAKE_BUILD_TYPE says.
  add_compile_options(-fsanitize=${SVP_SANITIZE} -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=${SVP_SANITIZE})
  if("undefined" IN_LIST _svp_san_list)
    # a UBSan report is a failure, not a warning that scrolls by
    add_compile_options(-fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize-recover=undefined)
  endif()
  # the suppression files, by absolute path, for sanitizers/defaults.cpp
  target_sources(svp_sanitizer_defaults INTERFACE ${CMAKE_SOURCE_DIR}/sanitizers/defaults.cpp)
  target_compile_definitions(svp_sanitizer_defaults INTERFACE
    SVP_LSAN_SUPP="${CMAKE_SOURCE_DIR}/sanitizers/lsan.supp"
    SVP_TSAN_SUPP="${CMAKE_SOURCE_DIR}/sanitizers/tsan.supp")
  message(STATUS "stereo-vp: sanitizers ${SVP_SANITIZE}")
endif()
if(SVP_FUZZ)
  # coverage feedback for libFuzzer in every object; only fuzz/ executables
  # link libFuzzer itself (-fsanitize=fuzzer, fuzz/CMakeLists.txt)
  add_compile_options(-fsanitize=fuzzer-no-link)
  message(STATUS "stereo-vp: libFuzzer targets (fuzz/)")
endif()
