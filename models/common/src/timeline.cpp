#include "svp/vp/timeline.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include "svp/golden/error.h"

namespace svp {

namespace {

constexpr int kMaxLanes = 32;     // overlapping spans on one track beyond this share the last lane
constexpr int kLaneStride = 64;   // tid = track * kLaneStride + lane + 1

std::string quoted(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            o += '\\';
            o += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else {
            o += c;
        }
    }
    return o + "\"";
}

}  // namespace

int Timeline::intern(const std::string& name) {
    auto [it, added] = name_ids_.emplace(name, int(names_.size()));
    if (added) names_.push_back(name);
    return it->second;
}

int Timeline::track(const std::string& process, const std::string& thread) {
    const std::string key = process + '\x1f' + thread;
    auto it = track_ids_.find(key);
    if (it != track_ids_.end()) return it->second;
    auto [p, added] = process_ids_.emplace(process, int(processes_.size()) + 1);
    if (added) processes_.push_back(process);
    tracks_.push_back({p->second, thread});
    const int id = int(tracks_.size()) - 1;
    track_ids_.emplace(key, id);
    return id;
}

void Timeline::span(const std::string& process, const std::string& thread, const std::string& name,
                    const sc_core::sc_time& start, const sc_core::sc_time& dur, uint64_t addr, uint64_t bytes) {
    if (events_.size() >= max_events_) {
        ++dropped_;
        return;
    }
    events_.push_back({start.value(), dur.value(), addr, bytes, 0.0, 0, track(process, thread), intern(name), 'X', false});
}

void Timeline::counter(const std::string& process, const std::string& name, const std::string& series,
                       const sc_core::sc_time& at, double value) {
    if (events_.size() >= max_events_) {
        ++dropped_;
        return;
    }
    // (a process's counters share one track: they are drawn per process)
    events_.push_back({at.value(), 0, uint64_t(intern(series)), 0, value, 0, track(process, "counters"), intern(name), 'C', false});
}

void Timeline::flow(const std::string& process, const std::string& thread, const std::string& from_name,
                    const sc_core::sc_time& from, const sc_core::sc_time& from_dur, const std::string& to_name,
                    const sc_core::sc_time& to, const sc_core::sc_time& to_dur) {
    if (events_.size() + 2 > max_events_) {
        dropped_ += 2;
        return;
    }
    const uint64_t id = ++flows_;
    const int t = track(process, thread);
    events_.push_back({from.value(), from_dur.value(), 0, 0, 0.0, id, t, intern(from_name), 'X', true});
    events_.push_back({to.value(), to_dur.value(), 0, 0, 0.0, id, t, intern(to_name), 'X', false});
}

void Timeline::instant(const std::string& process, const std::string& thread, const std::string& name,
                       const sc_core::sc_time& at) {
    // not capped: instants mark frames, a few per frame
    events_.push_back({at.value(), 0, 0, 0, 0.0, 0, track(process, thread), intern(name), 'i', false});
}

