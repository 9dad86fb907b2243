// The board's `.bin` map layout (README "The board's DDR map layout"): one
// little-endian 32-bit word per pixel, decoded by map_from_ddr as the remap
// IP decodes the words it reads from DDR. Input: one byte giving the map
// width (1 + byte % 64), then the words, row after row (a trailing partial
// row or word is dropped, as the firmware refuses a file of the wrong size).
// Checked: every word round-trips through map_from_ddr / map_to_ddr (the
// three fields cover all 32 bits, so decoding loses nothing), decoding row
// by row (the remap IP) equals decoding the whole map, and the fixed-point
// remap through any decoded map stays in bounds (ASan).
#include <cstring>
#include <opencv2/core.hpp>
#include "../fuzz_common.h"
#include "svp/golden/remap.h"

SVP_FUZZ_TARGET(map_words, nullptr) {
    if (size < 5) return 0;
    const int w = 1 + data[0] % 64;
    const size_t nwords = (size - 1) / 4;
    const int h = int(std::min<size_t>(nwords / size_t(w), 64));
    if (h == 0) return 0;
    std::vector<uint32_t> words(size_t(w) * h);
    for (size_t i = 0; i < words.size(); ++i) {
        const uint8_t* b = data + 1 + 4 * i;
        words[i] = uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
    }
    const svp::FixedMap m = svp::map_from_ddr(words.data(), w, h);
    svp::fuzz::note_accepted();
    if (m.width() != w || m.height() != h) svp::fuzz::broken("map_words", "decoded map has the wrong size");
    if (svp::map_to_ddr(m) != words) svp::fuzz::broken("map_words", "a DDR map word does not round-trip");
    for (int y = 0; y < h; ++y) {
        const svp::FixedMap row = svp::map_from_ddr(words.data() + size_t(y) * w, w, 1);
        if (std::memcmp(row.map1.ptr(0), m.map1.ptr(y), size_t(w) * 4) != 0 ||
            std::memcmp(row.map2.ptr(0), m.map2.ptr(y), size_t(w) * 2) != 0)
            svp::fuzz::broken("map_words", "row-by-row decoding differs from the whole map");
    }
    cv::Mat src(48, 64, CV_8UC1);
    for (int y = 0; y < src.rows; ++y)
        for (int x = 0; x < src.cols; ++x) src.at<uint8_t>(y, x) = uint8_t(x * 5 + y * 11);
    for (const svp::RemapArithmetic a : {svp::RemapArithmetic::board, svp::RemapArithmetic::opencv}) {
        const cv::Mat out = svp::remap_fixed(src, m, a);
        std::vector<uint8_t> rows(size_t(w) * h);
        svp::remap_rows(src, m, 0, h, rows.data(), a);
        if (std::memcmp(rows.data(), out.data, rows.size()) != 0)
            svp::fuzz::broken("map_words", "remap_rows differs from remap_fixed");
    }
    return 0;
}
