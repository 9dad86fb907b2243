#pragma once
// Read-after-write hazards between the masters of one frame (simulator-side
// probe; the firmware never sees it). The DDR reports every AXI data access
// (the initiator's name rides in AxiExt), the HLS IPs report their runs
// (ap_start .. ap_done). A hazard is a run of block A whose AXI read of some
// bytes and another master B's write of them fall into that run:
//   - read_before_write: A read the bytes, B wrote them later in A's run, so
//     A computed from data B had not yet written;
//   - write_before_read: B wrote them after A's ap_start, before A's read, so
//     A computed from B's bytes, not from those in DDR at ap_start.
// Order is the order the accesses reached the DDR (what the reads returned);
// the times are the simulated ones (within a TLM quantum they may cross).
// Hazards of one (reader, run, writer, kind, buffer) on contiguous bytes are
// coalesced into one entry with the first and last read and write times.
// Installed like the timeline (a global pointer, null = off); the Soc
// installs one for every run. Reads outside a run (VGA, CPU) are not kept.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <vector>
#include <systemc>

namespace svp {

struct Hazard {
    std::string reader, writer;
    uint64_t run = 0;  // the reader's run (0-based)
    bool read_before_write = true;
    int buffer = -1;             // index into HazardTracker::buffers(), -1 = none named
    uint64_t begin = 0, end = 0; // bytes [begin, end)
    sc_core::sc_time read_first, read_last, write_first, write_last;
    uint64_t events = 0;  // (read, write) overlaps coalesced into this entry
};

struct NamedBuffer {
    std::string name;
    uint64_t base = 0, size = 0, row_bytes = 0;  // row_bytes 0: no rows
};

class HazardTracker {
  public:
    static constexpr size_t kMaxHazards = 10000;  // entries kept; the rest are counted

    static HazardTracker* get() { return instance_; }
    static void install(HazardTracker* t) { instance_ = t; }

    // Buffers hazards are named by (rows = (address - base) / row_bytes).
    void name_buffer(const std::string& name, uint64_t base, uint64_t size, uint64_t row_bytes);
    const std::vector<NamedBuffer>& buffers() const { return buffers_; }

    // An HLS IP's run between ap_start and ap_done.
    void run_begin(const char* who);
    void run_end(const char* who);
    // One AXI data access as it reached memory at simulated time t.
    void access(const char* who, bool read, uint64_t addr, uint64_t len, const sc_core::sc_time& t);

    const std::vector<Hazard>& hazards() const { return hazards_; }
    uint64_t dropped() const { return dropped_; }
    // Rows of a hazard in its buffer (first, last), or (-1, -1) without rows.
    std::pair<int64_t, int64_t> rows(const Hazard& h) const;
    std::string buffer_name(const Hazard& h) const { return h.buffer >= 0 ? buffers_[size_t(h.buffer)].name : "DDR"; }
    // The frame a reader's run computed (default: the run index).
    std::function<uint64_t(const std::string& reader, uint64_t run)> frame_of;
    uint64_t frame(const Hazard& h) const { return frame_of ? frame_of(h.reader, h.run) : h.run; }
    // One line per reader with hazards: "<reader>: N read-after-write hazards ...".
    std::map<std::string, std::string> summaries() const;

  private:
    struct Span {
        uint64_t end;
        sc_core::sc_time time;
        int who;        // writes: the writer
        uint64_t seq;   // writes: order of arrival
    };
    struct Master {
        std::string name;
        bool running = false;
        uint64_t runs = 0, start_seq = 0;
        std::map<uint64_t, Span> reads;  // this run's reads: disjoint, the first read time of each byte
    };
    int id(const char* who);
    void found(int reader, int writer, bool read_before_write, uint64_t b, uint64_t e, const sc_core::sc_time& rt,
               const sc_core::sc_time& wt);
    int buffer_of(uint64_t addr) const;

    static inline HazardTracker* instance_ = nullptr;
    std::deque<Master> masters_;
    std::unordered_map<std::string_view, int> ids_;  // views of masters_[i].name
    std::vector<int> running_;
    std::map<uint64_t, Span> writes_;  // disjoint: the last write of each byte
    uint64_t seq_ = 0;
    std::vector<NamedBuffer> buffers_;
    std::vector<Hazard> hazards_;
    std::map<std::tuple<int, uint64_t, int, bool, int>, size_t> last_;  // key -> its last entry
    uint64_t dropped_ = 0;
};

}  // namespace svp
