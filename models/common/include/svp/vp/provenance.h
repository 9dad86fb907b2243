#pragma once
// Simulator-side probe (the firmware never sees it): which camera frame the
// bytes in a DDR range came from, so the platform can measure latency from
// capture-complete to scanout without instrumenting the firmware.
#include <cstdint>
#include <map>
#include <systemc>

namespace svp {

struct FrameTag {
    int64_t seq = -1;                 // camera frame number, -1 = unknown
    sc_core::sc_time captured;        // when the frame was complete in DDR
};

class Provenance {
  public:
    void tag(uint64_t base, uint64_t size, const FrameTag& t) {
        erase(base, size);
        ranges_[base] = {base + size, t};
    }
    // Newest tag among the ranges overlapping [base, base+size).
    FrameTag lookup(uint64_t base, uint64_t size) const {
        FrameTag best;
        for (const auto& [b, e] : ranges_)
            if (b < base + size && base < e.end && e.tag.seq > best.seq) best = e.tag;
        return best;
    }
    // The data in `dst` was computed from `src`.
    void propagate(uint64_t src, uint64_t src_size, uint64_t dst, uint64_t dst_size) {
        tag(dst, dst_size, lookup(src, src_size));
    }

  private:
    struct Entry {
        uint64_t end;
        FrameTag tag;
    };
    void erase(uint64_t base, uint64_t size) {
        for (auto it = ranges_.begin(); it != ranges_.end();)
            if (it->first < base + size && base < it->second.end) it = ranges_.erase(it);
            else ++it;
    }
    std::map<uint64_t, Entry> ranges_;
};

}  // namespace svp
