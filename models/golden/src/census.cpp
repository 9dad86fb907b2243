#include "svp/golden/census.h"

#include <algorithm>

namespace svp {

namespace {
// dst[i] |= (src[i] < centre[i]) << bit, compiled for AVX2 and baseline.
__attribute__((target_clones("avx2", "default"))) void or_bit(uint64_t* __restrict dst, const uint8_t* __restrict src,
                                                            const uint8_t* __restrict centre, int n, int bit) {
    for (int i = 0; i < n; ++i) dst[i] |= uint64_t(src[i] < centre[i]) << bit;
}
}  // namespace

CensusImage census_transform(const cv::Mat& grey, int window, int row_begin, int row_end) {
    CV_Assert(grey.type() == CV_8UC1);
    CensusImage c;
    c.width = grey.cols;
    c.height = grey.rows;
    c.window = window;
    const int r = window / 2;
    if (row_end < 0) row_end = c.height;
    row_begin = std::clamp(row_begin, 0, c.height);
    row_end = std::clamp(row_end, row_begin, c.height);
    c.row0 = row_begin;
    c.code.assign(size_t(c.width) * (row_end - row_begin), CensusCode{});
    const int y0 = std::max(row_begin, r), y1 = std::min(row_end, c.height - r);
    // One pass per window position over the whole row (vectorises): bit k
    // of every code in the row, raster order, centre skipped (SPEC 2).
    const int n = c.width - 2 * r;
    std::vector<uint64_t> lo(std::max(n, 0)), hi(std::max(n, 0));
    for (int y = y0; y < y1 && n > 0; ++y) {
        std::fill(lo.begin(), lo.end(), 0);
        std::fill(hi.begin(), hi.end(), 0);
        const uint8_t* centre = grey.ptr<uint8_t>(y) + r;
        int k = 0;
        for (int dy = -r; dy <= r; ++dy) {
            const uint8_t* row = grey.ptr<uint8_t>(y + dy);
            for (int dx = -r; dx <= r; ++dx) {
                if (dy == 0 && dx == 0) continue;
                const uint8_t* src = row + r + dx;
                uint64_t* dst = k < 64 ? lo.data() : hi.data();
                const int bit = k < 64 ? k : k - 64;
                or_bit(dst, src, centre, n, bit);
                ++k;
            }
        }
        CensusCode* out = &c.code[size_t(y - c.row0) * c.width + r];
        for (int i = 0; i < n; ++i) out[i] = {lo[i], hi[i]};
    }
    return c;
}

}  // namespace svp
