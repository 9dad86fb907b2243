#pragma once
#include <string>
#include <opencv2/core.hpp>

namespace svp {
// Reads an image as 8-bit grey (IMREAD_GRAYSCALE); throws svp::Error naming the file.
cv::Mat read_grey(const std::string& path);
// Reads an 8- or 16-bit single-channel image unchanged (ground truth, masks).
cv::Mat read_unchanged(const std::string& path);
// Writes losslessly (PNG/PGM) through a temporary file renamed into place,
// so a failed write leaves nothing half-written.
void write_image(const std::string& path, const cv::Mat& img);
// Same temp-and-rename write for text.
void write_text(const std::string& path, const std::string& text);
}  // namespace svp
