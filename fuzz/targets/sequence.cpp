// Image-sequence patterns (`run --left 'left_%04d.png' --right ...`): the
// user's printf pattern, counted from 0 until a file is missing
// (make_sequence_source). Input: the left pattern on the first line, the
// right one on the second (the left one again when absent or empty), both relative to
// a scratch folder holding seq/img_0000.png and seq/img_0001.png. Called only
// for patterns with a '%', as `run` does.
#include <opencv2/core.hpp>
#include "../fuzz_common.h"
#include "camera/frame_source.h"
#include "svp/golden/image_io.h"

namespace {
std::string g_dir;
void init() {
    g_dir = svp::fuzz::fresh_dir("seq");
    cv::Mat img(64, 80, CV_8UC1);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) img.at<uint8_t>(y, x) = uint8_t(x * 3 + y);
    svp::write_image(g_dir + "/img_0000.png", img);
    svp::write_image(g_dir + "/img_0001.png", img);
}
}  // namespace

SVP_FUZZ_TARGET(sequence, init) {
    const std::string s(reinterpret_cast<const char*>(data), size);
    const size_t nl = s.find('\n');
    const std::string l = s.substr(0, nl);
    std::string r = nl == std::string::npos ? l : s.substr(nl + 1);
    if (const size_t nl2 = r.find('\n'); nl2 != std::string::npos) r.resize(nl2);
    if (r.empty()) r = l;
    if (l.find('%') == std::string::npos) return 0;
    if (svp::fuzz::refusal_ok("sequence", [&] {
            const auto src = svp::make_sequence_source(g_dir + "/" + l, g_dir + "/" + r);
            (void)src->frame(0);
        }))
        svp::fuzz::note_accepted();
    return 0;
}
