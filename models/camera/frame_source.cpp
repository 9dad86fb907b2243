#include "camera/frame_source.h"

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <dlfcn.h>
#include <unistd.h>
#include <opencv2/imgproc.hpp>
#include "camera/video_module.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"

namespace svp {

namespace {

class MemorySource : public FrameSource {
  public:
    MemorySource(std::vector<std::pair<cv::Mat, cv::Mat>> f, std::string what) : frames_(std::move(f)), what_(std::move(what)) {
        if (frames_.empty()) throw Error(what_ + ": no frames");
        for (auto& [l, r] : frames_)
            if (l.size() != frames_[0].first.size() || r.size() != l.size())
                throw Error(what_ + ": left and right frames differ in size");
    }
    std::pair<cv::Mat, cv::Mat> frame(int i) override { return frames_[std::min<size_t>(i, frames_.size() - 1)]; }
    cv::Size size() const override { return frames_[0].first.size(); }
    std::string describe() const override { return what_; }

  private:
    std::vector<std::pair<cv::Mat, cv::Mat>> frames_;
    std::string what_;
};

void check_pair(const cv::Mat& l, const cv::Mat& r, const std::string& ln, const std::string& rn) {
    if (l.size() != r.size())
        throw Error("left " + ln + " is " + std::to_string(l.cols) + "x" + std::to_string(l.rows) + " but right " + rn +
                    " is " + std::to_string(r.cols) + "x" + std::to_string(r.rows));
}

// libsvp_video.so (video_module.h): where the build put it, else next to the executable.
OpenVideoFn video_module(const std::string& video) {
    static std::once_flag once;
    static OpenVideoFn fn = nullptr;
    static std::string why;
    std::call_once(once, [] {
        std::vector<std::string> tries = {SVP_VIDEO_MODULE};
        char exe[4096];
        const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
        if (n > 0) tries.push_back((std::filesystem::path(std::string(exe, size_t(n))).parent_path() / "libsvp_video.so").string());
        for (const std::string& t : tries) {
            if (void* h = ::dlopen(t.c_str(), RTLD_NOW | RTLD_LOCAL)) {
                fn = reinterpret_cast<OpenVideoFn>(::dlsym(h, kOpenVideoSymbol));
                if (fn) return;
            }
            if (why.empty()) {
                const char* e = ::dlerror();
                why = e ? e : t + ": no " + kOpenVideoSymbol;
            }
        }
    });
    if (!fn) throw Error(video + ": cannot load the video input module: " + why);
    return fn;
}

class VideoSource : public FrameSource {
  public:
    explicit VideoSource(const std::string& path) : path_(path) {
        if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such file");
        cap_.reset(video_module(path)(path.c_str()));
        if (!cap_) throw Error(path + ": not a readable video");
        cv::Mat f;
        if (!cap_->read(f) || f.cols < 2) throw Error(path + ": video has no frames");
        push(f);
    }
    std::pair<cv::Mat, cv::Mat> frame(int i) override {
        cv::Mat f;
        while (int(frames_.size()) <= i && cap_->read(f)) push(f);
        return frames_[std::min<size_t>(i, frames_.size() - 1)];
    }
    cv::Size size() const override { return frames_[0].first.size(); }
    std::string describe() const override { return "side-by-side video " + path_; }

  private:
    void push(const cv::Mat& f) {
        cv::Mat g;
        if (f.channels() == 3) cv::cvtColor(f, g, cv::COLOR_BGR2GRAY);
        else g = f;
        const int w = g.cols / 2;
        frames_.push_back({g(cv::Rect(0, 0, w, g.rows)).clone(), g(cv::Rect(w, 0, w, g.rows)).clone()});
    }
    std::string path_;
    std::unique_ptr<VideoReader> cap_;
    std::vector<std::pair<cv::Mat, cv::Mat>> frames_;
};

}  // namespace

std::unique_ptr<FrameSource> make_pair_source(const std::vector<std::pair<std::string, std::string>>& pairs) {
    std::vector<std::pair<cv::Mat, cv::Mat>> frames;
    for (const auto& [ln, rn] : pairs) {
        cv::Mat l = read_grey(ln), r = read_grey(rn);
        check_pair(l, r, ln, rn);
        frames.push_back({l, r});
    }
    return std::make_unique<MemorySource>(std::move(frames), pairs.size() == 1 ? pairs[0].first : "image pairs");
}

std::unique_ptr<FrameSource> make_sequence_source(const std::string& lp, const std::string& rp) {
    std::vector<std::pair<std::string, std::string>> pairs;
    for (int i = 0;; ++i) {
        char l[4096], r[4096];
        std::snprintf(l, sizeof l, lp.c_str(), i);
        std::snprintf(r, sizeof r, rp.c_str(), i);
        if (!std::filesystem::is_regular_file(l) || !std::filesystem::is_regular_file(r)) break;
        pairs.push_back({l, r});
    }
    if (pairs.empty()) throw Error(lp + ": no frame 0 of the sequence");
    return make_pair_source(pairs);
}

std::unique_ptr<FrameSource> make_video_source(const std::string& path) { return std::make_unique<VideoSource>(path); }

std::unique_ptr<FrameSource> make_memory_source(std::vector<std::pair<cv::Mat, cv::Mat>> frames, std::string what) {
    return std::make_unique<MemorySource>(std::move(frames), std::move(what));
}

}  // namespace svp
