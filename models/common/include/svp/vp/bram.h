#pragma once
// On-chip memories a PL block declares, and their 7-series RAMB18 count
// (SPEC section 11): per bank of depth ceil(depth/banks), the cheapest
// aspect ratio of 16Kx1, 8Kx2, 4Kx4, 2Kx9, 1Kx18, 512x36 (SDP); arrays of
// at most `kLutramBits` go to LUTRAM/registers (no BRAM).
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace svp {

struct OnChipMemory {
    std::string name;
    uint64_t depth = 0;   // words
    uint32_t width = 0;   // bits per word
    uint32_t banks = 1;   // HLS array_partition factor (each bank its own RAM)
    std::string note;     // what it holds, why this shape
};

constexpr uint64_t kLutramBits = 1024;

inline uint64_t bram18_for(const OnChipMemory& m) {
    if (m.depth * m.width <= kLutramBits || m.width == 0) return 0;
    static const uint32_t shapes[][2] = {{16384, 1}, {8192, 2}, {4096, 4}, {2048, 9}, {1024, 18}, {512, 36}};
    const uint64_t bank_depth = (m.depth + m.banks - 1) / m.banks;
    uint64_t best = UINT64_MAX;
    for (const auto& s : shapes) {
        const uint64_t n = ((m.width + s[1] - 1) / s[1]) * ((bank_depth + s[0] - 1) / s[0]);
        best = std::min<uint64_t>(best, n);
    }
    return best * m.banks;
}

inline uint64_t bram18_total(const std::vector<OnChipMemory>& mems) {
    uint64_t n = 0;
    for (const auto& m : mems) n += bram18_for(m);
    return n;
}

}  // namespace svp
