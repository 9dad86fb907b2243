#include "svp/golden/config.h"

#include <cerrno>
#include <cstdlib>
#include <limits>
#include "svp/golden/error.h"

namespace svp {

int parse_int(const std::string& text, const std::string& what) {
    errno = 0;
    char* end = nullptr;
    long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno || v < std::numeric_limits<int>::min() ||
        v > std::numeric_limits<int>::max())
        throw Error(what + ": '" + text + "' is not a whole number");
    return int(v);
}

double parse_double(const std::string& text, const std::string& what) {
    errno = 0;
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno)
        throw Error(what + ": '" + text + "' is not a number");
    return v;
}

static void check_range(const char* key, int v, int lo, int hi) {
    if (v < lo || v > hi)
        throw Error(std::string(key) + " = " + std::to_string(v) + " is out of range [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void SgmConfig::validate() const {
    check_range("image width", width, 1, 8192);
    check_range("image height", height, 1, 8192);
    check_range("sgm.disparities", disparities, 1, 256);
    check_range("sgm.window", window, 3, 9);
    if (window % 2 == 0)
        throw Error("sgm.window = " + std::to_string(window) + " must be odd (3, 5, 7 or 9)");
    check_range("sgm.p1", p1, 0, 255);
    check_range("sgm.p2", p2, 0, 255);
    if (p1 > p2)
        throw Error("sgm.p1 = " + std::to_string(p1) + " is larger than sgm.p2 = " +
                    std::to_string(p2));
    check_range("sgm.blocks", blocks, 1, 64);
    if (blocks > height)
        throw Error("sgm.blocks = " + std::to_string(blocks) + " is more than the " +
                    std::to_string(height) + " image rows");
    check_range("sgm.out_col_shift", out_col_shift, -64, 64);
    check_range("sgm.section_overlap", section_overlap, 0, height);
    if (disparities > width)
        throw Error("sgm.disparities = " + std::to_string(disparities) +
                    " is larger than the image width " + std::to_string(width));
}

bool SgmConfig::set(const std::string& key, const std::string& value) {
    if (key == "sgm.census_compare") {
        if (value == "lt") census_compare = CensusCompare::Lt;
        else if (value == "le") census_compare = CensusCompare::Le;
        else throw Error("sgm.census_compare: '" + value + "' is not lt or le");
        return true;
    }
    int* field = nullptr;
    if (key == "sgm.disparities") field = &disparities;
    else if (key == "sgm.window") field = &window;
    else if (key == "sgm.p1") field = &p1;
    else if (key == "sgm.p2") field = &p2;
    else if (key == "sgm.blocks") field = &blocks;
    else if (key == "sgm.out_col_shift") field = &out_col_shift;
    else if (key == "sgm.section_overlap") field = &section_overlap;
    else return false;
    *field = parse_int(value, key);
    return true;
}

}  // namespace svp
