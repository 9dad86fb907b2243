// Resource (LUT/FF/DSP/BRAM) and activity-based power models (issue 4).
// At most one simulation per TEST: gtest_discover_tests gives each TEST its
// own process, and SystemC allows one elaboration per process.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>
#include "elab/power.h"
#include "elab/resources.h"
#include "apps/run.h"
#include "elab/soc.h"
#include "svp/golden/error.h"
#include "util/install_paths.h"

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

// The median filter (a registered IP kind) adds its module: its BRAM18 are
// worked out by hand from its memories: window-1 line buffers of one 640-byte
// row each (5120 bits: one RAMB18 each) and the two 512 x 32 m_axi buffers
// (16 Kib: one RAMB18 each); plus one SmartConnect SI and one GP0 slave.
TEST(Resources, MedianFilterLineBuffersAndTerms) {
    const Resources base = estimate({});
    const Resources m3 = estimate({"median.count=1", "median.window=3"});
    const Resources m5 = estimate({"median.count=1", "median.window=5"});
    EXPECT_EQ(m3.bram18 - base.bram18, 2 + 2);
    EXPECT_EQ(m5.bram18 - base.bram18, 4 + 2);
    const ModuleResources* med = nullptr;
    for (const auto& m : m3.modules)
        if (m.name == "median_filter_0") med = &m;
    ASSERT_NE(med, nullptr);
    EXPECT_EQ(med->kind, "median");
    // resource_model.yml's median terms: 250 + 1100 + 19 x 12 + 10 x 10 (addr_bits = ceil(log2 640))
    EXPECT_NEAR(med->lut, 250 + 1100 + 19 * 12 + 10 * 10, 1e-9);
    EXPECT_NEAR(m3.lut - base.lut, med->lut + 550 + 60, 1e-6);
    EXPECT_GT(m5.lut, m3.lut);  // the median-of-25 network: 99 compare-exchanges
}

TEST(Resources, MedianFilterRefusals) {
    EXPECT_THROW(estimate({"median.count=1", "median.window=4"}), Error);
    EXPECT_THROW(estimate({"median.count=1", "pipelines.count=2"}), Error);
    EXPECT_THROW(estimate({"median.count=1", "median.master=nowhere"}), Error);
}

// A per-instance override (issue 22 item 1: sgm.3.window=5) changes that block
// alone: SGM_GreyCost_3's memories and terms are those of a window-5 block,
// every other module keeps the window-7 figures, and an instance the design
// lacks is refused in one line.
TEST(Resources, PerInstanceOverrideChangesOnlyThatBlock) {
    const Resources base = estimate({});
    const Resources one = estimate({"sgm.3.window=5"});
    const Resources all5 = estimate({"sgm.window=5"});
    ASSERT_EQ(one.modules.size(), base.modules.size());
    int changed = 0;
    for (size_t i = 0; i < one.modules.size(); ++i) {
        const ModuleResources &o = one.modules[i], &b = base.modules[i], &f = all5.modules[i];
        ASSERT_EQ(o.name, b.name);
        const ModuleResources& want = o.name == "SGM_GreyCost_3" ? f : b;
        EXPECT_EQ(o.bram18, want.bram18) << o.name;
        EXPECT_DOUBLE_EQ(o.lut, want.lut) << o.name;
        EXPECT_DOUBLE_EQ(o.ff, want.ff) << o.name;
        changed += o.lut != b.lut || o.bram18 != b.bram18;
    }
    EXPECT_EQ(changed, 1);  // the window-5 block is smaller (fewer census comparators, narrower line buffers)
    EXPECT_LT(one.lut, base.lut);
    // one line naming the key and the instances there are
    try {
        estimate({"sgm.5.window=5"});
        ADD_FAILURE() << "sgm.5.window accepted with 5 blocks";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("sgm.5.window"), std::string::npos) << m;
        EXPECT_NE(m.find("instances 0..4"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    EXPECT_NO_THROW(estimate({"sgm.blocks=6", "sgm.5.window=5"}));
    EXPECT_THROW(estimate({"sgm.3.window=4"}), Error);    // the key's own checks (odd)
    EXPECT_THROW(estimate({"sgm.3.blocks=2"}), Error);    // the count is the kind's
    EXPECT_THROW(estimate({"sgm.3.nonsense=2"}), Error);  // not a key of the kind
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
                                  "sgm.disparities=256", "sgm.window=9"}, svp::source_dir() + "/platform/zc706.yml");
    EXPECT_EQ(r.feasible, r.reason.empty());
    EXPECT_EQ(r.lut > r.device.lut, r.reason.find("LUT") != std::string::npos) << r.reason;
    EXPECT_EQ(r.ff > r.device.ff, r.reason.find("FF") != std::string::npos) << r.reason;
    EXPECT_EQ(r.bram36 > r.device.bram36, r.reason.find("BRAM") != std::string::npos) << r.reason;
}

