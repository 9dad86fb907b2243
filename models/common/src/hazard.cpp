#include "svp/vp/hazard.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <set>

namespace svp {

using sc_core::sc_time;

namespace {

template <typename Map>
typename Map::iterator first_overlap(Map& m, uint64_t b) {
    auto it = m.upper_bound(b);
    if (it != m.begin() && std::prev(it)->second.end > b) --it;
    return it;
}

std::string ms(const sc_time& t) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", t.to_seconds() * 1e3);
    return b;
}

std::string span_text(int64_t a, int64_t b) { return a == b ? std::to_string(a) : std::to_string(a) + "-" + std::to_string(b); }

}  // namespace

void HazardTracker::name_buffer(const std::string& name, uint64_t base, uint64_t size, uint64_t row_bytes) {
    buffers_.push_back({name, base, size, row_bytes});
}

int HazardTracker::id(const char* who) {
    const std::string_view v(who ? who : "?");
    auto it = ids_.find(v);
    if (it != ids_.end()) return it->second;
    masters_.push_back({});
    masters_.back().name = std::string(v);
    const int i = int(masters_.size()) - 1;
    ids_.emplace(std::string_view(masters_.back().name), i);
    return i;
}

void HazardTracker::run_begin(const char* who) {
    const int i = id(who);
    Master& m = masters_[size_t(i)];
    if (m.running) return;
    m.running = true;
    m.start_seq = seq_;
    m.reads.clear();
    running_.push_back(i);
}

void HazardTracker::run_end(const char* who) {
    const int i = id(who);
    Master& m = masters_[size_t(i)];
    if (!m.running) return;
    m.running = false;
    ++m.runs;
    m.reads.clear();
    running_.erase(std::find(running_.begin(), running_.end(), i));
}

int HazardTracker::buffer_of(uint64_t a) const {
    for (size_t i = 0; i < buffers_.size(); ++i)
        if (a >= buffers_[i].base && a - buffers_[i].base < buffers_[i].size) return int(i);
    return -1;
}

void HazardTracker::found(int reader, int writer, bool rbw, uint64_t b, uint64_t e, const sc_time& rt, const sc_time& wt) {
    const Master& r = masters_[size_t(reader)];
    const int buf = buffer_of(b);
    if (buf >= 0) e = std::min(e, buffers_[size_t(buf)].base + buffers_[size_t(buf)].size);
    const auto key = std::make_tuple(reader, r.runs, writer, rbw, buf);
    auto it = last_.find(key);
    if (it != last_.end()) {
        Hazard& h = hazards_[it->second];
        if (b <= h.end && e >= h.begin) {
            h.begin = std::min(h.begin, b);
            h.end = std::max(h.end, e);
            h.read_first = std::min(h.read_first, rt);
            h.read_last = std::max(h.read_last, rt);
            h.write_first = std::min(h.write_first, wt);
            h.write_last = std::max(h.write_last, wt);
            ++h.events;
            return;
        }
    }
    if (hazards_.size() >= kMaxHazards) {
        ++dropped_;
        return;
    }
    Hazard h;
    h.reader = r.name;
    h.writer = masters_[size_t(writer)].name;
    h.run = r.runs;
    h.read_before_write = rbw;
    h.buffer = buf;
    h.begin = b;
    h.end = e;
    h.read_first = h.read_last = rt;
    h.write_first = h.write_last = wt;
    h.events = 1;
    last_[key] = hazards_.size();
    hazards_.push_back(std::move(h));
}

