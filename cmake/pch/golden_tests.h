// Precompiled header of the golden model's tests (cmake/Pch.cmake): OpenCV and
// GoogleTest, included by every file of golden_tests.
#pragma once
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>
