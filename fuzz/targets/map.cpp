// The FileStorage map loader (`stereo-vp remap --map MAP.yml`): load_map
// (map1/map2 CV_16SC2 + CV_16UC1, rmap0/rmap1, float maps), then what
// `remap` does with it: the fixed-point remap of an image through the map
// (any source position, inside the image or not) and the board's DDR words.
#include <opencv2/core.hpp>
#include "../fuzz_common.h"
#include "filestorage.h"
#include "svp/golden/remap.h"

SVP_FUZZ_TARGET(map, nullptr) {
    const std::string path = svp::fuzz::write_input(svp::fuzz::filestorage_name("map", data, size), data, size);
    svp::FixedMap m;
    if (!svp::fuzz::refusal_ok("map", [&] { m = svp::load_map(path); }, path)) return 0;
    svp::fuzz::note_accepted();
    cv::Mat src(24, 32, CV_8UC1);
    for (int y = 0; y < src.rows; ++y)
        for (int x = 0; x < src.cols; ++x) src.at<uint8_t>(y, x) = uint8_t(x * 7 + y * 3);
    svp::fuzz::refusal_ok("map (remap)", [&] {
        const cv::Mat out = svp::remap_fixed(src, m, svp::RemapArithmetic::board);
        if (out.size() != m.map1.size()) svp::fuzz::broken("map", "remap output size differs from the map's");
        const std::vector<uint32_t> words = svp::map_to_ddr(m);
        if (words.size() != m.map1.total()) svp::fuzz::broken("map", "map_to_ddr word count differs from the map's pixels");
    });
    return 0;
}
