#pragma once
// The side-by-side video input (`run --video`) reads through OpenCV's videoio,
// which pulls in ~100 shared libraries (FFmpeg, GStreamer, ...) that every
// process start would relocate (~0.18 s of CPU each time, measured). So it
// lives in a module of its own, libsvp_video.so, loaded by make_video_source
// on first use; nothing else links videoio.
#include <opencv2/core.hpp>

namespace svp {

class VideoReader {
  public:
    virtual ~VideoReader() = default;
    // The next frame as decoded by cv::VideoCapture; false at the end.
    virtual bool read(cv::Mat& frame) = 0;
};

// The module's one entry point: a reader, or nullptr when the file cannot be opened.
using OpenVideoFn = VideoReader* (*)(const char* path);
constexpr const char* kOpenVideoSymbol = "svp_open_video";

}  // namespace svp