namespace {
const ModuleResources& sgm0(const Resources& r) {
    for (const auto& m : r.modules)
        if (m.name == "SGM_GreyCost_0") return m;
    throw Error("no SGM_GreyCost_0");
}
const OnChipMemory* memory(const ModuleResources& m, const std::string& name) {
    for (const auto& x : m.memories)
        if (x.name == name) return &x;
    return nullptr;
}
}  // namespace

// sgm.cost_bits: the stored vectors are D x B bits wide, so one SGM block's
// BRAM18 falls with B; its cost_row takes what SPEC 11's estimate says for
// W = 640 words of 92 x B bits: ceil(92 B / 18) x ceil(640 / 1024) RAMB18.
TEST(Resources, CostBitsShrinkTheSgmBlock) {
    uint64_t prev_bram = UINT64_MAX;
    double prev_lut = 1e18, prev_ff = 1e18;
    for (int b = 8; b >= 5; --b) {
        SCOPED_TRACE("sgm.cost_bits=" + std::to_string(b));
        const Resources r = estimate({"sgm.cost_bits=" + std::to_string(b)});
        const ModuleResources& m = sgm0(r);
        const OnChipMemory* row = memory(m, "cost_row");
        ASSERT_NE(row, nullptr);
        EXPECT_EQ(row->depth, 640u);
        EXPECT_EQ(row->width, 92u * b);
        EXPECT_EQ(memory(m, "min_row")->width, uint32_t(b));
        EXPECT_EQ(memory(m, "cost_left")->depth, 92u);
        EXPECT_EQ(memory(m, "cost_left")->width, uint32_t(b));
        EXPECT_EQ(bram18_for(*row), uint64_t((92 * b + 17) / 18));
        EXPECT_EQ(m.bram18, bram18_total(m.memories));  // from the geometry, nothing else
        EXPECT_LT(m.bram18, prev_bram);
        EXPECT_LT(m.lut, prev_lut);
        EXPECT_LT(m.ff, prev_ff);
        std::printf("cost_bits %d: SGM block %llu BRAM18 (cost_row %llu), LUT %.0f, FF %.0f; design %.1f BRAM36\n", b,
                    (unsigned long long)m.bram18, (unsigned long long)bram18_for(*row), m.lut, m.ff, r.bram36);
        prev_bram = m.bram18;
        prev_lut = m.lut;
        prev_ff = m.ff;
    }
    // the default is the SPEC's design, unchanged
    EXPECT_EQ(sgm0(estimate({"sgm.cost_bits=8"})).bram18, sgm0(estimate({})).bram18);
}

