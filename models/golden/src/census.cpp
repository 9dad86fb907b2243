#include "svp/golden/census.h"

#include <algorithm>
#include "svp/golden/sgm_kernel.h"

namespace svp {

// The SIMD kernel computes the codes in byte planes (sgm_kernel.h); this
// packs them into one CensusCode per pixel (byte j = bits 8j..8j+7).
CensusImage census_transform(const cv::Mat& grey, int window, int row_begin, int row_end) {
    CV_Assert(grey.type() == CV_8UC1);
    CensusImage c;
    c.width = grey.cols;
    c.height = grey.rows;
    c.window = window;
    if (row_end < 0) row_end = c.height;
    row_begin = std::clamp(row_begin, 0, c.height);
    row_end = std::clamp(row_end, row_begin, c.height);
    c.row0 = row_begin;
    c.code.assign(size_t(c.width) * (row_end - row_begin), CensusCode{});
    if (row_end == row_begin || c.width == 0) return c;
    kernel::CensusPlanes planes;
    kernel::census_planes(grey.ptr<uint8_t>(), grey.step, c.width, c.height, window, row_begin, row_end, false,
                          planes);
    for (int y = row_begin; y < row_end; ++y) {
        CensusCode* out = &c.code[size_t(y - c.row0) * c.width];
        for (int j = 0; j < planes.planes; ++j) {
            const uint8_t* src = planes.plane(y, j);
            for (int x = 0; x < c.width; ++x) {
                if (j < 8)
                    out[x].lo |= uint64_t(src[x]) << (8 * j);
                else
                    out[x].hi |= uint64_t(src[x]) << (8 * (j - 8));
            }
        }
    }
    return c;
}

}  // namespace svp
