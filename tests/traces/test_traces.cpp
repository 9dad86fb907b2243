// stereo-vp run --vcd / --timeline on a small platform: the VCD parses and
// shows every SGM block finishing each frame; the timeline is trace-event
// JSON with the block, SmartConnect and DDR tracks and the frame marks.
#include <gtest/gtest.h>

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
    size_t stamps = 0;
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
    EXPECT_EQ(files, (std::set<std::string>{"timeline.json", "waves.vcd"}));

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
