#include "elab/throughput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace svp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One master's share of a resource: busy seconds and bytes there, and how its
// work scales (per run of a frame-driven block, per second of the VGA's scanout, ...).
struct Share {
    double busy_s = 0, bytes = 0;
    double units = 0;      // runs, frames, seconds: what busy_s and bytes were spent on
    double unit_rate = 0;  // time-driven: units per second whatever the frame rate (0: frame-driven)
    int pipeline = -1;     // frame-driven block: the pipeline whose frames it runs for (-1: every frame)
};

}  // namespace

double Throughput::block_activity(const std::string& name) const {
    for (const auto& [n, a] : activity_)
        if (n == name) return a;
    return 0;
}
double Throughput::interconnect_activity(const std::string& name) const { return block_activity("ic:" + name); }

Throughput throughput(const Soc& soc) {
    Throughput t;
    const int P = std::max(1, soc.platform().topo.pipelines);
    t.pipelines = P;
    t.frames_needed = size_t(3 * P);
    const double sim_s = sc_core::sc_time_stamp().to_seconds();
    const double hz = soc.pl_clock.mhz() * 1e6;

    // --- the measured steady state: each pipeline from its first to its last complete frame ---
    const auto& frames = soc.frames();
    std::vector<std::vector<double>> done(static_cast<size_t>(P));
    for (size_t i = 0; i < frames.size(); ++i)
        if (frames[i].complete) done[i % size_t(P)].push_back(frames[i].done.to_seconds());
    std::vector<double> rate(size_t(P), 0.0);
    bool measured = true;
    for (int p = 0; p < P; ++p) {
        const auto& d = done[size_t(p)];
        t.frames += d.size();
        // the last frame is left out: the firmware's last iteration starts it
        // without waiting for a new camera frame (the pipeline drains), so where
        // the camera sets the pace it completes early (camera.fps = 0.1: 10 s
        // between the first frames, 0.1 s before the last)
        if (d.size() < 3 || d[d.size() - 2] <= d.front()) measured = false;
        else rate[size_t(p)] = double(d.size() - 2) / (d[d.size() - 2] - d.front());
    }

    // --- the masters: frame-driven blocks (per run), the VGA (per refresh) ---
    std::map<std::string, int> pipeline_of;
    for (const IpInstance& ip : soc.instances()) pipeline_of[ip.name] = ip.pipeline;
    // the HLS blocks of every kind, by instance name
    std::map<std::string, const Soc::HlsBlock*> blocks;
    for (const Soc::HlsBlock& b : soc.hls_blocks) blocks[b.hls->basename()] = &b;
    // the VGA reads from its first scanout on (the first frame), whatever the frame rate
    const double vga_span = soc.vga && !soc.vga->scanouts().empty() ? sim_s - soc.vga->scanouts().front().time.to_seconds() : 0;

    // frame-driven work per design frame: a block of one pipeline runs for 1 frame in P
    auto per_frame = [&](const Share& s, double what) { return s.units > 0 ? what / s.units / (s.pipeline >= 0 ? P : 1) : 0; };
    // a resource: its frame-driven busy per frame, its time-driven busy fraction
    struct Load {
        double frame_s = 0, time_frac = 0, frame_bytes = 0, time_bytes_s = 0;
        std::vector<Share> shares;
    };
    auto load_of = [&](std::vector<Share> shares) {
        Load l;
        for (const Share& s : shares) {
            if (s.unit_rate > 0) {
                l.time_frac += s.units > 0 ? s.busy_s / s.units * s.unit_rate : 0;
                l.time_bytes_s += s.units > 0 ? s.bytes / s.units * s.unit_rate : 0;
            } else {
                l.frame_s += per_frame(s, s.busy_s);
                l.frame_bytes += per_frame(s, s.bytes);
            }
        }
        l.shares = std::move(shares);
        return l;
    };
    auto master_share = [&](const std::string& name, double busy_s, double bytes) {
        Share s;
        s.busy_s = busy_s;
        s.bytes = bytes;
        if (name == "vga_scanout") {
            s.units = vga_span;
            s.unit_rate = 1;
        } else if (auto it = blocks.find(name); it != blocks.end()) {
            s.units = double(it->second->hls->runs());
            s.pipeline = pipeline_of.count(name) ? pipeline_of[name] : 0;
        } else {
            s.units = double(std::max<size_t>(1, t.frames));  // anything else: per frame
        }
        return s;
    };

    // the stages, each with its bound; `at` gives its busy fraction at a frame rate
    struct Stage {
        StageBound b;
        Load load;
        double t_run = 0;  // blocks: seconds per run
        int pipeline = -1;
        bool block = false;  // an HLS block: busy for t_run per run
    };
    std::vector<Stage> stages;
    for (const auto& [name, bk] : blocks) {
        const HlsIp* b = bk->hls;
        Stage s;
        s.b.stage = name;
        s.b.kind = bk->ip->registered->title;  // what its kind calls one
        s.block = true;
        s.t_run = b->runs() ? b->busy_cycles() / hz / double(b->runs()) : 0;
        s.pipeline = pipeline_of.count(name) ? pipeline_of[name] : 0;
        s.b.fps = s.t_run > 0 ? P / s.t_run : kInf;
        stages.push_back(s);
    }
    {
        Stage s;
        s.b.stage = "camera";
        s.b.kind = "camera";
        s.b.fps = soc.camera && soc.camera->fps() > 0 ? soc.camera->fps() : kInf;
        stages.push_back(s);
    }
    {
        Stage s;
        s.b.stage = "firmware";
        s.b.kind = "firmware (ARM)";
        const double per = t.frames ? soc.cpu->active_time().to_seconds() / double(t.frames) : 0;
        s.load.frame_s = per;
        s.b.fps = per > 0 ? 1 / per : kInf;
        stages.push_back(s);
    }
    // interconnects: their data path, shared by their masters
    std::map<std::string, std::vector<std::pair<std::string, double>>> port_masters;  // DDR port -> (master, bytes)
    for (const auto& ic : soc.interconnects) {
        std::vector<Share> shares;
        const InterconnectSpec* spec = soc.platform().topo.find(ic->basename());
        for (size_t i = 0; i < ic->masters(); ++i) {
            const PortStats& st = ic->master_stats(int(i));
            const double bytes = double(st.read_bytes + st.write_bytes);
            shares.push_back(master_share(ic->master_name(int(i)), st.busy.to_seconds(), bytes));
            if (spec) port_masters[spec->drives].push_back({ic->master_name(int(i)), bytes});
        }
        Stage s;
        s.b.stage = ic->basename();
        s.b.kind = "interconnect";
        s.load = load_of(shares);
        stages.push_back(s);
    }
    // DDR: the bytes every port moves, split over the masters behind each PS7
    // slave port by their bytes. Bytes, not the bus's booked time: under
    // saturation the booking model books more than the elapsed time (127 % at
    // ddr.mt_s=100), so only bytes against the peak give a bound that holds.
    std::vector<Share> bus;
    for (size_t i = 0; i < soc.ddr->ports.size(); ++i) {
        const std::string& pn = soc.ddr->port_name(i);
        const PortStats& st = soc.ddr->port_stats(i);
        const double busy = st.busy.to_seconds(), bytes = double(st.read_bytes + st.write_bytes);
        if (pn.rfind("S_AXI_", 0) == 0) {
            double total = 0;
            for (const auto& [m, b] : port_masters[pn]) total += b;
            for (const auto& [m, b] : port_masters[pn])
                if (total > 0) bus.push_back(master_share(m, busy * b / total, bytes * b / total));
        } else if (pn == "central") {
            // the camera's captures (UG585: USB through the central interconnect), from t = 0 on
            Share s;
            s.busy_s = busy;
            s.bytes = bytes;
            s.units = sim_s;
            s.unit_rate = 1;
            bus.push_back(s);
        } else {
            bus.push_back(master_share("", busy, bytes));  // L2: the CPU, per frame (its set-up included)
        }
    }
    const DdrTiming& dt = soc.ddr->timing();
    const double ddr_capacity = dt.peak_bytes_per_s() * dt.burst_efficiency;  // no access pattern does better
    {
        Stage s;
        s.b.stage = "ddr";
        s.b.kind = "DDR";
        s.load = load_of(bus);
        const double left = s.load.time_bytes_s < ddr_capacity ? ddr_capacity - s.load.time_bytes_s : ddr_capacity;
        s.b.fps = s.load.frame_bytes > 0 ? left / s.load.frame_bytes : kInf;
        stages.push_back(s);
    }
    for (Stage& s : stages)
        if (s.b.kind == "interconnect")
            // (the time-driven masters keep what they took; a resource they filled
            // - the VGA underflowing - bounds the frames at what they could do alone)
            s.b.fps = s.load.frame_s > 0 ? (s.load.time_frac < 1 ? 1 - s.load.time_frac : 1) / s.load.frame_s : kInf;

    // --- the bound and the figure ---
    const Stage* tight = nullptr;
    for (const Stage& s : stages)
        if (!tight || s.b.fps < tight->b.fps) tight = &s;
    t.bound_fps = tight && std::isfinite(tight->b.fps) ? tight->b.fps : 0;
    t.limited_by = tight ? tight->b.stage : "";
    t.measured = measured && t.frames >= t.frames_needed;
    char line[256];
    if (t.measured) {
        for (double r : rate) t.fps += r;
        if (P == 1)
            std::snprintf(line, sizeof line, "steady state: %zu frames, the %zu frame period%s from the first to the last but one",
                          t.frames, t.frames - 2, t.frames == 3 ? "" : "s");
        else
            std::snprintf(line, sizeof line,
                          "steady state: %d pipelines, each from its first to its last frame but one (%zu frames)", P, t.frames);
    } else {
        t.fps = t.bound_fps;
        for (int p = 0; p < P; ++p) rate[size_t(p)] = t.fps / P;
        std::snprintf(line, sizeof line,
                      "bound: %zu complete frame%s too short to measure (%zu needed, 3 per pipeline); "
                      "the rate every stage allows, set by %s",
                      t.frames, t.frames == 1 ? " is" : "s are", t.frames_needed, t.limited_by.c_str());
    }
    t.basis = line;

    // --- every stage's busy fraction at the design's rate (the power model's activities) ---
    auto frame_rate_of = [&](const Share& s) { return s.pipeline >= 0 ? rate[size_t(s.pipeline)] * P : t.fps; };
    // the time-driven part as load_of summed it, the frame-driven part at each master's rate
    auto busy_at = [&](const Load& l, double& bytes_s) {
        double a = l.time_frac;
        bytes_s = l.time_bytes_s;
        for (const Share& s : l.shares)
            if (s.unit_rate <= 0) {
                a += per_frame(s, s.busy_s) * frame_rate_of(s);
                bytes_s += per_frame(s, s.bytes) * frame_rate_of(s);
            }
        return a;
    };
    for (Stage& s : stages) {
        double a = 0, bytes_s = 0;
        if (s.block) a = s.t_run * rate[size_t(s.pipeline)];
        else if (s.b.kind == "camera") a = std::isfinite(s.b.fps) && s.b.fps > 0 ? t.fps / s.b.fps : 0;
        else if (s.b.kind == "firmware (ARM)") a = s.load.frame_s * t.fps;
        else a = busy_at(s.load, bytes_s);
        if (s.b.kind == "DDR") {
            a = ddr_capacity > 0 ? bytes_s / ddr_capacity : 0;  // of the peak x burst efficiency
            t.ddr_bytes_per_s = bytes_s;
        }
        s.b.busy_pct = 100 * a;
        if (s.b.kind == "firmware (ARM)") t.cpu_active = std::min(1.0, a);
        if (s.b.kind == "interconnect") t.activity_.push_back({"ic:" + s.b.stage, std::min(1.0, a)});
        else if (s.block) t.activity_.push_back({s.b.stage, std::min(1.0, a)});
    }
    std::stable_sort(stages.begin(), stages.end(), [](const Stage& a, const Stage& b) { return a.b.fps < b.b.fps; });
    for (const Stage& s : stages) t.stages.push_back(s.b);
    return t;
}

}  // namespace svp