// sgm.paths: one transition unit per selected path (LUT/FF fall with every
// path dropped); the row above (cost_row, min_row) is needed while any of
// tl, t, tr is selected, and only then (sgm_timing.h: the paper's single
// storage is one row for all paths).
TEST(Resources, PathsShrinkLogicAndRowStorage) {
    const ModuleResources all = sgm0(estimate({}));
    const uint64_t row_bram = bram18_for(*memory(all, "cost_row")) + bram18_for(*memory(all, "min_row"));
    const char* names[4] = {"l", "tl", "t", "tr"};
    std::map<unsigned, ModuleResources> by_set;
    for (unsigned set = 1; set <= 15; ++set) {
        std::string v;
        for (int n = 0; n < 4; ++n)
            if (set & (1u << n)) v += (v.empty() ? "" : "+") + std::string(names[n]);
        SCOPED_TRACE("sgm.paths=" + v);
        const ModuleResources m = sgm0(estimate({"sgm.paths=" + v}));
        const bool top = set & 0xE;
        EXPECT_EQ(memory(m, "cost_row") != nullptr, top);
        EXPECT_EQ(m.bram18, top ? all.bram18 : all.bram18 - row_bram);
        EXPECT_EQ(m.bram18, bram18_total(m.memories));
        if (set != 15) {
            EXPECT_LT(m.lut, all.lut);
        }
        by_set[set] = m;
    }
    EXPECT_EQ(by_set[15].lut, all.lut);
    // a subset costs less logic than any of its supersets
    for (unsigned a = 1; a <= 15; ++a)
        for (unsigned b = 1; b <= 15; ++b)
            if (a != b && (a & b) == a) {
                EXPECT_LT(by_set[a].lut, by_set[b].lut) << a << " in " << b;
            }
    EXPECT_LT(by_set[1].bram18, all.bram18);  // left alone: no row above at all
    std::printf("paths l: %llu BRAM18, l+t: %llu, all four: %llu; LUT %.0f / %.0f / %.0f\n",
                (unsigned long long)by_set[1].bram18, (unsigned long long)by_set[5].bram18,
                (unsigned long long)all.bram18, by_set[1].lut, by_set[5].lut, all.lut);
}

// The architect's question: how many SGM blocks fit the Zedboard with 6-bit
// costs? Every point's verdict is the model's: feasible exactly when each
// resource is within the device's capacity; the README's answer (6 fit, 7 do
// not) is then checked, and `run` refuses the first block count that does not
// fit, as it refuses any over-capacity design.
TEST(Resources, SixBitCostsOnTheZedboard) {
    int fit = 0;
    for (int n = 5; n <= 8; ++n) {
        const Resources r = estimate({"sgm.cost_bits=6", "sgm.blocks=" + std::to_string(n)});
        const bool within = r.bram36 <= r.device.bram36 && r.lut <= r.device.lut && r.ff <= r.device.ff &&
                            r.dsp <= r.device.dsp;
        EXPECT_EQ(r.feasible, within) << n << " blocks: " << r.reason;
        if (r.feasible) fit = n;
        std::printf("6-bit costs, %d blocks: BRAM %.1f of %.0f BRAM36, LUT %.0f of %.0f: %s\n", n, r.bram36,
                    r.device.bram36, r.lut, r.device.lut, r.feasible ? "fits" : r.reason.c_str());
    }
    // more blocks never fit where fewer do not: the largest that fits, then none
    for (int n = fit + 1; n <= 8; ++n)
        EXPECT_FALSE(estimate({"sgm.cost_bits=6", "sgm.blocks=" + std::to_string(n)}).feasible) << n;
    EXPECT_EQ(fit, 6) << "the README's answer (6 blocks fit, 7 do not) no longer holds";
    // at 8 bits (the SPEC) the sixth block does not fit: 6 bits buy one block
    EXPECT_FALSE(estimate({"sgm.blocks=6"}).feasible);
    RunRequest req;
    req.sets = {"sgm.cost_bits=6", "sgm.blocks=" + std::to_string(fit + 1)};
    req.frames = 1;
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
    // activities as the report's throughput gives them (each stage's busy % at the
    // design's rate), the SmartConnect's from power_w
    std::map<std::string, double> act;
    for (const auto& b : r["throughput"]["stages"])
        act[b["stage"].get<std::string>()] = std::min(1.0, b["busy_pct"].get<double>() / 100.0);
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
