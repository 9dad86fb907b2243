#pragma once
// Fixed-point remap (SPEC section 7), OpenCV maps, rectification from a
// stereo calibration, and the board's 4-bytes-per-pixel DDR map layout.
#include <cstdint>
#include <string>
#include <vector>
#include <opencv2/core.hpp>

namespace svp {

// OpenCV's fixed-point pair from convertMaps(..., CV_16SC2): map1 holds the
// integer source (x, y), map2 the interpolation index fy*32 + fx.
struct FixedMap {
    cv::Mat map1;  // CV_16SC2
    cv::Mat map2;  // CV_16UC1
    int width() const { return map1.cols; }
    int height() const { return map1.rows; }
};

constexpr int kRemapBits = 5;  // fractional bits (OpenCV INTER_BITS)

// out = bilinear fixed-point sample of src, 0 outside the image.
cv::Mat remap_fixed(const cv::Mat& src, const FixedMap& map);
// Rows [row_begin, row_end) of the output, written to out (stride = map width).
void remap_rows(const cv::Mat& src, const FixedMap& map, int row_begin, int row_end, uint8_t* out);

// From float maps (CV_32FC1 x and y, or CV_32FC2) via cv::convertMaps.
FixedMap fixed_from_float(const cv::Mat& mapx, const cv::Mat& mapy = cv::Mat());

// FileStorage with map1/map2 (CV_16SC2 + CV_16UC1), or rmap0/rmap1 as in the
// board folder. Throws svp::Error naming the file on any problem.
FixedMap load_map(const std::string& path);
void save_map(const std::string& path, const FixedMap& map);

struct StereoMaps {
    FixedMap left, right;
};
// OpenCV stereo calibration (FileStorage keys image_width, image_height,
// M1/K1, D1, M2/K2, D2, R, T): stereoRectify + initUndistortRectifyMap.
StereoMaps maps_from_calibration(const std::string& calib_path);

// Board DDR layout: one little-endian 32-bit word per pixel (see README).
std::vector<uint32_t> map_to_ddr(const FixedMap& map);
FixedMap map_from_ddr(const uint32_t* words, int width, int height);
uint32_t pack_map_word(int16_t x, int16_t y, uint16_t frac_index);
void unpack_map_word(uint32_t w, int16_t& x, int16_t& y, uint16_t& frac_index);

}  // namespace svp
