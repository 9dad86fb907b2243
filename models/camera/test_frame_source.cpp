// The side-by-side video input through its module (libsvp_video.so, loaded on
// first use): frames split into left/right halves and made grey, the last
// frame repeated, errors naming the file. The video is written here with
// cv::VideoWriter (lossless FFV1 when available, else MJPG).
#include <gtest/gtest.h>
#include <cstdio>
#include <dlfcn.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include "camera/frame_source.h"
#include "svp/golden/error.h"

namespace {

// Frame k: left half a horizontal ramp + k, right half a vertical ramp + 2k.
cv::Mat side_by_side(int k, int w, int h) {
    cv::Mat f(h, 2 * w, CV_8UC3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < 2 * w; ++x) {
            const int v = x < w ? (x * 4 + k * 10) : (y * 4 + k * 20);
            f.at<cv::Vec3b>(y, x) = cv::Vec3b::all(uint8_t(std::min(255, v)));
        }
    return f;
}

}  // namespace

TEST(FrameSource, SideBySideVideoThroughItsModule) {
    const int w = 64, h = 48, n = 3;
    std::string path = ::testing::TempDir() + "svp_test_video.avi";
    bool lossless = true;
    {
        cv::VideoWriter out(path, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 10, cv::Size(2 * w, h));
        if (!out.isOpened()) {
            lossless = false;
            out.open(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(2 * w, h));
        }
        if (!out.isOpened()) GTEST_SKIP() << "OpenCV cannot write a video here (no FFV1/MJPG encoder)";
        for (int k = 0; k < n; ++k) out.write(side_by_side(k, w, h));
    }
    const auto src = svp::make_video_source(path);
    ASSERT_EQ(src->size(), cv::Size(w, h));
    const double tol = lossless ? 0 : 12;  // MJPG is lossy
    for (int k = 0; k < n + 2; ++k) {  // past the end: the last frame again
        const auto [l, r] = src->frame(k);
        const int kk = std::min(k, n - 1);
        cv::Mat el, er;
        cv::cvtColor(side_by_side(kk, w, h)(cv::Rect(0, 0, w, h)), el, cv::COLOR_BGR2GRAY);
        cv::cvtColor(side_by_side(kk, w, h)(cv::Rect(w, 0, w, h)), er, cv::COLOR_BGR2GRAY);
        ASSERT_EQ(l.type(), CV_8UC1);
        EXPECT_LE(cv::norm(l, el, cv::NORM_L1) / l.total(), tol + 0.5) << "frame " << k;
        EXPECT_LE(cv::norm(r, er, cv::NORM_L1) / r.total(), tol + 0.5) << "frame " << k;
    }
    std::remove(path.c_str());
}

TEST(FrameSource, VideoErrorsNameTheFile) {
    try {
        svp::make_video_source("/nonexistent/clip.avi");
        FAIL() << "accepted";
    } catch (const svp::Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/clip.avi"), std::string::npos) << e.what();
    }
    const std::string junk = ::testing::TempDir() + "svp_not_a_video.avi";
    std::FILE* f = std::fopen(junk.c_str(), "w");
    std::fputs("not a video\n", f);
    std::fclose(f);
    try {
        svp::make_video_source(junk);
        FAIL() << "accepted";
    } catch (const svp::Error& e) {
        EXPECT_NE(std::string(e.what()).find(junk), std::string::npos) << e.what();
    }
    std::remove(junk.c_str());
}
