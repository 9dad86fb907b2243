// The image loader (image_io: read_grey for camera inputs, read_unchanged for
// ground truth and masks), on whatever OpenCV's imread decodes.
#include "../fuzz_common.h"
#include "svp/golden/image_io.h"

SVP_FUZZ_TARGET(image, nullptr) {
    const std::string path = svp::fuzz::write_input("image.png", data, size);
    bool any = false;
    any |= svp::fuzz::refusal_ok("image (read_grey)", [&] {
        const cv::Mat m = svp::read_grey(path);
        if (m.empty() || m.type() != CV_8UC1) svp::fuzz::broken("image", "read_grey returned no 8-bit grey image");
    }, path);
    any |= svp::fuzz::refusal_ok("image (read_unchanged)", [&] {
        const cv::Mat m = svp::read_unchanged(path);
        if (m.empty() || m.channels() != 1) svp::fuzz::broken("image", "read_unchanged returned no single-channel image");
    }, path);
    if (any) svp::fuzz::note_accepted();
    return 0;
}
