#pragma once
// Where camera frames come from (no SystemC): image pairs, a numbered image
// sequence, a side-by-side stereo video (OpenCV VideoCapture), or the
// built-in scene. Every frame is 8-bit grey of one size, checked up front.
#include <memory>
#include <string>
#include <utility>
#include <vector>
#include <opencv2/core.hpp>

namespace svp {

class FrameSource {
  public:
    virtual ~FrameSource() = default;
    // Frame i (sources repeat their last frame when they run out).
    virtual std::pair<cv::Mat, cv::Mat> frame(int i) = 0;
    virtual cv::Size size() const = 0;
    virtual std::string describe() const = 0;
};

// Fixed list of (left, right) images; throws svp::Error on unreadable or mismatched files.
std::unique_ptr<FrameSource> make_pair_source(const std::vector<std::pair<std::string, std::string>>& pairs);
// printf-style patterns (left_%04d.png) counted from 0 until a file is missing.
std::unique_ptr<FrameSource> make_sequence_source(const std::string& left_pattern, const std::string& right_pattern);
// Side-by-side video: left half / right half of each frame.
std::unique_ptr<FrameSource> make_video_source(const std::string& path);
// Frames already in memory (the built-in scene).
std::unique_ptr<FrameSource> make_memory_source(std::vector<std::pair<cv::Mat, cv::Mat>> frames, std::string what);

}  // namespace svp
