// The design's fps from every stage (issue 21, platform/src/elab/throughput.h):
// a run too short to measure says so and gives the bound of the stage that
// sets it, never one stage's figure; the steady state of a longer run agrees;
// power is the same at one frame and at three. The expected rates are worked
// out here from the configuration (a remap IP of 640x480 at N cycles per pixel
// takes 307200 N / 100 MHz per frame; a camera at 0.1 fps delivers a frame
// every 10 s), not taken from the model.
#include <gtest/gtest.h>

#include <map>

#include <algorithm>
#include <string>
#include <vector>
#include "child.h"
#include "util/install_paths.h"

using nlohmann::json;
using svp::RunRequest;

namespace {

json run(std::vector<std::string> sets, int frames, const std::string& platform = "") {
    RunRequest req;
    req.sets = std::move(sets);
    req.frames = frames;
    req.platform = platform;
    req.quiet = true;
    req.write_images = false;
    const json r = svp::test::run_child(req);
    EXPECT_TRUE(r.at("ok").get<bool>()) << r.dump();
    return r.value("report", json::object());
}

std::string limited_by(const json& r) { return r.at("throughput").at("limited_by").get<std::string>(); }
bool measured(const json& r) { return r.at("throughput").at("measured").get<bool>(); }
double fps(const json& r) { return r.at("fps").get<double>(); }

// a measured steady state never beats the bound every stage allows
void expect_within_bound(const json& r) {
    EXPECT_LE(fps(r), r.at("throughput").at("bound_fps").get<double>() * 1.01) << r.at("throughput").dump();
}

const std::vector<std::string> kFourPipelines = {
    "pipelines.count=4", "sgm.blocks=5", "camera.fps=60", "interconnects.sc1.drives=S_AXI_HP1",
    "interconnects.sc2.drives=S_AXI_HP2", "interconnects.sc3.drives=S_AXI_HP3", "remap.master=smartconnect+sc1+sc2+sc3",
    "remap.spread=pipeline", "sgm.master=smartconnect+sc1+sc2+sc3", "sgm.spread=pipeline", "sgm.base=0x43D00000",
    "firmware.wait=poll"};

}  // namespace

// The paper's design: the SGM blocks set the pace. One frame is a bound (and
// says so), three a measurement; both ~10.2 fps, and the power the same.
TEST(Throughput, OneFrameIsTheBoundOfEveryStage) {
    const json one = run({}, 1), three = run({}, 3);
    EXPECT_FALSE(measured(one));
    EXPECT_NE(one.at("throughput").at("basis").get<std::string>().find("too short"), std::string::npos);
    EXPECT_EQ(one.at("throughput").at("frames_needed").get<int>(), 3);
    EXPECT_TRUE(measured(three));
    EXPECT_EQ(limited_by(one).rfind("SGM_GreyCost_", 0), 0u) << limited_by(one);
    EXPECT_NEAR(fps(one), fps(three), 0.01 * fps(three));
    expect_within_bound(three);
    // every stage listed, tightest first
    const json& st = three.at("throughput").at("stages");
    std::vector<std::string> kinds;
    for (const json& s : st) kinds.push_back(s.at("kind").get<std::string>());
    for (const char* k : {"SGM block", "remap IP", "camera", "firmware (ARM)", "interconnect", "DDR"})
        EXPECT_NE(std::find(kinds.begin(), kinds.end(), k), kinds.end()) << k;
    for (size_t i = 1; i < st.size(); ++i) {
        if (!st[i].at("bound_fps").is_number()) continue;  // (null: no frame work, unbounded)
        EXPECT_LE(st[i - 1].at("bound_fps").get<double>(), st[i].at("bound_fps").get<double>());
    }
    // power from the same rate: a frame or three give the same watts (2.28 against 2.42 W before)
    EXPECT_NEAR(one.at("power_w").at("total").get<double>(), three.at("power_w").at("total").get<double>(), 0.015);
    EXPECT_NEAR(one.at("power_w").at("pl").get<double>(), three.at("power_w").at("pl").get<double>(), 0.005);
}

