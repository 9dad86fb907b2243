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

// The two bilinear arithmetics of SPEC 7 (key remap.arithmetic).
//   board:  the board's remap_hls IP: separable, each pass truncated,
//           a = ((32-fx) p00 + fx p01) >> 5, b likewise on the row below,
//           out = ((32-fy) a + fy b) >> 5. Equals every pixel of the board's
//           captures (reference/fpga/remap/, tests/remap_board).
//   opencv: one rounded 2-D sum, (sum of the four weights x pixels + 512) >> 10,
//           bit-exact with cv::remap(INTER_LINEAR, BORDER_CONSTANT 0); equals
//           about 26 % of the board's rectified pixels.
enum class RemapArithmetic { board, opencv };
const char* remap_arithmetic_name(RemapArithmetic a);
RemapArithmetic remap_arithmetic_from(const std::string& name);  // "board" / "opencv"; svp::Error otherwise

// out = bilinear fixed-point sample of src, 0 outside the image.
cv::Mat remap_fixed(const cv::Mat& src, const FixedMap& map, RemapArithmetic arithmetic);
// Rows [row_begin, row_end) of the output, written to out (stride = map width).
void remap_rows(const cv::Mat& src, const FixedMap& map, int row_begin, int row_end, uint8_t* out,
                RemapArithmetic arithmetic);

// From float maps (CV_32FC1 x and y, or CV_32FC2) via cv::convertMaps.
FixedMap fixed_from_float(const cv::Mat& mapx, const cv::Mat& mapy = cv::Mat());

// FileStorage with map1/map2 (CV_16SC2 + CV_16UC1), or rmap0/rmap1 as in the
// board folder; or, for a path ending in .bin, the board's DDR words (below:
// no header, so the frame's width x height must be given and the file must
// hold exactly width*height*4 bytes). Throws svp::Error naming the file on
// any problem.
FixedMap load_map(const std::string& path, int width = 0, int height = 0);
bool is_ddr_map_path(const std::string& path);  // ends in .bin
// The .bin file's words, checked for its size (width*height*4 bytes).
std::vector<uint32_t> load_ddr_map_words(const std::string& path, int width, int height);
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
