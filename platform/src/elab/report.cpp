#include "elab/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include "elab/power.h"
#include "svp/vp/axi.h"
#include "elab/throughput.h"

namespace svp {

using nlohmann::json;

static double mb_s(uint64_t bytes, double seconds) { return seconds > 0 ? bytes / seconds / 1e6 : 0; }

json make_report(const Soc& soc, const Resources& res, const RunStats& stats) {
    const double sim_s = sc_core::sc_time_stamp().to_seconds();
    json r;
    const auto& frames = soc.frames();
    // the design's rate: steady state, or the bound of every stage (elab/throughput.h)
    const Throughput tp = throughput(soc);
    const double fps = tp.fps;
    const double period_ms = fps > 0 ? 1e3 / fps : 0;
    r["fps"] = fps;
    r["fps_measured"] = tp.measured;
    r["frame_period_ms"] = period_ms;
    {
        auto num_or_null = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
        json st = json::array();
        for (const StageBound& b : tp.stages)
            st.push_back({{"stage", b.stage}, {"kind", b.kind}, {"bound_fps", num_or_null(b.fps)}, {"busy_pct", b.busy_pct}});
        r["throughput"] = {{"fps", fps},
                           {"measured", tp.measured},
                           {"basis", tp.basis},
                           {"bound_fps", tp.bound_fps},
                           {"limited_by", tp.limited_by},
                           {"pipelines", tp.pipelines},
                           {"frames_needed", tp.frames_needed},
                           {"stages", st}};
    }
    r["frames"] = frames.size();
    // which camera frame (1-based capture sequence) each disparity frame shows
    json detail = json::array();
    for (size_t i = 0; i < frames.size(); ++i)
        detail.push_back({{"index", i}, {"camera_seq", frames[i].tag.seq}, {"done_ms", frames[i].done.to_seconds() * 1e3}});
    r["frame_detail"] = detail;

    // latency: capture complete in DDR -> first scanout of the frame
    std::vector<double> lat;
    for (const ScanoutEvent& e : soc.vga->scanouts())
        if (e.tag.seq >= 1) lat.push_back((e.time - e.tag.captured).to_seconds() * 1e3);
    json l;
    if (!lat.empty()) {
        l["min"] = *std::min_element(lat.begin(), lat.end());
        l["max"] = *std::max_element(lat.begin(), lat.end());
        l["mean"] = std::accumulate(lat.begin(), lat.end(), 0.0) / lat.size();
    } else {
        l["min"] = l["mean"] = l["max"] = nullptr;
    }
    l["samples"] = lat.size();
    r["latency_ms"] = l;

    const double cycles_total = sim_s * soc.pl_clock.mhz() * 1e6;
    json blocks = json::array();
    // every HLS block of any kind, in placement order (the pipeline's: remaps, SGM blocks, filters)
    for (const Soc::HlsBlock& hb : soc.hls_blocks) {
        const HlsIp& b = *hb.hls;
        const uint64_t rows = b.rows_processed();
        const double px = double(rows) * soc.sgm_config().width;
        json j{{"name", b.name()},
               {"busy_pct", cycles_total > 0 ? 100.0 * b.busy_cycles() / cycles_total : 0},
               {"cycles", b.busy_cycles()},
               {"rows", rows},
               {"runs", b.runs()},
               {"cycles_per_pixel", px > 0 ? b.busy_cycles() / px : 0}};
        for (const HlsIp::Counter& c : b.counters()) j[c.key] = c.value;
        blocks.push_back(j);
    }
    r["blocks"] = blocks;

    // read-after-write hazards between the masters, per reader's frame (svp/vp/hazard.h)
    json hz = json::array();
    const HazardTracker& ht = soc.hazards;
    for (const Hazard& h : ht.hazards()) {
        const auto [first, last] = ht.rows(h);
        json e{{"reader", h.reader},
               {"writer", h.writer},
               {"frame", ht.frame(h)},
               {"reader_run", h.run},
               {"order", h.read_before_write ? "read_before_write" : "write_before_read"},
               {"buffer", ht.buffer_name(h)},
               {"address", {addr_hex(h.begin), addr_hex(h.end)}},
               {"bytes", h.end - h.begin},
               {"read_ms", {h.read_first.to_seconds() * 1e3, h.read_last.to_seconds() * 1e3}},
               {"write_ms", {h.write_first.to_seconds() * 1e3, h.write_last.to_seconds() * 1e3}}};
        if (first >= 0) e["rows"] = {first, last};
        else e["rows"] = nullptr;
        hz.push_back(e);
    }
    r["hazards"] = hz;
    r["hazards_dropped"] = ht.dropped();

    json ports = json::array();
    auto port = [&](const std::string& n, const PortStats& s, double capacity_bytes_s) {
        const uint64_t bytes = s.read_bytes + s.write_bytes;
        ports.push_back({{"name", n},
                         {"read_bytes", s.read_bytes},
                         {"write_bytes", s.write_bytes},
                         {"transactions", s.transactions},
                         {"mb_s", mb_s(bytes, sim_s)},
                         {"utilisation_pct", sim_s > 0 ? 100.0 * s.busy.to_seconds() / sim_s : 0},
                         {"capacity_mb_s", capacity_bytes_s / 1e6}});
    };
    for (const auto& ic : soc.interconnects) {
        const double cap = ic->data_bytes() * soc.pl_clock.mhz() * 1e6;
        for (size_t i = 0; i < ic->masters(); ++i)
            port(std::string(ic->basename()) + "/" + ic->master_name(int(i)), ic->master_stats(int(i)), cap);
    }
    const DdrTiming& dt = soc.ddr->timing();
    // per PS7 slave port, and "PS" for the masters inside the PS (CPU, camera)
    PortStats ps_masters;
    for (size_t i = 0; i < soc.ddr->ports.size(); ++i) {
        const PortStats& st = soc.ddr->port_stats(i);
        if (soc.ddr->port_name(i).rfind("S_AXI_", 0) == 0) {
            port("ddr/" + soc.ddr->port_name(i), st, dt.peak_bytes_per_s());
        } else {
            ps_masters.read_bytes += st.read_bytes;
            ps_masters.write_bytes += st.write_bytes;
            ps_masters.transactions += st.transactions;
            ps_masters.busy += st.busy;
        }
    }
    port("ddr/PS", ps_masters, dt.peak_bytes_per_s());
    r["ports"] = ports;
    // the DDR controller's four AXI ports (UG585 ch. 10)
    json ddrc = json::array();
    static const char* kDdrcNames[4] = {"port0 (L2: CPUs, ACP)", "port1 (S_AXI_HP0/HP1)", "port2 (S_AXI_HP2/HP3)",
                                        "port3 (central interconnect)"};
    for (int p = 0; p < 4; ++p) {
        uint64_t rd = 0, wr = 0;
        std::vector<std::string> via;
        for (size_t i = 0; i < soc.ddr->ports.size(); ++i)
            if (soc.ddr->ddrc_port(i) == p) {
                rd += soc.ddr->port_stats(i).read_bytes;
                wr += soc.ddr->port_stats(i).write_bytes;
                via.push_back(soc.ddr->port_name(i));
            }
        const double cap = 8.0 * dt.port_mhz * 1e6;
        ddrc.push_back({{"name", kDdrcNames[p]}, {"interfaces", via}, {"read_bytes", rd}, {"write_bytes", wr},
                        {"mb_s", mb_s(rd + wr, sim_s)}, {"capacity_mb_s", cap / 1e6}, {"shared", soc.ddr->ddrc_port_shared(p)},
                        {"utilisation_pct", sim_s > 0 ? 100.0 * soc.ddr->ddrc_port_busy(p).to_seconds() / sim_s : 0}});
    }
    r["ddrc_ports"] = ddrc;
    uint64_t ddr_bytes = 0;
    for (size_t i = 0; i < soc.ddr->ports.size(); ++i)
        ddr_bytes += soc.ddr->port_stats(i).read_bytes + soc.ddr->port_stats(i).write_bytes;
    r["ddr"] = {{"bytes", ddr_bytes},
                {"mb_s", mb_s(ddr_bytes, sim_s)},
                {"peak_mb_s", dt.peak_bytes_per_s() / 1e6},
                {"utilisation_pct", sim_s > 0 ? 100.0 * soc.ddr->bus_busy().to_seconds() / sim_s : 0}};
    r["vga"] = {{"frames_shown", soc.vga->frames_shown()}, {"underflows", soc.vga->underflows()}};
    r["camera"] = {{"frames", soc.camera->frames()}, {"dropped", soc.camera->dropped()}, {"fps", soc.camera->fps()}};

    json mods = json::array();
    for (const auto& m : res.modules) {
        json mems = json::array();
        for (const auto& mem : m.memories)
            mems.push_back({{"name", mem.name}, {"depth", mem.depth}, {"width", mem.width}, {"banks", mem.banks},
                            {"bram18", bram18_for(mem)}, {"note", mem.note}});
        mods.push_back({{"name", m.name}, {"bram18", m.bram18}, {"lut", m.lut}, {"ff", m.ff}, {"dsp", m.dsp}, {"memories", mems}});
    }
    r["resources"] = {{"device", res.device.name}, {"bram18k", res.bram18}, {"bram36", res.bram36},
                      {"bram_pct", res.bram_pct}, {"bram36_capacity", res.device.bram36},
                      {"lut", res.lut}, {"ff", res.ff}, {"dsp", res.dsp},
                      {"lut_pct", 100.0 * res.lut / res.device.lut}, {"ff_pct", 100.0 * res.ff / res.device.ff},
                      {"dsp_pct", 100.0 * res.dsp / res.device.dsp},
                      {"feasible", res.feasible}, {"reason", res.reason}, {"modules", mods}};
    r["power_w"] = power_report(soc, res, tp);
    r["sim"] = {{"simulated_s", sim_s}, {"wall_s", stats.wall_s},
                {"frames_per_wall_s", stats.wall_s > 0 ? frames.size() / stats.wall_s : 0}};
    json cfg;
    for (const auto& [k, v] : soc.config().values()) cfg[k] = v;
    r["config"] = cfg;
    r["config_source"] = soc.config().source();
    r["defaults_used"] = soc.config().defaulted();  // the keys the platform file did not set
    return r;
}

// "limited by SGM_GreyCost_3 (SGM block, 100 % busy); remap IP 26 %, ..." - the
// tightest stage, then the busiest of every other kind (issue 21; issue 24's bottleneck)
std::string limited_by_line(const json& r) {
    if (!r.contains("throughput") || !r["throughput"].is_object() || !r["throughput"].contains("stages")) return "";
    const json& st = r["throughput"]["stages"];
    if (!st.is_array() || st.empty()) return "";
    auto pct = [](const json& j) { return j.contains("busy_pct") && j["busy_pct"].is_number() ? j["busy_pct"].get<double>() : 0.0; };
    char b[256];
    const json& top = st[0];
    std::snprintf(b, sizeof b, "  limited by     %s (%s, %.0f %% busy)", top.value("stage", "?").c_str(), top.value("kind", "?").c_str(), pct(top));
    std::string s = b;
    std::vector<std::string> seen{top.value("kind", "")};
    for (const json& e : st) {
        const std::string kind = e.value("kind", "");
        if (std::find(seen.begin(), seen.end(), kind) != seen.end()) continue;
        seen.push_back(kind);
        if (kind == "camera" && e["bound_fps"].is_number())
            std::snprintf(b, sizeof b, "; camera %.0f fps, %.0f %% of its frames used", e["bound_fps"].get<double>(), pct(e));
        else
            std::snprintf(b, sizeof b, kind == "DDR" ? "; %s %.0f %% of its bandwidth" : "; %s %.0f %%", e.value("stage", "?").c_str(), pct(e));
        s += b;
    }
    return s + "\n";
}

std::string summary_table(const json& r) {
    std::string s;
    char b[256];
    auto num = [](const json& j) { return j.is_number() ? j.get<double>() : 0.0; };
    std::snprintf(b, sizeof b, "stereo-vp run: %s, %s, %s blocks, D=%s, %s MHz\n", r["config"]["platform.name"].get<std::string>().c_str(),
                  r["resources"]["device"].get<std::string>().c_str(), r["config"]["sgm.blocks"].get<std::string>().c_str(),
                  r["config"]["sgm.disparities"].get<std::string>().c_str(), r["config"]["pl.clock_mhz"].get<std::string>().c_str());
    s += b;
    // the arithmetic knobs, when they are not the SPEC's
    const json& c = r["config"];
    const std::string bits = c.value("sgm.cost_bits", "8"), paths = c.value("sgm.paths", "l+tl+t+tr");
    if (bits != "8" || paths != "l+tl+t+tr") {
        s.pop_back();
        s += ", " + bits + "-bit costs, paths " + paths + "\n";
    }
    const json& tp = r.contains("throughput") && r["throughput"].is_object() ? r["throughput"] : json::object();
    if (tp.value("measured", true))
        std::snprintf(b, sizeof b, "  fps            %8.2f   (frame period %.2f ms, steady state of %d frames)\n", num(r["fps"]),
                      num(r["frame_period_ms"]), int(r["frames"].get<int>()));
    else
        std::snprintf(b, sizeof b, "  fps            %8.2f   at most: %d frame%s too short to measure (%d needed); every stage's bound\n",
                      num(r["fps"]), int(r["frames"].get<int>()), r["frames"].get<int>() == 1 ? " is" : "s are",
                      int(num(tp["frames_needed"])));
    s += b;
    s += limited_by_line(r);
    std::snprintf(b, sizeof b, "  latency ms     %8.2f min  %.2f mean  %.2f max  (capture in DDR -> scanout)\n",
                  num(r["latency_ms"]["min"]), num(r["latency_ms"]["mean"]), num(r["latency_ms"]["max"]));
    s += b;
    std::snprintf(b, sizeof b, "  BRAM           %8.1f BRAM36 of %.0f (%.1f %%), %d BRAM18%s\n", num(r["resources"]["bram36"]),
                  num(r["resources"]["bram36_capacity"]), num(r["resources"]["bram_pct"]), int(r["resources"]["bram18k"].get<int>()),
                  r["resources"]["feasible"].get<bool>() ? "" : "  DOES NOT FIT");
    s += b;
    std::snprintf(b, sizeof b, "  LUT/FF/DSP     %8.0f / %.0f / %.0f\n", num(r["resources"]["lut"]), num(r["resources"]["ff"]),
                  num(r["resources"]["dsp"]));
    s += b;
    std::snprintf(b, sizeof b, "  power W        %8.2f PL  %.2f PS+camera  %.2f total\n", num(r["power_w"]["pl"]),
                  num(r["power_w"]["ps"]), num(r["power_w"]["total"]));
    s += b;
    if (r.contains("quality") && r["quality"].is_object()) {
        const json& q = r["quality"];
        std::snprintf(b, sizeof b, "  quality        %8.3f RMSE  %.2f %% bad-1  %.2f %% bad-5  %.2f %% invalid  (%s, %zu pair(s), x >= D, valid only)\n",
                      num(q["rmse"]), num(q["bad1"]), num(q["bad5"]), num(q["invalid_pct"]), q["set"].get<std::string>().c_str(),
                      q["pairs"].size());
        s += b;
    }
    // the name columns as wide as the longest name (soc.median_filter_0 is 19), at least the usual 18 / 28
    auto widest = [&](const char* list, size_t least) {
        size_t w = least;
        for (const auto& e : r[list]) w = std::max(w, e["name"].get<std::string>().size());
        return w;
    };
    const size_t wb = widest("blocks", 18), wp = widest("ports", 28);
    s += "  block" + std::string(wb - 18, ' ') + "              busy %     cycles/px    rows     runs\n";
    for (const auto& blk : r["blocks"]) {
        std::snprintf(b, sizeof b, "  %-*s %6.1f %12.1f %8llu %8llu\n", int(wb), blk["name"].get<std::string>().c_str(), num(blk["busy_pct"]),
                      num(blk["cycles_per_pixel"]), (unsigned long long)blk["rows"].get<uint64_t>(),
                      (unsigned long long)blk["runs"].get<uint64_t>());
        s += b;
    }
    s += "  port" + std::string(wp - 28, ' ') + "                            MB/s     util %\n";
    for (const auto& p : r["ports"]) {
        std::snprintf(b, sizeof b, "  %-*s %8.2f %8.2f\n", int(wp), p["name"].get<std::string>().c_str(), num(p["mb_s"]), num(p["utilisation_pct"]));
        s += b;
    }
    std::snprintf(b, sizeof b, "  DDR            %8.1f MB/s of %.0f peak (%.2f %% busy)\n", num(r["ddr"]["mb_s"]), num(r["ddr"]["peak_mb_s"]),
                  num(r["ddr"]["utilisation_pct"]));
    s += b;
    std::snprintf(b, sizeof b, "  VGA            %8llu frames shown, %llu underflows\n",
                  (unsigned long long)r["vga"]["frames_shown"].get<uint64_t>(), (unsigned long long)r["vga"]["underflows"].get<uint64_t>());
    s += b;
    std::snprintf(b, sizeof b, "  simulation     %8.3f s simulated in %.2f s wall\n", num(r["sim"]["simulated_s"]), num(r["sim"]["wall_s"]));
    s += b;
    return s;
}

}  // namespace svp