// A stage's kind is its IP kind's title (IpKind::title), whatever the kind:
// the median filter is named as such, not guessed from its instance name.
TEST(Throughput, EveryKindsStageIsNamedByItsKind) {
    const json r = run({"median.count=1"}, 3);
    std::map<std::string, std::string> kind_of;
    for (const json& s : r.at("throughput").at("stages")) kind_of[s.at("stage").get<std::string>()] = s.at("kind").get<std::string>();
    EXPECT_EQ(kind_of["median_filter_0"], "median filter");  // ("IP block" before)
    EXPECT_EQ(kind_of["SGM_GreyCost_0"], "SGM block");
    EXPECT_EQ(kind_of["remap_hls_0"], "remap IP");
}

// Slow remaps: 1000 cycles per pixel, 307200 pixels at 100 MHz = 3.072 s a frame.
// A one-frame run used to report the SGM blocks' 10.20 fps.
TEST(Throughput, SlowRemapsSetTheRate) {
    const double want = 100e6 / (640.0 * 480 * 1000);
    const json one = run({"remap.cycles_per_pixel=1000"}, 1), three = run({"remap.cycles_per_pixel=1000"}, 3);
    EXPECT_FALSE(measured(one));
    EXPECT_EQ(limited_by(one).rfind("remap_hls_", 0), 0u) << limited_by(one);
    EXPECT_NEAR(fps(one), want, 0.02 * want);
    EXPECT_TRUE(measured(three));
    EXPECT_NEAR(fps(three), want, 0.02 * want);
    expect_within_bound(three);
}

// A camera at 0.1 fps: no design shows more frames than it captures. (The
// last frame, which drains the pipeline 0.1 s after the one before, is left
// out of the measurement: with it, three frames gave 0.198 fps.)
TEST(Throughput, SlowCameraSetsTheRate) {
    const json one = run({"camera.fps=0.1"}, 1), three = run({"camera.fps=0.1"}, 3);
    EXPECT_FALSE(measured(one));
    EXPECT_EQ(limited_by(one), "camera");
    EXPECT_DOUBLE_EQ(fps(one), 0.1);
    EXPECT_TRUE(measured(three));
    EXPECT_NEAR(fps(three), 0.1, 0.001);
    EXPECT_EQ(limited_by(three), "camera");
    expect_within_bound(three);
}

// A slow DDR (DDR3 at 100 MT/s): the blocks wait on their reads, the rate
// falls well below the paper's, and the bound still holds for the measurement.
TEST(Throughput, SlowDdrSlowsTheBlocks) {
    const json one = run({"ddr.mt_s=100"}, 1), three = run({"ddr.mt_s=100"}, 3);
    EXPECT_FALSE(measured(one));
    EXPECT_TRUE(measured(three));
    EXPECT_LT(fps(three), 0.5 * 10.19);
    expect_within_bound(three);
    // DDR bandwidth used, from the bytes against peak x burst efficiency: higher than at DDR3-1066
    double ddr_pct = 0;
    for (const json& s : three.at("throughput").at("stages"))
        if (s.at("kind") == "DDR") ddr_pct = s.at("busy_pct").get<double>();
    EXPECT_GT(ddr_pct, 5.0);
}

// Four whole pipelines on the ZC706 (frames dealt in turn): four frames are
// one per pipeline, too short; twelve are measured per pipeline and summed.
// The report's old first-to-last figure was 41.6 fps over 12 frames.
TEST(Throughput, FourPipelines) {
    const std::string zc706 = svp::source_dir() + "/platform/zc706.yml";
    const json four = run(kFourPipelines, 4, zc706), twelve = run(kFourPipelines, 12, zc706);
    EXPECT_FALSE(measured(four));
    EXPECT_EQ(four.at("throughput").at("frames_needed").get<int>(), 12);
    EXPECT_EQ(four.at("throughput").at("pipelines").get<int>(), 4);
    EXPECT_TRUE(measured(twelve));
    expect_within_bound(twelve);
    EXPECT_GE(fps(four), fps(twelve) * 0.99);  // a bound is not below what the design does
    EXPECT_NEAR(fps(twelve), 40.3, 0.05 * 40.3);
    EXPECT_EQ(limited_by(four).rfind("SGM_GreyCost_", 0), 0u) << limited_by(four);
}
