#include "svp/golden/remap.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include "svp/golden/error.h"

namespace svp {

void remap_rows(const cv::Mat& src, const FixedMap& map, int row_begin, int row_end, uint8_t* out) {
    CV_Assert(src.type() == CV_8UC1 && map.map1.type() == CV_16SC2 && map.map2.type() == CV_16UC1);
    const int sw = src.cols, sh = src.rows, w = map.width();
    auto pix = [&](int x, int y) -> int {
        return (x >= 0 && x < sw && y >= 0 && y < sh) ? src.at<uint8_t>(y, x) : 0;
    };
    for (int y = row_begin; y < row_end; ++y) {
        const cv::Vec2s* m1 = map.map1.ptr<cv::Vec2s>(y);
        const uint16_t* m2 = map.map2.ptr<uint16_t>(y);
        uint8_t* o = out + size_t(y - row_begin) * w;
        for (int x = 0; x < w; ++x) {
            const int xi = m1[x][0], yi = m1[x][1];
            const int idx = m2[x] & 1023;
            const int fx = idx & 31, fy = idx >> 5;
            const int v = (32 - fx) * (32 - fy) * pix(xi, yi) + fx * (32 - fy) * pix(xi + 1, yi) +
                          (32 - fx) * fy * pix(xi, yi + 1) + fx * fy * pix(xi + 1, yi + 1);
            o[x] = uint8_t((v + 512) >> 10);
        }
    }
}

cv::Mat remap_fixed(const cv::Mat& src, const FixedMap& map) {
    cv::Mat out(map.height(), map.width(), CV_8UC1);
    remap_rows(src, map, 0, map.height(), out.data);
    return out;
}

FixedMap fixed_from_float(const cv::Mat& mapx, const cv::Mat& mapy) {
    FixedMap m;
    cv::convertMaps(mapx, mapy, m.map1, m.map2, CV_16SC2, false);
    return m;
}

// Checked before cv::FileStorage::open, which logs its own line to stderr for
// a missing file (the command line promises one line naming the problem).
static void check_readable(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such file");
    if (!std::ifstream(path)) throw Error(path + ": cannot read file");
}

static FixedMap from_pair(const cv::Mat& a, const cv::Mat& b, const std::string& path) {
    if (a.empty()) throw Error(path + ": no map1/rmap0 matrix");
    FixedMap m;
    if (a.type() == CV_16SC2) {
        m.map1 = a;
        if (b.empty()) m.map2 = cv::Mat::zeros(a.size(), CV_16UC1);
        else if (b.type() == CV_16UC1 && b.size() == a.size()) m.map2 = b;
        else throw Error(path + ": map2/rmap1 must be CV_16UC1 of the same size as map1");
    } else if (a.channels() == 1 && !b.empty() && b.size() == a.size() && b.type() == a.type()) {
        if (a.depth() == CV_32F) return fixed_from_float(a, b);
        if (a.depth() != CV_16U && a.depth() != CV_16S)
            throw Error(path + ": unsupported map element type");
        // Two integer maps (x, y) with no fractions, as in the ELP files.
        cv::Mat xs, ys;
        a.convertTo(xs, CV_16S);
        b.convertTo(ys, CV_16S);
        cv::merge(std::vector<cv::Mat>{xs, ys}, m.map1);
        m.map2 = cv::Mat::zeros(a.size(), CV_16UC1);
    } else if (a.type() == CV_32FC2) {
        return fixed_from_float(a);
    } else {
        throw Error(path + ": maps must be CV_16SC2 + CV_16UC1, two CV_32FC1 or two integer maps");
    }
    return m;
}

FixedMap load_map(const std::string& path) {
    check_readable(path);
    cv::FileStorage fs;
    try {
        if (!fs.open(path, cv::FileStorage::READ)) throw Error(path + ": cannot open map file");
    } catch (const cv::Exception&) {
        throw Error(path + ": not a readable OpenCV FileStorage file");
    }
    cv::Mat a, b;
    try {
        if (!fs["map1"].empty()) {
            fs["map1"] >> a;
            fs["map2"] >> b;
        } else {
            fs["rmap0"] >> a;
            fs["rmap1"] >> b;
        }
    } catch (const cv::Exception&) {
        throw Error(path + ": malformed map matrices");
    }
    return from_pair(a, b, path);
}

void save_map(const std::string& path, const FixedMap& map) {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw Error(path + ": cannot write map file");
    fs << "map1" << map.map1 << "map2" << map.map2;
}

static cv::Mat read_mat(const cv::FileStorage& fs, const char* a, const char* b, const std::string& path) {
    cv::Mat m;
    if (!fs[a].empty()) fs[a] >> m;
    else if (b && !fs[b].empty()) fs[b] >> m;
    if (m.empty()) throw Error(path + ": calibration has no " + a);
    m.convertTo(m, CV_64F);
    return m;
}

StereoMaps maps_from_calibration(const std::string& path) {
    check_readable(path);
    cv::FileStorage fs;
    try {
        if (!fs.open(path, cv::FileStorage::READ)) throw Error(path + ": cannot open calibration file");
    } catch (const cv::Exception&) {
        throw Error(path + ": not a readable OpenCV FileStorage file");
    }
    int w = 0, h = 0;
    fs["image_width"] >> w;
    fs["image_height"] >> h;
    if (w <= 0 || h <= 0) throw Error(path + ": calibration has no image_width/image_height");
    cv::Mat k1 = read_mat(fs, "M1", "K1", path), d1 = read_mat(fs, "D1", nullptr, path);
    cv::Mat k2 = read_mat(fs, "M2", "K2", path), d2 = read_mat(fs, "D2", nullptr, path);
    cv::Mat r = read_mat(fs, "R", nullptr, path), t = read_mat(fs, "T", nullptr, path);
    cv::Mat r1, r2, p1, p2, q;
    const cv::Size size(w, h);
    cv::stereoRectify(k1, d1, k2, d2, size, r, t, r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY, 0, size);
    StereoMaps maps;
    cv::initUndistortRectifyMap(k1, d1, r1, p1, size, CV_16SC2, maps.left.map1, maps.left.map2);
    cv::initUndistortRectifyMap(k2, d2, r2, p2, size, CV_16SC2, maps.right.map1, maps.right.map2);
    return maps;
}

// [31:21] y, [20:10] x (unsigned 11-bit source position), [9:0] fy*32+fx:
// decoded from reference/board/elp640_*_rmap.bin (see README). The field is
// unsigned, so negative positions are clamped to 0 as the authors' driver did.
uint32_t pack_map_word(int16_t x, int16_t y, uint16_t frac_index) {
    auto field = [](int v) { return uint32_t(std::clamp(v, 0, 2047)); };
    return (field(y) << 21) | (field(x) << 10) | (frac_index & 0x3FFu);
}

void unpack_map_word(uint32_t w, int16_t& x, int16_t& y, uint16_t& frac_index) {
    y = int16_t(w >> 21);
    x = int16_t((w >> 10) & 0x7FFu);
    frac_index = uint16_t(w & 0x3FFu);
}

std::vector<uint32_t> map_to_ddr(const FixedMap& map) {
    std::vector<uint32_t> words(size_t(map.width()) * map.height());
    for (int y = 0; y < map.height(); ++y) {
        const cv::Vec2s* m1 = map.map1.ptr<cv::Vec2s>(y);
        const uint16_t* m2 = map.map2.ptr<uint16_t>(y);
        for (int x = 0; x < map.width(); ++x)
            words[size_t(y) * map.width() + x] = pack_map_word(m1[x][0], m1[x][1], m2[x]);
    }
    return words;
}

FixedMap map_from_ddr(const uint32_t* words, int width, int height) {
    FixedMap m;
    m.map1.create(height, width, CV_16SC2);
    m.map2.create(height, width, CV_16UC1);
    for (int y = 0; y < height; ++y) {
        cv::Vec2s* m1 = m.map1.ptr<cv::Vec2s>(y);
        uint16_t* m2 = m.map2.ptr<uint16_t>(y);
        for (int x = 0; x < width; ++x)
            unpack_map_word(words[size_t(y) * width + x], m1[x][0], m1[x][1], m2[x]);
    }
    return m;
}

}  // namespace svp
