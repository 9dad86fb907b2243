#include "camera/frame_source.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <dlfcn.h>
#include <unistd.h>
#include <opencv2/imgproc.hpp>
#include "camera/video_module.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"
#include "svp/golden/input_limits.h"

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

// libsvp_video.so (video_module.h): installed beside the executable (PREFIX/lib/<multiarch>/stereo-vp),
// else next to it, else where the build put it.
OpenVideoFn video_module(const std::string& video) {
    static std::once_flag once;
    static OpenVideoFn fn = nullptr;
    static std::string why;
    std::call_once(once, [] {
        std::vector<std::string> tries;
        char exe[4096];
        const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
        if (n > 0) {
            const std::filesystem::path dir = std::filesystem::path(std::string(exe, size_t(n))).parent_path();
            for (const std::filesystem::path& t : {dir / SVP_VIDEO_MODULE_REL, dir / "libsvp_video.so"})
                if (std::filesystem::is_regular_file(t)) tries.push_back(t.lexically_normal().string());
        }
        tries.push_back(SVP_VIDEO_MODULE);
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

// Decodes on demand and keeps only the frame last asked for: the camera asks
// in increasing order, so memory does not grow with the video's length.
class VideoSource : public FrameSource {
  public:
    explicit VideoSource(const std::string& path) : path_(path) {
        if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such file");
        open();
        if (!next()) throw Error(path + ": video has no frames");
        size_ = current_.first.size();
        if (size_.width < 1 || size_.width > limits::kImageSide || size_.height > limits::kImageSide)
            throw Error(path + ": video frames of " + std::to_string(2 * size_.width) + "x" + std::to_string(size_.height) +
                        " are not a side-by-side pair the tool reads");
    }
    std::pair<cv::Mat, cv::Mat> frame(int i) override {
        if (i < index_) {  // backwards: start again
            open();
            index_ = -1;
            next();
        }
        while (index_ < i && !ended_) next();
        return current_;  // past the end: the last frame again
    }
    cv::Size size() const override { return size_; }
    std::string describe() const override { return "side-by-side video " + path_; }

  private:
    void open() {
        cap_.reset();
        const OpenVideoFn open_video = video_module(path_);
        CaughtStderr caught;  // FFmpeg's own lines
        cap_.reset(open_video(path_.c_str()));
        const std::string why = caught.first_line();
        if (!cap_) throw Error(path_ + ": not a readable video" + (why.empty() ? "" : " (" + why + ")"));
        ended_ = false;
    }
    bool next() {
        cv::Mat f;
        bool ok;
        {
            CaughtStderr caught;
            ok = cap_->read(f);
        }
        if (!ok || f.cols < 2) {
            ended_ = true;
            return false;
        }
        cv::Mat g;
        if (f.channels() == 3) cv::cvtColor(f, g, cv::COLOR_BGR2GRAY);
        else g = f;
        const int w = g.cols / 2;
        if (index_ >= 0 && cv::Size(w, g.rows) != size_)
            throw Error(path_ + ": frame " + std::to_string(index_ + 1) + " changes size");
        current_ = {g(cv::Rect(0, 0, w, g.rows)).clone(), g(cv::Rect(w, 0, w, g.rows)).clone()};
        ++index_;
        return true;
    }
    std::string path_;
    std::unique_ptr<VideoReader> cap_;
    cv::Size size_;
    int index_ = -1;
    bool ended_ = false;
    std::pair<cv::Mat, cv::Mat> current_;
};

// An image sequence: every pair's size checked from the file headers up
// front, each pair decoded when the camera asks for it.
class SequenceSource : public FrameSource {
  public:
    SequenceSource(std::vector<std::pair<std::string, std::string>> pairs, std::string what)
        : pairs_(std::move(pairs)), what_(std::move(what)) {
        for (const auto& [ln, rn] : pairs_) {
            const cv::Size l = image_size(ln), r = image_size(rn);
            if (l != r)
                throw Error("left " + ln + " is " + std::to_string(l.width) + "x" + std::to_string(l.height) + " but right " + rn +
                            " is " + std::to_string(r.width) + "x" + std::to_string(r.height));
            if (size_.area() && l != size_)
                throw Error(ln + " is " + std::to_string(l.width) + "x" + std::to_string(l.height) + " but " + pairs_[0].first +
                            " is " + std::to_string(size_.width) + "x" + std::to_string(size_.height));
            size_ = l;
        }
    }
    std::pair<cv::Mat, cv::Mat> frame(int i) override {
        const int k = std::min<int>(i, int(pairs_.size()) - 1);
        if (k != index_) {
            current_ = {read_grey(pairs_[k].first), read_grey(pairs_[k].second)};
            index_ = k;
        }
        return current_;
    }
    cv::Size size() const override { return size_; }
    std::string describe() const override { return what_; }

  private:
    std::vector<std::pair<std::string, std::string>> pairs_;
    std::string what_;
    cv::Size size_;
    int index_ = -1;
    std::pair<cv::Mat, cv::Mat> current_;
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

SequencePattern::SequencePattern(const std::string& pattern, const std::string& what) {
    // One integer conversion %d / %i / %u with optional 0 flag and a width of
    // at most 2 digits; %% is a literal percent sign. The user's text is never
    // handed to printf as a format (issue 11: '%n' crashed the run).
    auto bad = [&](const std::string& why) {
        return Error(what + " '" + pattern + "': " + why + " (a sequence pattern has one integer conversion such as %d or %04d; %% for a literal %)");
    };
    int conversions = 0;
    std::string cur;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            cur += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            cur += '%';
            ++i;
            continue;
        }
        size_t j = i + 1;
        bool zero = false;
        if (j < pattern.size() && pattern[j] == '0') zero = true, ++j;
        int width = 0, digits = 0;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) {
            width = width * 10 + (pattern[j++] - '0');
            if (++digits > 2) throw bad("field width of more than 2 digits");
        }
        if (j >= pattern.size() || (pattern[j] != 'd' && pattern[j] != 'i' && pattern[j] != 'u'))
            throw bad(std::string("'%") + pattern.substr(i + 1, j - i) + "' is not an integer conversion");
        if (++conversions > 1) throw bad("more than one integer conversion");
        prefix_ = cur;
        cur.clear();
        zero_ = zero;
        width_ = width;
        i = j;
    }
    if (conversions == 0) throw bad("no integer conversion");
    suffix_ = cur;
}

std::string SequencePattern::at(int i) const {
    std::string n = std::to_string(i);
    if (int(n.size()) < width_) n.insert(0, size_t(width_) - n.size(), zero_ ? '0' : ' ');
    return prefix_ + n + suffix_;
}

std::unique_ptr<FrameSource> make_sequence_source(const std::string& lp, const std::string& rp) {
    const SequencePattern l(lp, "--left"), r(rp, "--right");
    std::vector<std::pair<std::string, std::string>> pairs;
    for (int i = 0; i < kMaxSequenceFrames; ++i) {
        std::error_code ec;
        const std::string ln = l.at(i), rn = r.at(i);
        if (!std::filesystem::is_regular_file(ln, ec) || !std::filesystem::is_regular_file(rn, ec)) break;
        pairs.push_back({ln, rn});
    }
    if (pairs.empty()) throw Error(lp + ": no frame 0 of the sequence (" + l.at(0) + ")");
    return std::make_unique<SequenceSource>(std::move(pairs), "image sequence " + lp);
}

std::unique_ptr<FrameSource> make_video_source(const std::string& path) { return std::make_unique<VideoSource>(path); }

std::unique_ptr<FrameSource> make_memory_source(std::vector<std::pair<cv::Mat, cv::Mat>> frames, std::string what) {
    return std::make_unique<MemorySource>(std::move(frames), std::move(what));
}

}  // namespace svp
