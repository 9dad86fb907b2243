# Precompiled headers for the targets with many SystemC/OpenCV-heavy files
# (issue 23 item 3: CI time). Parsing <systemc>, <tlm>, OpenCV, nlohmann/json,
# yaml-cpp and CLI11 took 2-7 s of each such file's compile; a target now
# parses them once (cmake/pch/*.h say which set each target gets).
# -DSVP_PCH=OFF builds without them.
# Applied from the top CMakeLists.txt after every folder is added, so the
# targets' own CMakeLists.txt stay as they were. Only targets of four or more
# files: a precompiled header costs about one file's parse to make.
option(SVP_PCH "precompiled headers for the SystemC/OpenCV-heavy targets" ON)

function(svp_precompile header)
  if(NOT SVP_PCH)
    return()
  endif()
  foreach(t IN LISTS ARGN)
    if(TARGET ${t})
      target_precompile_headers(${t} PRIVATE "${PROJECT_SOURCE_DIR}/cmake/pch/${header}")
    endif()
  endforeach()
endfunction()
