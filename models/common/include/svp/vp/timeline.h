#pragma once
// Optional activity timeline, written as Chrome/Perfetto trace-event JSON
// ({"traceEvents": [...], "displayTimeUnit": "ns"}, timestamps in us).
// Off unless `stereo-vp run --timeline FILE` installs one: models test the
// global pointer, so tracing costs one branch when it is off:
//
//   if (auto* t = Timeline::get()) t->span("PL", name(), "compute", start, dur);
//
// A track is (process, thread): one process per component (the PL blocks,
// each interconnect, the DDR), one thread per block / master / port. Spans
// that overlap on a track (e.g. a master's concurrent reads) are spread
// over extra lanes ("name", "name #2", ...) when written, so every lane is
// properly nested as the format requires. At most `max_events` events are
// kept (instants excepted); the rest are counted and reported in "otherData".
//
// Besides spans: counter tracks ("C" events: a value that holds until the
// next one, e.g. a port's MB/s or a block's busy 0/1), and flows: two spans
// joined by an arrow (Perfetto's flow v2, "bind_id" with "flow_out" on the
// first and "flow_in" on the second), kept or dropped as a pair.
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>
#include <systemc>

namespace svp {

class Timeline {
  public:
    static constexpr size_t kDefaultMaxEvents = 200000;

    explicit Timeline(size_t max_events = kDefaultMaxEvents) : max_events_(max_events) {}

    // The installed timeline, or nullptr when tracing is off.
    static Timeline* get() { return instance_; }
    static void install(Timeline* t) { instance_ = t; }

    // False once the event cap is reached (callers may skip building names).
    bool want() {
        if (events_.size() < max_events_) return true;
        ++dropped_;
        return false;
    }
    // An "X" complete event from `start` lasting `dur`; addr/bytes go into args when bytes != 0.
    void span(const std::string& process, const std::string& thread, const std::string& name,
              const sc_core::sc_time& start, const sc_core::sc_time& dur, uint64_t addr = 0, uint64_t bytes = 0);
    // A "C" counter event: `series` of counter `name` (a track of `process`;
    // Perfetto names it "name series") is `value` from `at` on.
    void counter(const std::string& process, const std::string& name, const std::string& series,
                 const sc_core::sc_time& at, double value);
    // Two spans of one track joined by a flow arrow from the first to the
    // second (e.g. a block's ap_start to its interrupt); both or neither kept
    // (a pair past the cap counts as two dropped events).
    void flow(const std::string& process, const std::string& thread, const std::string& from_name,
              const sc_core::sc_time& from, const sc_core::sc_time& from_dur, const std::string& to_name,
              const sc_core::sc_time& to, const sc_core::sc_time& to_dur);
    // An "i" instant event (thread scope); not subject to the cap.
    void instant(const std::string& process, const std::string& thread, const std::string& name,
                 const sc_core::sc_time& at);

    size_t events() const { return events_.size(); }
    size_t flows() const { return flows_; }
    size_t dropped() const { return dropped_; }
    size_t max_events() const { return max_events_; }

    // Writes the JSON; throws svp::Error when the file cannot be written.
    void write(const std::string& path) const;

  private:
    struct Event {
        uint64_t start, dur;  // in units of the SystemC time resolution
        uint64_t addr, bytes;  // a counter's value is in `value`
        double value;
        uint64_t flow;         // X: a flow's id (0: none); the out end when flow_out
        int track;
        int name;              // C: the counter's name; `addr` its series (a name id)
        char ph;
        bool flow_out;
    };
    struct Track {
        int pid;
        std::string thread;
    };
    int track(const std::string& process, const std::string& thread);
    int intern(const std::string& name);

    static inline Timeline* instance_ = nullptr;
    size_t max_events_;
    size_t dropped_ = 0;
    size_t flows_ = 0;
    std::vector<Event> events_;
    std::vector<std::string> processes_;  // pid - 1
    std::vector<Track> tracks_;
    std::unordered_map<std::string, int> track_ids_, process_ids_, name_ids_;
    std::vector<std::string> names_;
};

}  // namespace svp
