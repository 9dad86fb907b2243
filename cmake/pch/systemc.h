// Precompiled header of the SystemC targets (cmake/Pch.cmake): the kernel,
// TLM-2.0 and OpenCV's core, which every model and platform file includes and
// which took ~2 s of each such file's compile to parse (issue 23 item 3).
#pragma once
// tlm_utils' sockets define it before <systemc> (sc_spawn); the header is
// parsed once here, so it is defined for every file of these targets
#ifndef SC_INCLUDE_DYNAMIC_PROCESSES
#define SC_INCLUDE_DYNAMIC_PROCESSES
#endif
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>
#include <opencv2/core.hpp>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>