void Timeline::write(const std::string& path) const {
    const double us = sc_core::sc_get_time_resolution().to_seconds() * 1e6;

    // Spread overlapping spans of each track over lanes (interval partitioning
    // in start order), so each lane is a properly nested sequence.
    std::vector<int> lane(events_.size(), 0), lanes(tracks_.size(), 1);
    {
        std::vector<std::vector<size_t>> by_track(tracks_.size());
        for (size_t i = 0; i < events_.size(); ++i)
            if (events_[i].ph == 'X') by_track[events_[i].track].push_back(i);
        for (size_t t = 0; t < by_track.size(); ++t) {
            auto& ix = by_track[t];
            std::stable_sort(ix.begin(), ix.end(), [&](size_t a, size_t b) {
                const Event &x = events_[a], &y = events_[b];
                return x.start != y.start ? x.start < y.start : x.dur > y.dur;
            });
            std::vector<uint64_t> end;
            for (size_t i : ix) {
                const Event& e = events_[i];
                int l = 0;
                while (l < int(end.size()) && end[l] > e.start) ++l;
                if (l == int(end.size())) {
                    if (l < kMaxLanes) end.push_back(0);
                    else l = kMaxLanes - 1;
                }
                end[l] = std::max(end[l], e.start + e.dur);
                lane[i] = l;
            }
            lanes[t] = std::max<int>(1, int(end.size()));
        }
    }

    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
    if (!f) throw Error(path + ": cannot write the timeline");
    FILE* o = f.get();
    std::fprintf(o, "{\"displayTimeUnit\":\"ns\",\n\"otherData\":{\"generator\":\"stereo-vp\",\"events\":%zu,"
                    "\"max_events\":%zu,\"dropped_events\":%zu,\"truncated\":%s,\"flows\":%zu},\n\"traceEvents\":[\n",
                 events_.size(), max_events_, dropped_, dropped_ ? "true" : "false", flows_);
    bool first = true;
    auto sep = [&] {
        if (!first) std::fputs(",\n", o);
        first = false;
    };
    for (size_t p = 0; p < processes_.size(); ++p) {
        sep();
        std::fprintf(o, "{\"ph\":\"M\",\"name\":\"process_name\",\"pid\":%zu,\"tid\":0,\"args\":{\"name\":%s}}", p + 1,
                     quoted(processes_[p]).c_str());
        sep();
        std::fprintf(o, "{\"ph\":\"M\",\"name\":\"process_sort_index\",\"pid\":%zu,\"tid\":0,\"args\":{\"sort_index\":%zu}}",
                     p + 1, p + 1);
    }
    for (size_t t = 0; t < tracks_.size(); ++t)
        for (int l = 0; l < lanes[t]; ++l) {
            const std::string n = l ? tracks_[t].thread + " #" + std::to_string(l + 1) : tracks_[t].thread;
            const size_t tid = t * kLaneStride + size_t(l) + 1;
            sep();
            std::fprintf(o, "{\"ph\":\"M\",\"name\":\"thread_name\",\"pid\":%d,\"tid\":%zu,\"args\":{\"name\":%s}}",
                         tracks_[t].pid, tid, quoted(n).c_str());
            sep();
            std::fprintf(o, "{\"ph\":\"M\",\"name\":\"thread_sort_index\",\"pid\":%d,\"tid\":%zu,\"args\":{\"sort_index\":%zu}}",
                         tracks_[t].pid, tid, tid);
        }
    std::vector<std::string> qnames;
    qnames.reserve(names_.size());
    for (const std::string& n : names_) qnames.push_back(quoted(n));
    for (size_t i = 0; i < events_.size(); ++i) {
        const Event& e = events_[i];
        const size_t tid = size_t(e.track) * kLaneStride + size_t(lane[i]) + 1;
        sep();
        if (e.ph == 'X') {
            std::fprintf(o, "{\"ph\":\"X\",\"name\":%s,\"pid\":%d,\"tid\":%zu,\"ts\":%.6f,\"dur\":%.6f", qnames[e.name].c_str(),
                         tracks_[e.track].pid, tid, double(e.start) * us, double(e.dur) * us);
            if (e.bytes)
                std::fprintf(o, ",\"args\":{\"addr\":\"0x%08llx\",\"bytes\":%llu}", (unsigned long long)e.addr,
                             (unsigned long long)e.bytes);
            if (e.flow) std::fprintf(o, ",\"bind_id\":%llu,\"%s\":true", (unsigned long long)e.flow, e.flow_out ? "flow_out" : "flow_in");
            std::fputs("}", o);
        } else if (e.ph == 'C') {
            std::fprintf(o, "{\"ph\":\"C\",\"name\":%s,\"pid\":%d,\"tid\":%zu,\"ts\":%.6f,\"args\":{%s:%.9g}}",
                         qnames[e.name].c_str(), tracks_[e.track].pid, tid, double(e.start) * us, qnames[e.addr].c_str(), e.value);
        } else {
            std::fprintf(o, "{\"ph\":\"i\",\"s\":\"t\",\"name\":%s,\"pid\":%d,\"tid\":%zu,\"ts\":%.6f}",
                         qnames[e.name].c_str(), tracks_[e.track].pid, tid, double(e.start) * us);
        }
    }
    std::fputs("\n]}\n", o);
    if (std::ferror(o) || std::fflush(o) != 0) throw Error(path + ": cannot write the timeline");
}

}  // namespace svp
