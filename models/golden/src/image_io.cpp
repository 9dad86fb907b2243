#include "svp/golden/image_io.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>
#include "svp/golden/error.h"

namespace svp {

static cv::Mat read(const std::string& path, int flags) {
    if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such file");
    cv::Mat m;
    try {
        m = cv::imread(path, flags);
    } catch (const cv::Exception&) {
    }
    if (m.empty()) throw Error(path + ": not a readable image");
    return m;
}

cv::Mat read_grey(const std::string& path) { return read(path, cv::IMREAD_GRAYSCALE); }

cv::Mat read_unchanged(const std::string& path) {
    cv::Mat m = read(path, cv::IMREAD_UNCHANGED);
    if (m.channels() != 1) throw Error(path + ": expected a single-channel image");
    return m;
}

static std::string temp_name(const std::string& path) {
    std::filesystem::path p(path);
    return (p.parent_path() / ("." + p.stem().string() + ".tmp" + std::to_string(getpid()) +
                               p.extension().string())).string();
}

// SPEC 1: images are written losslessly, so only lossless formats are taken
// (imwrite would otherwise happily write a lossy .jpg).
static bool lossless_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".png" || ext == ".pgm" || ext == ".ppm" || ext == ".pnm";
}

void write_image(const std::string& path, const cv::Mat& img) {
    if (!lossless_extension(path))
        throw Error(path + ": cannot write image (use .png or .pgm in an existing folder)");
    const std::string tmp = temp_name(path);
    bool ok = false;
    try {
        ok = cv::imwrite(tmp, img);
    } catch (const cv::Exception&) {
    }
    if (!ok) {
        std::remove(tmp.c_str());
        throw Error(path + ": cannot write image (use .png or .pgm in an existing folder)");
    }
    std::filesystem::rename(tmp, path);
}

void write_text(const std::string& path, const std::string& text) {
    const std::string tmp = temp_name(path);
    {
        std::ofstream f(tmp, std::ios::binary);
        f << text;
        if (!f) {
            std::remove(tmp.c_str());
            throw Error(path + ": cannot write file");
        }
    }
    std::filesystem::rename(tmp, path);
}

}  // namespace svp