void HazardTracker::access(const char* who, bool read, uint64_t b, uint64_t len, const sc_time& t) {
    if (len == 0) return;
    const uint64_t e = b + len;
    const int w = id(who);
    if (read) {
        Master& m = masters_[size_t(w)];
        if (!m.running) return;
        // bytes another master wrote since this run's ap_start: the read returns them
        for (auto it = first_overlap(writes_, b); it != writes_.end() && it->first < e; ++it)
            if (it->second.who != w && it->second.seq > m.start_seq)
                found(w, it->second.who, false, std::max(b, it->first), std::min(e, it->second.end), t, it->second.time);
        // keep the first read of every byte: fill the gaps of [b, e)
        uint64_t p = b;
        auto it = first_overlap(m.reads, b);
        while (p < e) {
            if (it != m.reads.end() && it->first <= p) {
                p = std::max(p, it->second.end);
                ++it;
                continue;
            }
            const uint64_t stop = it == m.reads.end() ? e : std::min(e, it->first);
            it = m.reads.emplace_hint(it, p, Span{stop, t, w, 0});
            p = stop;
            ++it;
        }
        return;
    }
    ++seq_;
    // bytes a running block read earlier in its run: it computed from what was there before
    for (int r : running_) {
        if (r == w) continue;
        auto& reads = masters_[size_t(r)].reads;
        for (auto it = first_overlap(reads, b); it != reads.end() && it->first < e; ++it)
            found(r, w, true, std::max(b, it->first), std::min(e, it->second.end), it->second.time, t);
    }
    // the last write of every byte
    auto it = first_overlap(writes_, b);
    while (it != writes_.end() && it->first < e) {
        const uint64_t ob = it->first;
        const Span o = it->second;
        it = writes_.erase(it);
        if (ob < b) writes_.emplace(ob, Span{b, o.time, o.who, o.seq});
        if (o.end > e) it = writes_.emplace(e, Span{o.end, o.time, o.who, o.seq}).first;
    }
    writes_.emplace(b, Span{e, t, w, seq_});
}

std::pair<int64_t, int64_t> HazardTracker::rows(const Hazard& h) const {
    if (h.buffer < 0) return {-1, -1};
    const NamedBuffer& nb = buffers_[size_t(h.buffer)];
    if (nb.row_bytes == 0) return {-1, -1};
    return {int64_t((h.begin - nb.base) / nb.row_bytes), int64_t((h.end - 1 - nb.base) / nb.row_bytes)};
}

std::map<std::string, std::string> HazardTracker::summaries() const {
    struct Group {
        int64_t row_lo = INT64_MAX, row_hi = -1;
        uint64_t lo = UINT64_MAX, hi = 0;
        sc_time rf = sc_core::sc_max_time(), rl, wf = sc_core::sc_max_time(), wl;
        std::set<uint64_t> frames;
    };
    struct Reader {
        size_t count = 0;
        std::set<uint64_t> frames;
        std::map<std::tuple<bool, std::string, std::string>, Group> groups;  // (kind, buffer, writer)
    };
    std::map<std::string, Reader> by;
    for (const Hazard& h : hazards_) {
        Reader& r = by[h.reader];
        ++r.count;
        const uint64_t f = frame(h);
        r.frames.insert(f);
        Group& g = r.groups[{!h.read_before_write, buffer_name(h), h.writer}];
        const auto [a, b] = rows(h);
        g.row_lo = std::min(g.row_lo, a);
        g.row_hi = std::max(g.row_hi, b);
        g.lo = std::min(g.lo, h.begin);
        g.hi = std::max(g.hi, h.end);
        g.rf = std::min(g.rf, h.read_first);
        g.rl = std::max(g.rl, h.read_last);
        g.wf = std::min(g.wf, h.write_first);
        g.wl = std::max(g.wl, h.write_last);
        g.frames.insert(f);
    }
    std::map<std::string, std::string> out;
    for (const auto& [name, r] : by) {
        std::string s = name + ": " + std::to_string(r.count) + " read-after-write hazard" + (r.count == 1 ? "" : "s") +
                        " in " + std::to_string(r.frames.size()) + " frame" + (r.frames.size() == 1 ? "" : "s") + " (" +
                        span_text(int64_t(*r.frames.begin()), int64_t(*r.frames.rbegin())) + ")";
        const char* sep = ": ";
        for (const auto& [key, g] : r.groups) {
            const auto& [wbr, buffer, writer] = key;
            char range[64];
            if (g.row_hi >= 0) std::snprintf(range, sizeof range, "rows %s", span_text(g.row_lo, g.row_hi).c_str());
            else std::snprintf(range, sizeof range, "bytes 0x%08llx-0x%08llx", (unsigned long long)g.lo, (unsigned long long)g.hi);
            s += sep;
            sep = "; ";
            s += buffer + " " + range + (wbr ? " written by " + writer + " after ap_start, then read" : " read before " + writer + " wrote them") +
                 " (read " + ms(g.rf) + "-" + ms(g.rl) + " ms, written " + ms(g.wf) + "-" + ms(g.wl) + " ms, " +
                 std::to_string(g.frames.size()) + " frame" + (g.frames.size() == 1 ? "" : "s") + ")";
        }
        if (dropped_) s += "; " + std::to_string(dropped_) + " more hazards not kept (all readers)";
        out[name] = s;
    }
    return out;
}

}  // namespace svp
