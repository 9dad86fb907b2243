#include "median/median.h"

#include <algorithm>

namespace svp {

void median_rows(const uint8_t* in, int w, int h, int window, int row_begin, int row_end, uint8_t* out) {
    const int r = window / 2, n = window * window;
    uint8_t v[25];
    for (int y = row_begin; y < row_end; ++y)
        for (int x = 0; x < w; ++x) {
            int k = 0;
            for (int dy = -r; dy <= r; ++dy) {
                const uint8_t* row = in + size_t(std::clamp(y + dy, 0, h - 1)) * size_t(w);
                for (int dx = -r; dx <= r; ++dx) v[k++] = row[std::clamp(x + dx, 0, w - 1)];
            }
            std::nth_element(v, v + n / 2, v + n);
            out[size_t(y - row_begin) * size_t(w) + size_t(x)] = v[n / 2];
        }
}

}  // namespace svp
