#include "svp/golden/census.h"

#include <algorithm>

namespace svp {

CensusImage census_transform(const cv::Mat& grey, int window, int row_begin, int row_end) {
    CV_Assert(grey.type() == CV_8UC1);
    CensusImage c;
    c.width = grey.cols;
    c.height = grey.rows;
    c.window = window;
    c.code.assign(size_t(c.width) * c.height, CensusCode{});
    const int r = window / 2;
    if (row_end < 0) row_end = c.height;
    const int y0 = std::max(row_begin, r), y1 = std::min(row_end, c.height - r);
    for (int y = y0; y < y1; ++y) {
        const uint8_t* rows[9];
        for (int dy = -r; dy <= r; ++dy) rows[dy + r] = grey.ptr<uint8_t>(y + dy);
        CensusCode* out = &c.code[size_t(y) * c.width];
        for (int x = r; x < c.width - r; ++x) {
            const uint8_t centre = rows[r][x];
            uint64_t lo = 0, hi = 0;
            int k = 0;
            // raster order over the window, centre skipped (SPEC 2)
            for (int dy = 0; dy < window; ++dy) {
                const uint8_t* row = rows[dy] + x - r;
                for (int dx = 0; dx < window; ++dx) {
                    if (dy == r && dx == r) continue;
                    uint64_t bit = row[dx] < centre;
                    if (k < 64) lo |= bit << k;
                    else hi |= bit << (k - 64);
                    ++k;
                }
            }
            out[x].lo = lo;
            out[x].hi = hi;
        }
    }
    return c;
}

}  // namespace svp
