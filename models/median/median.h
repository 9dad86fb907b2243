#pragma once
// The disparity median filter's function (the post-processing block the
// authors' later Ultra96 design adds after the SGM blocks): each output pixel
// is the median of the window x window neighbourhood of the input, rows and
// columns outside the frame replaced by the nearest edge pixel (what a line
// buffer that repeats its first/last row and column computes, and
// cv::medianBlur's border for 8-bit images).
#include <cstdint>

namespace svp {

// window: 3 or 5. Rows [row_begin, row_end) of the output; `in` is the whole
// width x height frame, `out` points at output row row_begin.
void median_rows(const uint8_t* in, int width, int height, int window, int row_begin, int row_end, uint8_t* out);

inline void median_frame(const uint8_t* in, int width, int height, int window, uint8_t* out) {
    median_rows(in, width, height, window, 0, height, out);
}

}  // namespace svp
