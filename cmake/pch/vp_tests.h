// Precompiled header of the SystemC test executables (cmake/Pch.cmake).
#pragma once
#include "platform.h"
#include <gtest/gtest.h>
