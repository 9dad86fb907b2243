// Precompiled header of the command line's targets (cmake/Pch.cmake): the
// platform set plus CLI11 (header-only, the slowest header to parse: ~2 s).
#pragma once
#include "platform.h"
#include <CLI/CLI.hpp>
