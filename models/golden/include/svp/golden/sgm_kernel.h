#pragma once
// The SIMD kernel of the golden model (SPEC 2-5): census in byte planes and
// the single-storage four-path MGM aggregation in 8-bit lanes, written with
// Highway and dispatched at run time to the best target the CPU executes
// (src/sgm_kernel.cpp). No OpenCV here, so the kernel translation unit also
// compiles for targets without it (the aarch64 cross-compile test).
//
// sgm.h / census.h are the model's API; this header is for them, the tests
// (every compiled target against the plain reference) and the benchmarks
// (census and aggregation timed apart).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace svp::kernel {

// The widest vector the kernel is compiled for (AVX-512: 64 x 8 bit). Buffers
// are aligned to it and padded for it, whatever target runs.
constexpr int kMaxLanes = 64;

// Bytes of a census code: ceil((w*w - 1) / 8), i.e. 1, 3, 6, 10 for w = 3, 5, 7, 9.
constexpr int census_bytes(int window) { return (window * window - 1 + 7) / 8; }

// 64-byte aligned bytes, uninitialised.
struct AlignedBytes {
    struct Free {
        void operator()(uint8_t* p) const;
    };
    std::unique_ptr<uint8_t[], Free> ptr;
    size_t size = 0;
    void resize(size_t n);  // discards the contents when it grows
    uint8_t* data() const { return ptr.get(); }
};

// Census codes of rows [row0, row0 + rows) in byte planes: plane j of row y
// holds byte j (code bits 8j..8j+7, bit k as in SPEC 2) of every pixel's
// code, so the kernel XORs and popcounts 8-bit lanes. A mirrored image stores
// column x at index width-1-x: the right image's codes cR(x - d) for
// d = 0, 1, 2, ... are then at increasing addresses, one vector load per
// disparity chunk. Codes of pixels that are not census-valid are 0.
struct CensusPlanes {
    int width = 0, height = 0, window = 0;
    int row0 = 0, rows = 0, planes = 0;
    bool mirrored = false;
    size_t pitch = 0;  // bytes per plane row: >= width + 256 + kMaxLanes, a multiple of 64; the pad is 0
    AlignedBytes storage;

    const uint8_t* plane(int y, int j) const {
        return storage.data() + (size_t(y - row0) * planes + j) * pitch;
    }
    uint8_t* plane(int y, int j) { return storage.data() + (size_t(y - row0) * planes + j) * pitch; }
    // Sets the geometry and (re)allocates the storage, uninitialised: the
    // writers (census_planes, the CensusImage conversion) write every byte.
    void reset(int width, int height, int window, int row_begin, int row_end, bool mirrored);
};

// SPEC 2 on rows [row_begin, row_end) of an 8-bit image of width x height
// (row stride `stride` bytes): out is reset to those rows and filled.
void census_planes(const uint8_t* image, size_t stride, int width, int height, int window, int row_begin,
                   int row_end, bool mirrored, CensusPlanes& out);

struct AggregationParams {
    int disparities = 92;  // D, 1..256
    int p1 = 8, p2 = 96;   // 0 <= P1 <= P2 <= 255
    // sgm.cost_bits (config.h): L saturates at 2^cost_bits - 1, 5..8.
    int cost_bits = 8;
    // sgm.paths: bit 0 left, 1 top-left, 2 top, 3 top-right (SPEC 4's order); not 0.
    unsigned paths = 0xF;
    // The SPEC arithmetic (8 bits, four paths): the kernel's fastest form.
    bool spec() const { return cost_bits == 8 && paths == 0xF; }
};

// SPEC 3-5 on rows [row_begin, row_end) of the image the planes came from
// (left not mirrored, right mirrored, same geometry, both holding those rows):
// the aggregation starts afresh at row_begin (SPEC 6) and the disparities go
// to out (row stride = width bytes, one row per aggregated row).
void aggregate_rows(const CensusPlanes& left, const CensusPlanes& right, const AggregationParams& p,
                    int row_begin, int row_end, uint8_t* out);

// Objects kept for reuse across calls (work buffers: a fresh megabyte per
// call costs page faults on every frame). Thread-safe.
template <class T>
class Pool {
public:
    class Lease {
    public:
        Lease(Pool& pool, std::unique_ptr<T> obj) : pool_(pool), obj_(std::move(obj)) {}
        Lease(const Lease&) = delete;
        Lease& operator=(const Lease&) = delete;
        ~Lease() { pool_.put(std::move(obj_)); }
        T& operator*() const { return *obj_; }
        T* operator->() const { return obj_.get(); }

    private:
        Pool& pool_;
        std::unique_ptr<T> obj_;
    };
    Lease take() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (free_.empty()) return Lease(*this, std::make_unique<T>());
        std::unique_ptr<T> obj = std::move(free_.back());
        free_.pop_back();
        return Lease(*this, std::move(obj));
    }

private:
    void put(std::unique_ptr<T> obj) {
        std::lock_guard<std::mutex> lock(mutex_);
        free_.push_back(std::move(obj));
    }
    std::mutex mutex_;
    std::vector<std::unique_ptr<T>> free_;
};

// floor((a[i] + b[i] + c[i] + e[i]) / 4) for i < n by the kernel's 8-bit
// method (for the tests of its exactness).
void quarter_sum(const uint8_t* a, const uint8_t* b, const uint8_t* c, const uint8_t* e, size_t n, uint8_t* out);

// --- Targets (Highway's HWY_* bits) --------------------------------------
// Targets compiled into the kernel, best first.
std::vector<int64_t> compiled_targets();
// The target the dispatcher calls now (follows hwy::SetSupportedTargetsForTest).
int64_t dispatched_target();
const char* target_name(int64_t target);

}  // namespace svp::kernel
