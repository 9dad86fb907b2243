#include <map>
// The virtual platform against the paper's figures, the model's own timing
// formula, the golden model (bit-exactness) and bad input.
#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <set>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include "child.h"
#include "plain_board_remap.h"
#include "cpu/arm_cpu.h"
#include "elab/resources.h"
#include "elab/soc.h"
#include "bsp/bsp.h"
#include "svp/golden/image_io.h"
#include "svp/golden/remap.h"
#include "svp/golden/sgm.h"
#include "svp/golden/disparity.h"
#include "elab/profile.h"
#include "apps/run.h"
#include "apps/sweep/internal.h"
#include "median/median.h"

namespace fs = std::filesystem;
using nlohmann::json;
using svp::RunRequest;

namespace {

std::string tmpdir(const std::string& tag) {
    const fs::path p = fs::temp_directory_path() / ("svp_vp_" + tag + "_" + std::to_string(getpid()));
    fs::remove_all(p);
    return p.string();
}

json run_ok(const RunRequest& req) {
    const json r = svp::test::run_child(req);
    EXPECT_TRUE(r.at("ok").get<bool>()) << r.dump();
    return r.value("report", json::object());
}

double fps_of(std::vector<std::string> sets, int frames = 3) {
    RunRequest req;
    req.sets = std::move(sets);
    req.frames = frames;
    return run_ok(req).at("fps").get<double>();
}

// Disparity frames out of the simulated DDR equal the golden model on the
// same rectified input: computed here from the run's camera frame and the
// maps the remap hardware decoded from DDR, with a plain transcription of the
// board's remap arithmetic (tests/vp/plain_board_remap.h; cv::remap with
// remap.arithmetic=opencv), both independent of the remap model, and
// svp::disparity (the SPEC kernel, or the board implementation when a board
// option is set).
// median_window > 0: the design has the median filter (median.count=1); the
// frames are then the golden median (models/median, itself equal to
// cv::medianBlur) of the golden disparity.
// block >= 0: that SGM block alone has census window `block_window` (the
// per-instance override sgm.<block>.window); its rows are then the golden
// disparity with that window, every other row the one with the design's.
void expect_bit_exact_builtin(const std::vector<std::string>& sets, int median_window = 0, int block = -1, int block_window = 0) {
    const bool opencv = std::find(sets.begin(), sets.end(), "remap.arithmetic=opencv") != sets.end();
    RunRequest req;
    req.sets = sets;
    if (block >= 0) req.sets.push_back("sgm." + std::to_string(block) + ".window=" + std::to_string(block_window));
    if (median_window) {
        req.sets.push_back("median.count=1");
        req.sets.push_back("median.window=" + std::to_string(median_window));
    }
    req.frames = 2;
    req.out = tmpdir("exact");
    const json rep = run_ok(req);
    ASSERT_EQ(rep.at("frames").get<int>(), 2);
    svp::SgmConfig cfg;
    for (const auto& s : sets)
        if (s.rfind("sgm.", 0) == 0 || s.rfind("image.", 0) == 0) cfg.set(s.substr(0, s.find('=')), s.substr(s.find('=') + 1));
    cv::Mat rect[2];
    const char* side[2] = {"left", "right"};
    for (int i = 0; i < 2; ++i) {
        const cv::Mat raw = svp::read_grey(req.out + "/camera_" + side[i] + "_0000.png");
        const svp::FixedMap m = svp::load_map(req.out + "/remap_" + side[i] + "_map.yml");
        if (opencv) cv::remap(raw, rect[i], m.map1, m.map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
        else rect[i] = svp::test::plain_board_remap(raw, m);
    }
    cfg.width = rect[0].cols;  // (image.* are the platform's keys, not SgmConfig::set's)
    cfg.height = rect[0].rows;
    cv::Mat want = svp::disparity(rect[0], rect[1], cfg);
    if (block >= 0) {
        svp::SgmConfig own = cfg;
        own.window = block_window;
        const cv::Mat theirs = svp::disparity(rect[0], rect[1], own);
        const svp::RowRange rows = svp::block_rows(cfg, block).written;
        const cv::Rect band(0, rows.begin, want.cols, rows.size());
        ASSERT_GT(cv::countNonZero(theirs(band) != want(band)), 0);  // the window changes the rows (else the test proves nothing)
        theirs(band).copyTo(want(band));
    }
    if (median_window) {
        cv::Mat filtered(want.size(), CV_8UC1);
        svp::median_frame(want.data, want.cols, want.rows, median_window, filtered.data);
        ASSERT_GT(cv::countNonZero(filtered != want), 0);  // the filter changes the frame (else the test proves nothing)
        want = filtered;
    }
    for (int f = 0; f < 2; ++f) {
        char n[64];
        std::snprintf(n, sizeof n, "/disparity_%04d.png", f);
        const cv::Mat got = svp::read_unchanged(req.out + n);
        EXPECT_EQ(cv::countNonZero(got != want), 0) << "frame " << f;
    }
    fs::remove_all(req.out);
}

}  // namespace

// Elaboration once (issue 22 item 3): a run turns its platform description
// into a Platform once (elaborate(), shared by the checks, the estimate, the
// SoC, power and the report); a sweep point's estimate is that same elaborate
// (one Platform a point, no estimate path of its own), and so is estimate_resources.
TEST(Elaboration, OnePlatformPerRun) {
    RunRequest req;
    req.sets = {"image.width=320", "image.height=240"};
    req.frames = 1;
    req.quiet = true;
    req.write_images = false;
    // (every run in a child: one SystemC elaboration per process)
    auto counted = [](const RunRequest& r) {
        return svp::test::in_child([&r] {
            const uint64_t before = svp::PlatformConfig::platforms_made();
            json rep = svp::run_platform(r);
            return json{{"platforms_made", svp::PlatformConfig::platforms_made() - before}, {"report", rep}};
        });
    };
    const json run = counted(req);
    ASSERT_TRUE(run.at("ok").get<bool>()) << run.dump();
    EXPECT_EQ(run.at("report").at("platforms_made").get<uint64_t>(), 1u);
    EXPECT_EQ(run.at("report").at("report").at("frames").get<int>(), 1);

    const svp::PlatformConfig cfg = svp::load_platform("", {});
    uint64_t n = svp::PlatformConfig::platforms_made();
    const svp::Resources r = svp::estimate_resources(cfg);
    EXPECT_EQ(svp::PlatformConfig::platforms_made() - n, 1u);
    EXPECT_DOUBLE_EQ(r.bram36, svp::elaborate(cfg).resources.bram36);

    svp::SweepRequest sreq;
    const std::vector<svp::sweep_impl::Axis> axes{{"sgm.blocks", {"1", "3"}}};
    const svp::PlatformConfig base = svp::sweep_impl::base_config(sreq);
    // a sweep point: its identity without elaborating (the grid's every point has
    // one; Slurm's tasks each expand the whole grid), then elaborated once ...
    n = svp::PlatformConfig::platforms_made();
    svp::sweep_impl::Point p = svp::sweep_impl::make_point(sreq, base, axes, 1);
    EXPECT_EQ(svp::PlatformConfig::platforms_made() - n, 0u);
    svp::sweep_impl::elaborate_point(base, axes, p);
    svp::sweep_impl::elaborate_point(base, axes, p);  // (a second call: nothing)
    EXPECT_EQ(svp::PlatformConfig::platforms_made() - n, 1u);
    ASSERT_TRUE(p.design);
    svp::PlatformConfig three = base;
    three.set("sgm.blocks", "3", "test");
    EXPECT_DOUBLE_EQ(p.res.bram36, svp::elaborate(three).resources.bram36);
    // ... and its run (point_main's request, in the forked child) simulates that design, not another
    RunRequest pr;
    pr.design = p.design;
    pr.quiet = true;
    pr.write_images = false;
    const json child = counted(pr);
    ASSERT_TRUE(child.at("ok").get<bool>()) << child.dump();
    EXPECT_EQ(child.at("report").at("platforms_made").get<uint64_t>(), 0u);
    const json& prep = child.at("report").at("report");
    EXPECT_EQ(prep.at("config").at("sgm.blocks"), "3");
    EXPECT_EQ(prep.at("blocks").size(), 2u + 3u);  // two remaps, three SGM blocks
    EXPECT_DOUBLE_EQ(prep.at("resources").at("bram36").get<double>(), p.res.bram36);
    pr.sets = {"sgm.blocks=2"};  // a design and keys that would change it: refused, not mixed
    EXPECT_THROW(svp::run_platform(pr), svp::Error);
    // a point the interrupt check refuses keeps its estimate (the row shows it, the run the refusal)
    const std::vector<svp::sweep_impl::Axis> many{{"sgm.blocks", {"20"}}};
    svp::sweep_impl::Point q = svp::sweep_impl::make_point(sreq, base, many, 0);
    svp::sweep_impl::elaborate_point(base, many, q);
    ASSERT_TRUE(q.design);
    EXPECT_GT(q.res.bram36, p.res.bram36);
    EXPECT_THROW(svp::elaborate(svp::load_platform("", {"sgm.blocks=20"})), svp::Error);
    RunRequest qr;
    qr.design = q.design;
    qr.quiet = true;
    qr.write_images = false;
    const json refused = svp::test::run_child(qr);
    EXPECT_FALSE(refused.at("ok").get<bool>()) << "a design its checks refused was run";
    EXPECT_EQ(refused.value("error", ""), q.design->error);
}

TEST(Figures, FiveBlocksNear10_5fps) {
    const double fps = fps_of({});
    EXPECT_NEAR(fps, 10.5, 0.05 * 10.5);
}

TEST(Figures, OneBlockNear2_1fps) {
    const double fps = fps_of({"sgm.blocks=1"}, 2);
    EXPECT_NEAR(fps, 2.1, 0.05 * 2.1);
}

TEST(Figures, BramOfTheDefaultDesign) {
    const svp::Resources r = svp::estimate_resources(svp::load_platform("", {}));
    EXPECT_NEAR(r.bram36, 132, 0.05 * 132);
    EXPECT_TRUE(r.feasible);
    for (const auto& m : r.modules)
        if (m.name == "SGM_GreyCost_0") {
            EXPECT_NEAR(100.0 * m.bram18 / 2 / r.device.bram36, 17, 1.5);
        }
}

// The model's formula (sgm_timing.h): cycles/pixel = D + depth + overhead +
// read round trip, round trip = SmartConnect latency + DDR latency + one DDR
// access, in PL cycles. fps must move with DDR latency and PL clock as it says.
namespace {
double formula_cycles(double ddr_ns, double mhz) {
    const double period_ns = 1e3 / mhz, one_access_ns = 32.0 / (4264e6 * 0.75) * 1e9;
    return 92 + 20 + 5 + 12 + (ddr_ns + one_access_ns) / period_ns;
}
}  // namespace

TEST(Formula, FpsFallsWithDdrLatency) {
    const double base = fps_of({}), slow = fps_of({"ddr.read_latency_ns=600"});
    const double predicted = formula_cycles(200, 100) / formula_cycles(600, 100);
    EXPECT_LT(slow, base);
    EXPECT_NEAR(slow / base, predicted, 0.03 * predicted);
}

TEST(Formula, FpsFollowsThePlClock) {
    const double base = fps_of({}), half = fps_of({"pl.clock_mhz=50"});
    const double predicted = 0.5 * formula_cycles(200, 100) / formula_cycles(200, 50);
    EXPECT_NEAR(half / base, predicted, 0.03 * predicted);
}

// The II=1 loop runs over the searched disparities only (sgm.d_first .. D-1-sgm.d_skip_top).
TEST(Formula, FpsFollowsTheSearchedDisparities) {
    const double base = fps_of({}), fewer = fps_of({"sgm.d_first=40"});
    const double predicted = formula_cycles(200, 100) / (formula_cycles(200, 100) - 40);
    EXPECT_NEAR(fewer / base, predicted, 0.03 * predicted);
}

TEST(BitExact, BuiltinSceneDefault) { expect_bit_exact_builtin({}); }
// remap.arithmetic=opencv: the remap IPs compute cv::remap's rounded sum
TEST(BitExact, BuiltinSceneMedianFilter3x3Small) {
    expect_bit_exact_builtin({"image.width=320", "image.height=240"}, 3);
}
TEST(BitExact, BuiltinSceneMedianFilter5x5Small) {
    expect_bit_exact_builtin({"image.width=320", "image.height=240", "sgm.blocks=2"}, 5);
}

// sgm.3.window=5: block 3 matches with a 5x5 census, the others with 7x7
TEST(BitExact, BuiltinScenePerInstanceWindowSmall) {
    expect_bit_exact_builtin({"image.width=320", "image.height=240"}, 0, 3, 5);
}

TEST(BitExact, BuiltinSceneOpenCvRemap) { expect_bit_exact_builtin({"remap.arithmetic=opencv"}); }

TEST(BitExact, BuiltinSceneOtherKeys) {
    expect_bit_exact_builtin({"sgm.blocks=3", "sgm.disparities=64", "sgm.window=5", "sgm.p1=4", "sgm.p2=60"});
}

TEST(BitExact, BuiltinSceneBoardArithmeticOptions) {
    expect_bit_exact_builtin({"sgm.census_compare=le", "sgm.out_col_shift=3", "sgm.section_overlap=16"});
}

// Every key of --profile board (the driver's 94-row sections, edge streaming,
// (C + S) >> 2, the searched range, the dropped rows): DDR frames = match.
TEST(BitExact, BuiltinSceneBoardProfile) { expect_bit_exact_builtin(svp::profile_sets("board")); }

// The board arithmetic with the SPEC 6 sections and another block count.
TEST(BitExact, BuiltinSceneBoardArithmeticSpecSections) {
    std::vector<std::string> sets = svp::profile_sets("board");
    sets.insert(sets.end(), {"sgm.sections=spec", "sgm.blocks=3", "sgm.window=5", "sgm.out_col_shift=2"});
    expect_bit_exact_builtin(sets);
}

// The arithmetic knobs (README "Arithmetic knobs"): the simulated SGM blocks
// compute what the golden model does with the same keys, alone, together and
// with the board's arithmetic (the plain board implementation then honours them).
TEST(BitExact, BuiltinSceneCostBits6) { expect_bit_exact_builtin({"sgm.cost_bits=6"}); }
TEST(BitExact, BuiltinSceneCostBits5TwoPaths) { expect_bit_exact_builtin({"sgm.cost_bits=5", "sgm.paths=t+l"}); }
TEST(BitExact, BuiltinSceneBoardProfileWithKnobs) {
    std::vector<std::string> sets = svp::profile_sets("board");
    sets.insert(sets.end(), {"sgm.cost_bits=7", "sgm.paths=tl+t+tr"});
    expect_bit_exact_builtin(sets);
}

TEST(BitExact, MiddleburyTeddyRectified) {
    const std::string dir = std::string(SVP_SHARED_DIR) + "/reference/middlebury/Teddy";
    if (!fs::exists(dir + "/im2.png")) GTEST_SKIP() << "no " << dir << " (shared reference data absent)";
    RunRequest req;
    req.left = dir + "/im2.png";
    req.right = dir + "/im6.png";
    req.sets = {"image.width=450", "image.height=375", "sgm.disparities=64", "sgm.blocks=4"};
    req.frames = 2;
    req.out = tmpdir("teddy");
    run_ok(req);
    svp::SgmConfig cfg;
    cfg.width = 450;
    cfg.height = 375;
    cfg.disparities = 64;
    cfg.blocks = 4;
    const cv::Mat want = svp::sgm_disparity(svp::read_grey(req.left), svp::read_grey(req.right), cfg);
    const cv::Mat got = svp::read_unchanged(req.out + "/disparity_0001.png");
    EXPECT_EQ(cv::countNonZero(got != want), 0);
    fs::remove_all(req.out);
}

// An image sequence: every disparity frame equals the golden model on the
// camera frame it came from (the report says which).
void expect_sequence_frame_by_frame(const std::vector<std::string>& extra, int blocks, int frames) {
    const std::string mb = std::string(SVP_SHARED_DIR) + "/reference/middlebury/";
    if (!fs::exists(mb + "Teddy/im2.png")) GTEST_SKIP() << "no " << mb << " (shared reference data absent)";
    const std::string dir = tmpdir("seq");
    fs::create_directories(dir);
    const char* scenes[] = {"Teddy", "Cones", "Teddy"};
    std::vector<std::pair<cv::Mat, cv::Mat>> pairs;
    for (int i = 0; i < 3; ++i) {
        pairs.push_back({svp::read_grey(mb + scenes[i] + "/im2.png"), svp::read_grey(mb + scenes[i] + "/im6.png")});
        char n[64];
        std::snprintf(n, sizeof n, "/l_%04d.png", i);
        svp::write_image(dir + n, pairs.back().first);
        std::snprintf(n, sizeof n, "/r_%04d.png", i);
        svp::write_image(dir + n, pairs.back().second);
    }
    RunRequest req;
    req.left = dir + "/l_%04d.png";
    req.right = dir + "/r_%04d.png";
    req.sets = {"image.width=450", "image.height=375", "sgm.disparities=64", "camera.fps=10"};
    req.sets.insert(req.sets.end(), extra.begin(), extra.end());
    req.frames = frames;
    req.out = dir + "/out";
    const json rep = run_ok(req);
    svp::SgmConfig cfg;
    cfg.width = 450;
    cfg.height = 375;
    cfg.disparities = 64;
    cfg.blocks = blocks;
    ASSERT_EQ(rep["frames"].get<int>(), frames);
    std::set<int64_t> seen;
    for (const json& f : rep.at("frame_detail")) {
        const int64_t seq = f.at("camera_seq").get<int64_t>();
        ASSERT_GE(seq, 1);
        seen.insert(seq);
        const auto& p = pairs[std::min<size_t>(size_t(seq - 1), pairs.size() - 1)];
        char n[64];
        std::snprintf(n, sizeof n, "/disparity_%04d.png", f.at("index").get<int>());
        const cv::Mat got = svp::read_unchanged(req.out + n);
        EXPECT_EQ(cv::countNonZero(got != svp::sgm_disparity(p.first, p.second, cfg)), 0) << "frame " << f.at("index");
    }
    EXPECT_GE(seen.size(), 2u) << "the sequence should reach the matcher as different frames";
    fs::remove_all(dir);
}

TEST(BitExact, ImageSequenceFrameByFrame) { expect_sequence_frame_by_frame({}, 5, 3); }

// Several whole pipelines (frames dealt in turn, each pipeline its own
// sections): still every frame the golden model of its own camera frame.
TEST(BitExact, ImageSequenceOverTwoPipelines) {
    expect_sequence_frame_by_frame({"pipelines.count=2", "sgm.blocks=3", "sgm.base=0x43D00000", "platform.device=xc7z045"}, 3, 4);
}

// Two remap pairs, each rectifying half of the image (map and output
// pointers at its band): the same rectified frames as one pair.
TEST(BitExact, BuiltinSceneTwoRemapBands) {
    expect_bit_exact_builtin({"remap.count=4", "sgm.base=0x43D00000", "platform.device=xc7z045"});
}

TEST(BitExact, BuiltinSceneTwoPipelines) {
    expect_bit_exact_builtin({"pipelines.count=2", "sgm.blocks=2", "sgm.base=0x43D00000", "platform.device=xc7z045"});
}

// The structure from a platform file: remaps on their own interconnect into
// S_AXI_HP1, the SGM blocks spread over two more (HP2, HP3): each port carries
// its masters' bytes, and the report lists them by interconnect.
TEST(Topology, MastersOnThreeHpPorts) {
    const std::string dir = tmpdir("topo");
    fs::create_directories(dir);
    const std::string f = dir + "/three_hp.yml";
    std::ofstream(f) << "platform: {device: xc7z045}\n"
                        "interconnects:\n"
                        "  smartconnect: {drives: S_AXI_HP0}\n"
                        "  sc_remap: {drives: S_AXI_HP1}\n"
                        "  sc_a: {drives: S_AXI_HP2}\n"
                        "  sc_b: {drives: S_AXI_HP3}\n"
                        "remap: {master: sc_remap}\n"
                        "sgm: {master: sc_a+sc_b}\n";
    RunRequest req;
    req.platform = f;
    req.frames = 2;
    const json r = run_ok(req);
    std::map<std::string, double> bytes;
    for (const auto& p : r["ports"]) bytes[p["name"].get<std::string>()] = p["read_bytes"].get<double>() + p["write_bytes"].get<double>();
    EXPECT_GT(bytes["sc_remap/remap_hls_0"], 0);
    EXPECT_GT(bytes["sc_a/SGM_GreyCost_0"], 0);
    EXPECT_GT(bytes["sc_b/SGM_GreyCost_1"], 0);
    EXPECT_GT(bytes["sc_a/SGM_GreyCost_4"], 0);
    EXPECT_GT(bytes["smartconnect/vga_scanout"], 0);
    for (const char* p : {"ddr/S_AXI_HP0", "ddr/S_AXI_HP1", "ddr/S_AXI_HP2", "ddr/S_AXI_HP3"}) EXPECT_GT(bytes[p], 0) << p;
    EXPECT_EQ(bytes["ddr/S_AXI_HP1"], bytes["sc_remap/remap_hls_0"] + bytes["sc_remap/remap_hls_1"]);
    // two HP ports per DDRC port: HP0/HP1 share port 1, HP2/HP3 port 2
    for (const auto& d : r["ddrc_ports"]) {
        const std::string n = d["name"].get<std::string>();
        if (n.rfind("port1", 0) == 0 || n.rfind("port2", 0) == 0) {
            EXPECT_TRUE(d["shared"].get<bool>()) << n;
        }
    }
    fs::remove_all(dir);
}

TEST(Latency, ConsistentWithPeriodAndBuffering) {
    RunRequest req;
    req.frames = 4;
    const json d = run_ok(req);
    const double period = d.at("frame_period_ms").get<double>();
    // double buffering: a frame is rectified in one period and matched in the next
    EXPECT_GT(d.at("latency_ms").at("min").get<double>(), period);
    EXPECT_LT(d.at("latency_ms").at("max").get<double>(), 2 * period + 33.4 + 16.7 + 5);
    req.sets = {"firmware.buffering=single"};
    const json s = run_ok(req);
    EXPECT_LT(s.at("fps").get<double>(), d.at("fps").get<double>());
    EXPECT_LT(s.at("latency_ms").at("max").get<double>(), s.at("frame_period_ms").get<double>() + 33.4 + 16.7 + 5);
}

// The VGA fetches each line one line (31.8 us) ahead of the beam: a DDR that
// answers slower than that must show up as underflows, a normal one not.
TEST(Vga, UnderflowsOnlyWhenFetchesMissTheBeam) {
    RunRequest req;
    req.frames = 2;
    req.sets = {"image.width=640", "sgm.blocks=5"};
    const json ok = run_ok(req);
    EXPECT_EQ(ok.at("vga").at("underflows").get<int>(), 0);
    EXPECT_GT(ok.at("vga").at("frames_shown").get<int>(), 5);
    req.sets = {"ddr.read_latency_ns=40000"};
    const json slow = run_ok(req);
    EXPECT_GT(slow.at("vga").at("underflows").get<int>(), 100);
}

namespace {
// A rectified-camera SoC (zero frames) running `firmware` in a child;
// returns the error the run stopped with ("" if it did not stop).
std::string fault_run(const std::vector<std::string>& sets,
                      const std::function<std::function<int()>(const svp::Soc&)>& firmware) {
    const json r = svp::test::in_child([&] {
        std::vector<std::string> all{"camera.mode=rectified", "remap.count=0"};
        all.insert(all.end(), sets.begin(), sets.end());
        svp::RunInputs in;
        const cv::Mat zero(480, 640, CV_8UC1, cv::Scalar(0));
        in.source = svp::make_memory_source({{zero, zero.clone()}}, "zeros");
        svp::Soc soc("soc", svp::load_platform("", all), std::move(in));
        soc.cpu->set_firmware(firmware(soc));
        try {
            soc.simulate(sc_core::sc_time(1, sc_core::SC_SEC));
        } catch (const sc_core::sc_report& e) {
            throw svp::Error(e.get_msg());
        }
        return json::object();
    });
    return r.at("ok").get<bool>() ? "" : r.at("error").get<std::string>();
}
}  // namespace

TEST(Faults, UnmappedRegisterAddressStopsTheRun) {
    const std::string e = fault_run({}, [](const svp::Soc&) { return [] { return int(Xil_In32(0x44A00000)); }; });
    ASSERT_FALSE(e.empty());
    EXPECT_NE(e.find("cpu"), std::string::npos) << e;
    EXPECT_NE(e.find("0x44a00000"), std::string::npos) << e;
    EXPECT_NE(e.find("DECERR"), std::string::npos) << e;
}

TEST(Faults, AcceleratorPointedOutsideDdrStopsTheRun) {
    const std::string e = fault_run({"sgm.blocks=1"}, [](const svp::Soc& soc) {
        const uintptr_t base = soc.xparameters().sgm_base[0];
        return std::function<int()>([base] {
            Xil_Out32(base + 0x10, 0x3F000000);  // inL beyond the 512 MiB of DDR
            Xil_Out32(base + 0x18, 0x10000000);
            Xil_Out32(base + 0x20, 0x10100000);
            Xil_Out32(base + 0x00, 1);
            while (!(Xil_In32(base) & 2)) bsp_usleep(100);
            return 0;
        });
    });
    ASSERT_FALSE(e.empty());
    EXPECT_NE(e.find("SGM_GreyCost_0"), std::string::npos) << e;
    EXPECT_NE(e.find("0x3f000000"), std::string::npos) << e;
}
