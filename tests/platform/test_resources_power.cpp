// Resource (LUT/FF/DSP/BRAM) and activity-based power models (issue 4).
// At most one simulation per TEST: gtest_discover_tests gives each TEST its
// own process, and SystemC allows one elaboration per process.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>
#include "elab/power.h"
#include "elab/resources.h"
#include "apps/run.h"
#include "elab/soc.h"
#include "svp/golden/error.h"

using namespace svp;

namespace {

Resources estimate(const std::vector<std::string>& sets, const std::string& platform = "") {
    return estimate_resources(load_platform(platform, sets));
}

void near_pct(double got, double want, double pct, const char* what) {
    EXPECT_NEAR(got, want, want * pct / 100.0) << what << ": " << got << " vs " << want;
}

// The PL dynamic power the model's formula gives, written out here from the
// coefficients (not by calling the model), for the per-module activities.
double expected_pl_dynamic(const PowerModel& pm, const Resources& res, double pl_mhz,
                           const std::map<std::string, double>& activity) {
    double p = 0;
    for (const ModuleResources& m : res.modules) {
        double mhz = pl_mhz, a = 0;
        if (m.kind == "vga") mhz = 25.175, a = 1;
        auto it = activity.find(m.name);
        if (it != activity.end()) a = it->second;
        const double full = m.lut * pm.lut_uw_per_mhz + m.ff * pm.ff_uw_per_mhz + m.bram18 / 2.0 * pm.bram36_uw_per_mhz +
                            m.dsp * pm.dsp_uw_per_mhz;
        p += mhz * full * 1e-6 * (pm.idle + (1 - pm.idle) * a);
    }
    return p;
}

}  // namespace

TEST(Resources, DefaultDesignMatchesPaperTable) {
    const Resources r = estimate({});
    EXPECT_TRUE(r.feasible) << r.reason;
    near_pct(r.bram36, 132, 5, "BRAM36");
    near_pct(r.dsp, 65, 5, "DSP");
    near_pct(r.ff, 39159, 5, "FF");
    near_pct(r.lut, 37070, 5, "LUT");
    double lut = 0, ff = 0, dsp = 0;
    for (const auto& m : r.modules) {
        EXPECT_GT(m.lut, 0) << m.name;
        lut += m.lut, ff += m.ff, dsp += m.dsp;
    }
    EXPECT_DOUBLE_EQ(lut, r.lut);
    EXPECT_DOUBLE_EQ(ff, r.ff);
    EXPECT_DOUBLE_EQ(dsp, r.dsp);
}

TEST(Resources, GrowWithBlocksDisparitiesWindowWidth) {
    const Resources base = estimate({"sgm.blocks=4"});
    const Resources more = estimate({"sgm.blocks=5"});
    EXPECT_GT(more.lut, base.lut);
    EXPECT_GT(more.ff, base.ff);
    EXPECT_GT(more.dsp, base.dsp);
    EXPECT_GT(more.bram36, base.bram36);
    const Resources d64 = estimate({"sgm.disparities=64"});
    EXPECT_LT(d64.lut, more.lut);
    EXPECT_LT(d64.ff, more.ff);
    EXPECT_LE(d64.bram36, more.bram36);
    const Resources w5 = estimate({"sgm.window=5"});
    EXPECT_LT(w5.lut, more.lut);
    EXPECT_LT(w5.ff, more.ff);
    const Resources narrow = estimate({"image.width=320", "image.height=240"});
    EXPECT_LT(narrow.lut, more.lut);
    EXPECT_LT(narrow.bram36, more.bram36);
    // the per-block increment is the SGM block's own estimate
    double sgm_lut = 0;
    for (const auto& m : more.modules)
        if (m.kind == "sgm") sgm_lut = m.lut;
    EXPECT_NEAR(more.lut - base.lut, sgm_lut + 550 + 60, 1e-6);  // + one SmartConnect SI + one GP0 slave
}

