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
// A numbered file name: one integer conversion (%d, %04d, %i, %u), %% for a
// literal %; anything else is refused (throws svp::Error naming `what`).
class SequencePattern {
  public:
    SequencePattern(const std::string& pattern, const std::string& what);
    std::string at(int i) const;

  private:
    std::string prefix_, suffix_;
    bool zero_ = false;
    int width_ = 0;
};
// True when the text is meant as a pattern (it has a '%').
inline bool is_sequence_pattern(const std::string& s) { return s.find('%') != std::string::npos; }
constexpr int kMaxSequenceFrames = 1000000;
// printf-style patterns (left_%04d.png) counted from 0 until a file is missing;
// sizes checked from the headers up front, frames decoded one at a time.
std::unique_ptr<FrameSource> make_sequence_source(const std::string& left_pattern, const std::string& right_pattern);
// Side-by-side video: left half / right half of each frame.
std::unique_ptr<FrameSource> make_video_source(const std::string& path);
// Frames already in memory (the built-in scene).
std::unique_ptr<FrameSource> make_memory_source(std::vector<std::pair<cv::Mat, cv::Mat>> frames, std::string what);

}  // namespace svp
