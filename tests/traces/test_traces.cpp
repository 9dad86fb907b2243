// stereo-vp run --vcd / --timeline on a small platform: the VCD parses and
// shows every SGM block finishing each frame; the timeline is trace-event
// JSON with the block, SmartConnect and DDR tracks and the frame marks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>
#include <nlohmann/json.hpp>
#include "apps/run.h"
#include "svp/golden/error.h"

namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 2;
const std::vector<std::string> kSets = {"image.width=320", "image.height=240"};

fs::path fresh_dir(const std::string& tag) {
    const fs::path d = fs::temp_directory_path() / ("svp_traces_" + tag + "_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

struct Vcd {
    std::string timescale;
    std::map<std::string, std::string> id_of;  // full name -> id
    std::map<std::string, int> rises;          // id -> 0->1 transitions after time 0
    std::map<std::string, int> changes;        // id -> value changes
    std::map<std::string, std::vector<std::pair<long long, char>>> edges;  // id -> (time, new scalar value)
    std::map<std::string, long long> last_vector;                         // id -> last vector value
    std::map<std::string, std::vector<std::pair<long long, long long>>> series;  // id -> (time, vector value)
    std::map<std::string, int> width;                                     // id -> bits
    size_t stamps = 0;
    long long end = 0;  // the last time stamp
};

// A small VCD reader: scopes, scalar vars, value changes; times must increase.
Vcd parse_vcd(const fs::path& p) {
    std::ifstream in(p);
    EXPECT_TRUE(in.good()) << p;
    Vcd v;
    std::vector<std::string> scope;
    std::string tok;
    bool defs = true;
    long long last = -1;
    std::map<std::string, char> value;
    while (defs && in >> tok) {
        if (tok == "$timescale") {
            std::string t;
            while (in >> t && t != "$end") v.timescale += t;
        } else if (tok == "$scope") {
            std::string kind, name, end;
            in >> kind >> name >> end;
            if (!(scope.empty() && name == "SystemC")) scope.push_back(name);  // SystemC's top scope
            else scope.push_back("");
        } else if (tok == "$upscope") {
            in >> tok;
            if (!scope.empty()) scope.pop_back();
        } else if (tok == "$var") {
            std::string type, width, id, name, t;
            in >> type >> width >> id >> name;
            while (in >> t && t != "$end") {}  // optional [bits]
            std::string full;
            for (const std::string& s : scope)
                if (!s.empty()) full += s + ".";
            v.id_of[full + name] = id;
            v.width[id] = std::stoi(width);
        } else if (tok == "$enddefinitions") {
            in >> tok;
            defs = false;
        }
    }
    EXPECT_FALSE(defs) << "no $enddefinitions";
    while (in >> tok) {
        if (tok[0] == '#') {
            const long long t = std::stoll(tok.substr(1));
            EXPECT_GT(t, last) << "time stamps must increase";
            last = t;
            v.end = t;
            ++v.stamps;
        } else if (tok[0] == '$') {
            continue;  // $dumpvars / $end / $comment
        } else if (tok[0] == '0' || tok[0] == '1' || tok[0] == 'x' || tok[0] == 'z') {
            const std::string id = tok.substr(1);
            const char old = value.count(id) ? value[id] : 'x';
            if (old == '0' && tok[0] == '1') ++v.rises[id];
            if (old != tok[0]) {
                ++v.changes[id];
                v.edges[id].push_back({last, tok[0]});
            }
            value[id] = tok[0];
        } else if (tok[0] == 'b') {
            std::string id;
            in >> id;  // vector value, then its id
            long long x = 0;
            for (char c : tok.substr(1)) x = x * 2 + (c == '1');
            if (!v.last_vector.count(id) || v.last_vector[id] != x) ++v.changes[id];
            v.last_vector[id] = x;
            v.series[id].push_back({last, x});
        } else if (tok[0] == 'r') {
            in >> tok;
        }
    }
    return v;
}

TEST(Traces, VcdAndTimelineOfATwoFrameRun) {
    const fs::path dir = fresh_dir("run");
    svp::RunRequest req;
    req.sets = kSets;
    req.frames = kFrames;
    req.vcd = (dir / "waves.vcd").string();
    req.timeline = (dir / "timeline.json").string();
    req.quiet = true;
    req.write_images = false;
    const nlohmann::json report = svp::run_platform(req);
    const int blocks = int(svp::load_platform("", kSets).integer("sgm.blocks"));
    ASSERT_GT(blocks, 0);

    // nothing but the two outputs (no hidden partial files)
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) files.insert(e.path().filename().string());
    EXPECT_EQ(files, (std::set<std::string>{"timeline.json", "waves.gtkw", "waves.vcd"}));

    // --- VCD ---
    Vcd v = parse_vcd(dir / "waves.vcd");
    EXPECT_FALSE(v.timescale.empty()) << "$timescale";
    EXPECT_GT(v.stamps, 10u);
    for (int k = 0; k < blocks; ++k) {
        const std::string n = "soc.SGM_GreyCost_" + std::to_string(k);
        for (const char* sig : {"ap_start", "ap_done", "ap_idle", "ap_ready", "interrupt", "busy"})
            EXPECT_TRUE(v.id_of.count(n + "." + sig)) << n << "." << sig << " missing";
        if (!v.id_of.count(n + ".ap_done")) continue;
        const std::string id = v.id_of.at(n + ".ap_done");
        EXPECT_GE(v.rises.count(id) ? v.rises.at(id) : 0, kFrames) << n << ".ap_done must rise once per frame";
    }
    ASSERT_TRUE(v.id_of.count("soc.vga_scanout.hsync"));
    ASSERT_TRUE(v.id_of.count("soc.vga_scanout.vsync"));
    EXPECT_GT(v.changes.count(v.id_of.at("soc.vga_scanout.hsync")) ? v.changes.at(v.id_of.at("soc.vga_scanout.hsync")) : 0, 100)
        << "hsync toggles each line (vga.trace_lines is on with --vcd)";
    // vsync: a pulse of v_sync = 2 lines (800 pixel clocks each at 25.175 MHz = 31.78 us), SPEC 11
    {
        const auto& e = v.edges[v.id_of.at("soc.vga_scanout.vsync")];
        int pulses = 0;
        for (size_t i = 1; i < e.size(); ++i)
            if (e[i - 1].second == '1' && e[i].second == '0') {
                const double us = double(e[i].first - e[i - 1].first) * 1e-6;  // ps
                EXPECT_NEAR(us, 2 * 800 / 25.175, 0.5) << "vsync pulse " << pulses;
                ++pulses;
            }
        EXPECT_GT(pulses, 5);
    }
    // bus values: the frame counter ends at the frames made, the rows of a block count up, DDR throughput changes
    ASSERT_TRUE(v.id_of.count("soc.frames_done"));
    EXPECT_EQ(v.last_vector[v.id_of.at("soc.frames_done")], kFrames);
    ASSERT_TRUE(v.id_of.count("soc.SGM_GreyCost_0.row"));
    EXPECT_GT(v.changes[v.id_of.at("soc.SGM_GreyCost_0.row")], 50);
    ASSERT_TRUE(v.id_of.count("soc.ddr.mb_s"));
    EXPECT_GT(v.changes[v.id_of.at("soc.ddr.mb_s")], 10);
    EXPECT_FALSE(v.id_of.count("soc.vga_scanout.fetching")) << "an undriven signal is not traced";

    // --- timeline ---
    std::ifstream tin(dir / "timeline.json");
    nlohmann::json t;
    ASSERT_NO_THROW(t = nlohmann::json::parse(tin));
    EXPECT_EQ(t.value("displayTimeUnit", ""), "ns");
    ASSERT_TRUE(t.contains("traceEvents") && t["traceEvents"].is_array());
    std::map<int, std::string> process;
    std::map<std::pair<int, int>, std::string> thread;
    for (const auto& e : t["traceEvents"])
        if (e.at("ph") == "M" && e.at("name") == "process_name") process[e.at("pid")] = e.at("args").at("name");
        else if (e.at("ph") == "M" && e.at("name") == "thread_name")
            thread[{e.at("pid").get<int>(), e.at("tid").get<int>()}] = e.at("args").at("name");
    std::map<std::string, int> spans;  // "process/thread" (lane suffix dropped) -> X events
    int disparity_marks = 0, camera_marks = 0, vga_marks = 0;
    double last_end = 0;
    for (const auto& e : t["traceEvents"]) {
        const std::string ph = e.at("ph");
        if (ph == "M") continue;
        const std::pair<int, int> key{e.at("pid").get<int>(), e.at("tid").get<int>()};
        ASSERT_TRUE(process.count(key.first) && thread.count(key)) << "unlabelled track " << e.dump();
        ASSERT_TRUE(e.at("ts").is_number());
        std::string th = thread[key];
        if (const auto h = th.find(" #"); h != std::string::npos) th.resize(h);
        if (ph == "X") {
            ASSERT_GE(e.at("dur").get<double>(), 0.0);
            ++spans[process[key.first] + "/" + th];
            last_end = std::max(last_end, e.at("ts").get<double>() + e.at("dur").get<double>());
        } else if (ph == "i") {
            EXPECT_EQ(process[key.first], "frames");
            disparity_marks += th == "disparity";
            camera_marks += th == "camera";
            vga_marks += th == "vga";
        }
    }
    for (int k = 0; k < blocks; ++k) {
        const std::string n = "PL/SGM_GreyCost_" + std::to_string(k);
        EXPECT_GE(spans[n], kFrames) << n << " compute spans";
    }
    int smartconnect = 0, ddr = 0;
    for (const auto& [k, n] : spans) {
        smartconnect += k.rfind("smartconnect/", 0) == 0 ? n : 0;
        ddr += k.rfind("ddr/", 0) == 0 ? n : 0;
    }
    EXPECT_GT(smartconnect, 0);
    EXPECT_GT(spans["smartconnect/SGM_GreyCost_0"], 0);
    EXPECT_GT(spans["ddr/S_AXI_HP0"], 0);
    EXPECT_GT(ddr, 0);
    EXPECT_GE(disparity_marks, kFrames);
    EXPECT_GE(camera_marks, kFrames);
    EXPECT_GE(vga_marks, 1);
    EXPECT_GT(last_end, 0.0);
    ASSERT_TRUE(t.contains("otherData"));
    EXPECT_EQ(t["otherData"].value("max_events", 0), 200000);
    (void)report;
    fs::remove_all(dir);
}

// Integral over [0, end] of a step function given as (time, value) points.
double integral(std::vector<std::pair<double, double>> v, double end) {
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    double sum = 0;
    for (size_t i = 0; i < v.size(); ++i) sum += v[i].second * ((i + 1 < v.size() ? v[i + 1].first : end) - v[i].first);
    return sum;
}

// The issue 24 item 4 outputs against the run's own report: the GTKWave save
// file beside the VCD names only VCD signals, grouped per block; every port of
// report.json has a MB/s signal in the VCD and a counter in the timeline whose
// mean over the run is the report's bytes over the simulated time; every block
// has a busy counter matching its busy_pct and one ap_start -> interrupt flow
// per interrupt the VCD shows.
TEST(Traces, SaveFilePortsCountersAndFlowsAgreeWithTheReport) {
    const fs::path dir = fresh_dir("waves");
    svp::RunRequest req;
    req.sets = kSets;
    req.frames = kFrames;
    req.vcd = (dir / "waves").string();  // ".vcd" added, the save file beside it
    req.timeline = (dir / "timeline.json").string();
    req.quiet = true;
    req.write_images = false;
    const nlohmann::json report = svp::run_platform(req);
    ASSERT_TRUE(fs::is_regular_file(dir / "waves.vcd"));
    ASSERT_TRUE(fs::is_regular_file(dir / "waves.gtkw")) << "the save file is written beside the VCD";
    Vcd v = parse_vcd(dir / "waves.vcd");
    const double end_s = double(v.end) * 1e-12;  // the VCD is in ps
    const double sim_s = report.at("sim").at("simulated_s").get<double>();
    ASSERT_NEAR(end_s, sim_s, 1e-6) << "the VCD spans the simulated run";

    // --- the save file: [dumpfile], every trace a VCD signal, groups per block
    std::ifstream gin(dir / "waves.gtkw");
    std::string line, dumpfile, group;
    std::map<std::string, std::vector<std::string>> groups;  // group -> signals (VCD names)
    std::vector<std::string> order;
    int open = 0;
    std::string flags;
    while (std::getline(gin, line)) {
        if (line.rfind("[dumpfile] ", 0) == 0) dumpfile = line.substr(11);
        if (line.rfind("@", 0) == 0) {
            flags = line.substr(1);
            continue;
        }
        if (line.empty() || line[0] == '[' || line[0] == '*') continue;
        if (line[0] == '-') {
            if (flags == "800200") {
                ++open;
                group = line.substr(1);
                order.push_back(group);
                EXPECT_FALSE(groups.count(group)) << "group " << group << " twice";
                groups[group];
            } else if (flags == "1000200") {
                --open;
                EXPECT_EQ(line.substr(1), group) << "group end";
                group.clear();
            }
            continue;  // (blank rows: a taller analog trace)
        }
        std::string name = line;
        if (name[0] == '+') name = name.substr(name.find("} ") + 2);  // an alias
        ASSERT_EQ(name.rfind("SystemC.", 0), 0u) << line;
        name = name.substr(8);
        if (const auto b = name.find('['); b != std::string::npos) {
            const std::string range = name.substr(b);
            name.resize(b);
            if (v.id_of.count(name)) {
                EXPECT_EQ(range, "[" + std::to_string(v.width[v.id_of[name]] - 1) + ":0]") << line;
            }
        }
        EXPECT_TRUE(v.id_of.count(name)) << "the save file names " << line << ", not in the VCD";
        EXPECT_FALSE(group.empty()) << line << " outside a group";
        groups[group].push_back(name);
    }
    EXPECT_EQ(open, 0) << "groups balanced";
    EXPECT_EQ(dumpfile, "\"" + fs::absolute(dir / "waves.vcd").lexically_normal().string() + "\"");
    std::set<std::string> in_save;
    for (const auto& [g, names] : groups) in_save.insert(names.begin(), names.end());
    for (const auto& [n, id] : v.id_of) EXPECT_TRUE(in_save.count(n)) << n << " is in the VCD but not in the save file";
    std::vector<std::string> blocks;
    for (const auto& b : report.at("blocks")) blocks.push_back(b.at("name").get<std::string>().substr(4));  // (soc.)
    for (const std::string& b : blocks) {
        ASSERT_TRUE(groups.count(b)) << "no group for " << b;
        for (const std::string& n : groups[b]) EXPECT_EQ(n.rfind("soc." + b + ".", 0), 0u) << n << " in group " << b;
        for (const char* sig : {"ap_start", "interrupt", "busy"})
            EXPECT_NE(std::find(groups[b].begin(), groups[b].end(), "soc." + b + "." + sig), groups[b].end()) << b << " " << sig;
    }
    for (const char* g : {"soc", "camera", "vga_scanout", "ddr and ports (MB/s)"}) EXPECT_TRUE(groups.count(g)) << g;
    EXPECT_EQ(order.front(), "soc");

    // --- per-port MB/s in the VCD: the mean over the run is the report's bytes / simulated time
    auto vcd_of = [](const std::string& port) {  // report.json's "smartconnect/X" -> soc.smartconnect.X.mb_s
        const std::string ic = port.substr(0, port.find('/')), m = port.substr(port.find('/') + 1);
        return "soc." + ic + "." + m + ".mb_s";
    };
    auto near = [](double got, double want) { return std::abs(got - want) <= 0.05 * want + 0.01; };
    std::vector<std::pair<std::string, double>> ports;  // report name, MB/s from the report's bytes
    for (const auto& p : report.at("ports"))
        ports.push_back({p.at("name"), double(p.at("read_bytes").get<uint64_t>() + p.at("write_bytes").get<uint64_t>()) / sim_s / 1e6});
    ports.push_back({"ddr/DDR", double(report.at("ddr").at("bytes").get<uint64_t>()) / sim_s / 1e6});
    ASSERT_GE(ports.size(), 4u);
    for (const auto& [name, want] : ports) {
        const std::string n = name == "ddr/DDR" ? "soc.ddr.mb_s" : vcd_of(name);
        ASSERT_TRUE(v.id_of.count(n)) << "no VCD signal for port " << name << " (" << n << ")";
        std::vector<std::pair<double, double>> pts;
        for (const auto& [t, x] : v.series[v.id_of.at(n)]) pts.push_back({double(t) * 1e-12, double(x)});
        const double mean = integral(pts, end_s) / end_s;
        EXPECT_TRUE(near(mean, want)) << n << ": mean " << mean << " MB/s over the VCD, the report's bytes give " << want;
        if (want > 1) {
            EXPECT_GT(v.changes[v.id_of.at(n)], 5) << n << " is sampled";
        }
    }
    ASSERT_TRUE(v.id_of.count("soc.m_axi_gp0.mb_s")) << "M_AXI_GP0's register traffic";

    // --- the timeline: counters per port and per block, flows per interrupt
    std::ifstream tin(dir / "timeline.json");
    const nlohmann::json t = nlohmann::json::parse(tin);
    EXPECT_FALSE(t.at("otherData").at("truncated").get<bool>());
    std::map<int, std::string> process;
    std::map<std::pair<int, int>, std::string> thread;
    for (const auto& e : t["traceEvents"])
        if (e.at("ph") == "M" && e.at("name") == "process_name") process[e.at("pid")] = e.at("args").at("name");
        else if (e.at("ph") == "M" && e.at("name") == "thread_name")
            thread[{e.at("pid").get<int>(), e.at("tid").get<int>()}] = e.at("args").at("name");
    std::map<std::string, std::vector<std::pair<double, double>>> counters;  // "process/name series" -> (s, value)
    std::map<uint64_t, std::vector<nlohmann::json>> flows;                    // bind_id -> its two slices
    for (const auto& e : t["traceEvents"]) {
        if (e.at("ph") == "C") {
            ASSERT_TRUE(e.at("args").is_object() && e.at("args").size() == 1) << e.dump();
            for (const auto& [k, x] : e.at("args").items())
                counters[process[e.at("pid")] + "/" + e.at("name").get<std::string>() + " " + k].push_back(
                    {e.at("ts").get<double>() * 1e-6, x.get<double>()});
        } else if (e.contains("bind_id")) {
            EXPECT_EQ(e.at("ph"), "X");
            flows[e.at("bind_id").get<uint64_t>()].push_back(e);
        }
    }
    for (const auto& [name, want] : ports) {
        const std::string key = name + " MB/s";  // ddr/S_AXI_HP0 MB/s, smartconnect/SGM_GreyCost_0 MB/s, ddr/DDR MB/s
        ASSERT_TRUE(counters.count(key)) << "no counter track " << key;
        const double mean = integral(counters[key], end_s) / end_s;
        EXPECT_TRUE(near(mean, want)) << key << ": mean " << mean << " MB/s over the timeline, the report's bytes give " << want;
    }
    EXPECT_TRUE(counters.count("m_axi_gp0/M_AXI_GP0 MB/s"));
    for (const auto& b : report.at("blocks")) {
        const std::string n = b.at("name").get<std::string>().substr(4);
        const std::string key = "PL/" + n + " busy";
        ASSERT_TRUE(counters.count(key)) << "no busy counter for " << n;
        for (const auto& [ts, x] : counters[key]) EXPECT_TRUE(x == 0 || x == 1) << key;
        const double busy = integral(counters[key], end_s) / sim_s;
        EXPECT_NEAR(100 * busy, b.at("busy_pct").get<double>(), 0.5) << key << " against the report's busy_pct";

        // flows: one per interrupt the VCD shows for the block, from an ap_start rise to that interrupt's rise
        std::vector<double> starts, irqs;
        for (const auto& [tt, x] : v.edges[v.id_of.at("soc." + n + ".ap_start")])
            if (x == '1') starts.push_back(double(tt) * 1e-12);
        for (const auto& [tt, x] : v.edges[v.id_of.at("soc." + n + ".interrupt")])
            if (x == '1') irqs.push_back(double(tt) * 1e-12);
        ASSERT_FALSE(irqs.empty()) << n << " never interrupted";
        std::vector<std::pair<double, double>> pairs;  // (ap_start, interrupt) in s
        for (const auto& [id, ends] : flows) {
            ASSERT_EQ(ends.size(), 2u) << "flow " << id << " has " << ends.size() << " ends";
            const nlohmann::json& out = ends[0].value("flow_out", false) ? ends[0] : ends[1];
            const nlohmann::json& in = ends[0].value("flow_out", false) ? ends[1] : ends[0];
            ASSERT_TRUE(out.value("flow_out", false) && in.value("flow_in", false)) << out.dump() << in.dump();
            if (thread[{out.at("pid").get<int>(), out.at("tid").get<int>()}] != n + " ctrl") continue;
            EXPECT_EQ(out.at("name"), "ap_start");
            EXPECT_EQ(in.at("name"), "interrupt");
            pairs.push_back({out.at("ts").get<double>() * 1e-6, in.at("ts").get<double>() * 1e-6});
        }
        std::sort(pairs.begin(), pairs.end());
        ASSERT_EQ(pairs.size(), irqs.size()) << n << ": a flow per interrupt";
        EXPECT_EQ(int(pairs.size()), b.at("runs").get<int>()) << n << ": every run interrupted";
        for (size_t i = 0; i < pairs.size(); ++i) {
            EXPECT_NEAR(pairs[i].second, irqs[i], 1e-9) << n << " interrupt " << i;
            // the ap_start the flow leaves from: the last rise before the interrupt
            double want = -1;
            for (double s0 : starts)
                if (s0 <= irqs[i]) want = s0;
            EXPECT_NEAR(pairs[i].first, want, 1e-9) << n << " flow " << i;
        }
    }
    fs::remove_all(dir);
}

// Past the cap the counters and flows are dropped like spans (counted, said
// in otherData) and a flow is never cut in half.
TEST(Traces, CappedTimelineKeepsFlowsWhole) {
    const fs::path dir = fresh_dir("cap");
    svp::RunRequest req;
    req.sets = kSets;
    req.frames = 1;
    req.timeline = (dir / "t.json").string();
    req.timeline_max_events = 4000;
    req.quiet = true;
    req.write_images = false;
    svp::run_platform(req);
    EXPECT_FALSE(fs::exists(dir / "t.gtkw")) << "no save file without --vcd";
    std::ifstream tin(dir / "t.json");
    const nlohmann::json t = nlohmann::json::parse(tin);
    EXPECT_TRUE(t.at("otherData").at("truncated").get<bool>());
    size_t capped = 0;
    std::map<uint64_t, int> ends;
    for (const auto& e : t["traceEvents"]) {
        const std::string ph = e.at("ph");
        capped += ph == "X" || ph == "C";
        if (e.contains("bind_id")) ++ends[e.at("bind_id").get<uint64_t>()];
    }
    EXPECT_LE(capped, 4000u) << "spans, counters and flow slices share the cap";
    EXPECT_GE(capped, 3999u) << "(a flow pair may not fit in the last place)";
    for (const auto& [id, n] : ends) EXPECT_EQ(n, 2) << "flow " << id;
    fs::remove_all(dir);
}

// A trace into a folder that does not exist: an error, and nothing written.
TEST(Traces, MissingFolderIsAnErrorAndWritesNothing) {
    const fs::path dir = fresh_dir("bad");
    svp::RunRequest req;
    req.sets = kSets;
    req.frames = 1;
    req.vcd = (dir / "no" / "waves.vcd").string();
    req.timeline = (dir / "t.json").string();
    req.write_images = false;
    EXPECT_THROW(svp::run_platform(req), svp::Error);
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

}  // namespace
