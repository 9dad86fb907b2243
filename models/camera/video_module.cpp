// libsvp_video.so: cv::VideoCapture behind the VideoReader interface (see video_module.h).
#include "camera/video_module.h"

#include <opencv2/videoio.hpp>

namespace {

class CaptureReader : public svp::VideoReader {
  public:
    // A video file: FFmpeg (Debian's backend for files). With CAP_ANY, OpenCV
    // also tries its camera backends on the name, and gphoto2's USB camera
    // autodetection then leaks in libgphoto2_port (LeakSanitizer, make sanitize)
    // and probes the machine's USB bus for a file that does not open.
    bool open(const char* path) { return cap_.open(path, cv::CAP_FFMPEG); }
    bool read(cv::Mat& frame) override {
        try {
            return cap_.read(frame);
        } catch (const cv::Exception&) {
            return false;
        }
    }

  private:
    cv::VideoCapture cap_;
};

}  // namespace

extern "C" __attribute__((visibility("default"))) svp::VideoReader* svp_open_video(const char* path) {
    auto* r = new CaptureReader;
    bool ok = false;
    try {
        ok = r->open(path);
    } catch (const cv::Exception&) {
    }
    if (!ok) {
        delete r;
        return nullptr;
    }
    return r;
}