TEST(Resources, InfeasibleBlockCountNamesTheResource) {
    const Resources r = estimate({"sgm.blocks=6"});
    EXPECT_FALSE(r.feasible);
    EXPECT_NE(r.reason.find("BRAM"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("xc7z020"), std::string::npos) << r.reason;
    // the run refuses it before simulating, with the reason
    RunRequest req;
    req.sets = {"sgm.blocks=6"};
    req.frames = 2;
    req.quiet = true;
    try {
        run_platform(req);
        FAIL() << "an infeasible design ran";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("does not fit"), std::string::npos) << msg;
        EXPECT_NE(msg.find("BRAM"), std::string::npos) << msg;
    }
}

TEST(Resources, LutOverCapacityIsReported) {
    // wide windows and many disparities on the big device: BRAM fits, check the
    // reason lists whichever resources are over and only those
    const Resources r = estimate({"sgm.blocks=64", "firmware.wait=poll", "image.width=64", "image.height=480",
                                  "sgm.disparities=256", "sgm.window=9"}, SVP_PLATFORM_DIR "/zc706.yml");
    EXPECT_EQ(r.feasible, r.reason.empty());
    EXPECT_EQ(r.lut > r.device.lut, r.reason.find("LUT") != std::string::npos) << r.reason;
    EXPECT_EQ(r.ff > r.device.ff, r.reason.find("FF") != std::string::npos) << r.reason;
    EXPECT_EQ(r.bram36 > r.device.bram36, r.reason.find("BRAM") != std::string::npos) << r.reason;
}

TEST(Power, DefaultRunMatchesPaper) {
    RunRequest req;
    req.frames = 2;
    req.quiet = true;
    const nlohmann::json r = run_platform(req);
    const auto& p = r["power_w"];
    near_pct(p["pl"].get<double>(), 0.72, 10, "PL W");
    near_pct(p["ps"].get<double>(), 1.68, 10, "PS+camera W");
    near_pct(p["total"].get<double>(), 2.4, 10, "total W");
    EXPECT_NEAR(p["pl"].get<double>(), p["pl_static"].get<double>() + p["pl_dynamic"].get<double>(), 1e-9);
    EXPECT_NEAR(p["total"].get<double>(), p["pl"].get<double>() + p["ps"].get<double>(), 1e-9);
    EXPECT_NE(p["model"].get<std::string>().find("activity-based"), std::string::npos);
    const double fps = r["fps"].get<double>();
    ASSERT_GT(fps, 0);
    EXPECT_NEAR(p["energy_per_frame_mj"].get<double>(), p["total"].get<double>() / fps * 1e3, 1e-6);
}

TEST(Power, HalfClockHalvesPlDynamic) {
    RunRequest req;
    req.sets = {"pl.clock_mhz=50", "image.width=320", "image.height=240"};
    req.frames = 2;
    req.quiet = true;
    const nlohmann::json r = run_platform(req);
    const PlatformConfig cfg = load_platform("", req.sets);
    const Resources res = estimate_resources(cfg);
    const PowerModel pm = load_power_model();
    // activities as the report's blocks give them (busy %), the SmartConnect's from power_w
    std::map<std::string, double> act;
    for (const auto& b : r["blocks"]) {
        std::string n = b["name"].get<std::string>();  // "soc.SGM_GreyCost_0": the SystemC path
        n = n.substr(n.rfind('.') + 1);
        act[n] = b["busy_pct"].get<double>() / 100.0;
    }
    for (const auto& m : r["power_w"]["modules"])
        if (m["name"] == "smartconnect") act["smartconnect"] = m["activity"].get<double>();
    double sgm_busy = 0;
    for (const auto& m : res.modules)
        if (m.kind == "sgm") sgm_busy = std::max(sgm_busy, act[m.name]);
    EXPECT_GT(sgm_busy, 0.3);  // the blocks did work (their busy fraction sets the activity)
    const double at100 = expected_pl_dynamic(pm, res, 100, act);
    const double got = r["power_w"]["pl_dynamic"].get<double>();
    near_pct(got, 0.5 * at100, 15, "PL dynamic at 50 MHz vs half the 100 MHz formula");
    near_pct(got, expected_pl_dynamic(pm, res, 50, act), 1, "PL dynamic vs the formula at 50 MHz");
}
