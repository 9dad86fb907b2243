// Precompiled header of the platform and apps targets (cmake/Pch.cmake): the
// SystemC set plus the JSON and YAML parsers the description and reports use.
#pragma once
#include "systemc.h"
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>
