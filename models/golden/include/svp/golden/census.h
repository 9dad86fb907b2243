#pragma once
// Census transform, SPEC section 2.
#include <cstdint>
#include <vector>
#include <opencv2/core.hpp>

namespace svp {

// Up to 80 bits (w = 9): bit k lives in lo for k < 64, else in hi.
struct CensusCode {
    uint64_t lo = 0, hi = 0;
    bool operator==(const CensusCode& o) const { return lo == o.lo && hi == o.hi; }
};

inline int hamming(const CensusCode& a, const CensusCode& b) {
    return __builtin_popcountll(a.lo ^ b.lo) + __builtin_popcountll(a.hi ^ b.hi);
}

struct CensusImage {
    int width = 0, height = 0, window = 0;
    int row0 = 0;                  // first row held in `code`
    std::vector<CensusCode> code;  // rows row0.. row-major; zero where not census-valid
    const CensusCode* row(int y) const { return &code[size_t(y - row0) * width]; }
    const CensusCode& at(int x, int y) const { return row(y)[x]; }
    bool valid(int x, int y) const {
        int r = window / 2;
        return x >= r && x < width - r && y >= r && y < height - r;
    }
};

// Census codes of rows [row_begin, row_end) only (what a block needs). 8-bit grey input.
CensusImage census_transform(const cv::Mat& grey, int window, int row_begin = 0, int row_end = -1);

}  // namespace svp
