// Speed benchmarks (Google Benchmark): `make bench`, or build/tests/bench/svp_bench.
// BM_Run5Blocks times the default 5-block Zedboard run per simulated frame
// and reports simulated frames per wall-clock second. SystemC elaborates
// once per process, so each iteration simulates in a forked child; the
// child's own wall time for the simulation alone is reported as well.
// The built-in scene is static, so the SGM blocks compute its first frame
// and reuse the output after (sgm_block.h); BM_Run5BlocksChangingFrames feeds
// two alternating scenes (raw frames + calibration, the same board) so every
// frame is computed: the difference is the golden kernel's share.
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <queue>
#include <random>
#include <unistd.h>
#include "../vp/child.h"
#include "apps/sweep/internal.h"
#include "elab/soc.h"
#include "svp/golden/image_io.h"
#include "svp/vp/link.h"
#include "tests/plain_link.h"
#include "svp/golden/remap.h"
#include "svp/golden/scene.h"
#include "svp/golden/sgm.h"

static void BM_Run5Blocks(benchmark::State& state) {
    const int frames = int(state.range(0));
    double sim_wall = 0, sim_frames = 0;
    for (auto _ : state) {
        svp::RunRequest req;
        req.frames = frames;
        const nlohmann::json r = svp::test::run_child(req);
        if (!r["ok"].get<bool>()) {
            state.SkipWithError(r["error"].get<std::string>().c_str());
            return;
        }
        sim_wall += r["report"]["sim"]["wall_s"].get<double>();
        sim_frames += r["report"]["frames"].get<double>();
    }
    state.counters["frames_per_wall_s"] = benchmark::Counter(double(frames) * state.iterations(), benchmark::Counter::kIsRate);
    state.counters["sim_only_frames_per_wall_s"] = sim_frames / sim_wall;
}
BENCHMARK(BM_Run5Blocks)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// Two built-in scenes (seeds 1 and 2) as raw frames alternating in an image
// sequence, with the calibration that rectifies them: the default board, but
// no frame repeats the one before.
static void BM_Run5BlocksChangingFrames(benchmark::State& state) {
    const int frames = int(state.range(0));
    char tmpl[] = "/tmp/svp_bench_seq_XXXXXX";
    if (!mkdtemp(tmpl)) {
        state.SkipWithError("mkdtemp failed");
        return;
    }
    const std::filesystem::path dir = tmpl;
    std::string calib;
    for (int k = 0; k < 2; ++k) {
        svp::SceneOptions o = svp::builtin_scene_options(640, 480, 92);
        o.seed = uint32_t(k + 1);
        const svp::Scene sc = svp::make_scene(o);
        calib = (dir / "calib.yml").string();
        const svp::RawScene raw = svp::make_raw_scene(sc, calib);  // (the same camera for both)
        for (int i = k; i < frames; i += 2) {
            char l[32], r[32];
            std::snprintf(l, sizeof l, "left_%04d.png", i);
            std::snprintf(r, sizeof r, "right_%04d.png", i);
            svp::write_image((dir / l).string(), raw.left_raw);
            svp::write_image((dir / r).string(), raw.right_raw);
        }
    }
    double sim_wall = 0, sim_frames = 0;
    for (auto _ : state) {
        svp::RunRequest req;
        req.frames = frames;
        req.left = (dir / "left_%04d.png").string();
        req.right = (dir / "right_%04d.png").string();
        req.calib = calib;
        const nlohmann::json r = svp::test::run_child(req);
        if (!r["ok"].get<bool>()) {
            state.SkipWithError(r["error"].get<std::string>().c_str());
            break;
        }
        sim_wall += r["report"]["sim"]["wall_s"].get<double>();
        sim_frames += r["report"]["frames"].get<double>();
    }
    std::filesystem::remove_all(dir);
    state.counters["frames_per_wall_s"] = benchmark::Counter(double(frames) * state.iterations(), benchmark::Counter::kIsRate);
    if (sim_wall > 0) state.counters["sim_only_frames_per_wall_s"] = sim_frames / sim_wall;
}
BENCHMARK(BM_Run5BlocksChangingFrames)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

static void BM_GoldenFrame(benchmark::State& state) {
    const svp::Scene s = svp::make_scene();
    svp::SgmConfig cfg;
    for (auto _ : state) benchmark::DoNotOptimize(svp::sgm_disparity(s.left, s.right, cfg, unsigned(state.range(0))));
    state.counters["frames_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GoldenFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_RemapFrame(benchmark::State& state) {
    const svp::Scene s = svp::make_scene();
    cv::Mat mx(480, 640, CV_32FC1), my(480, 640, CV_32FC1);
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 640; ++x) {
            mx.at<float>(y, x) = x * 0.97f + 3.3f;
            my.at<float>(y, x) = y * 1.01f - 1.7f;
        }
    const svp::FixedMap m = svp::fixed_from_float(mx, my);
    for (auto _ : state) benchmark::DoNotOptimize(svp::remap_fixed(s.left, m, svp::RemapArithmetic::board));
}
BENCHMARK(BM_RemapFrame)->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------- the calendar alone
// The bookings of one simulated frame (100 ms) of the default board on its two
// shared links (SmartConnect data path, DDR bus), in the pattern the models
// make them: 5 SGM blocks (per input row two dependent 640-beat reads in 40
// pieces spread over the row's compute, one posted 640-beat write), 2 remaps
// (map burst, 1280 scattered reads in 64 pieces over the pixel loop, row
// write), VGA line fetches every 31.8 us. Each request reaches the link up to
// one 10 us quantum ahead of the kernel. The same list is replayed on the flat
// calendar and on the plain std::map one (tests/plain_link.h).
namespace {

struct Booking {
    int link;  // 0 SmartConnect, 1 DDR
    uint64_t now, arrival, occupy, span;
    int chunks;
    bool catch_up;
};

std::vector<Booking> frame_bookings() {
    const uint64_t ns = 1000, cyc = 10 * ns;  // ps; 100 MHz
    struct Master {
        uint64_t t;
        int kind, index;
    };
    auto later = [](const Master& a, const Master& b) { return a.t > b.t; };
    std::priority_queue<Master, std::vector<Master>, decltype(later)> q(later);
    for (int k = 0; k < 5; ++k) q.push({uint64_t(k) * 3 * ns, 0, k});
    for (int k = 0; k < 2; ++k) q.push({uint64_t(k) * 5 * ns, 1, k});
    q.push({0, 2, 0});
    std::mt19937_64 rng(7);
    std::vector<Booking> out;
    uint64_t now = 0;
    const uint64_t end = 100'000'000 * ns;  // 100 ms
    auto book = [&](uint64_t t, uint64_t occ_ic, uint64_t occ_ddr, uint64_t span_ic, uint64_t span_ddr, int chunks,
                    bool cu) {
        out.push_back({0, now, t, occ_ic, span_ic, chunks, cu});
        out.push_back({1, now, t + 12 * cyc, occ_ddr, span_ddr, chunks, cu});
    };
    while (!q.empty()) {
        Master m = q.top();
        q.pop();
        if (m.t > end) continue;
        const uint64_t behind = rng() % (10'000 * ns);  // the kernel lags the master by up to a quantum
        now = std::max(now, m.t > behind ? m.t - behind : 0);
        const uint64_t beat_ddr = 10 * ns;  // one BL8 single access at 75 %
        if (m.kind == 0) {  // SGM block: one input row
            const uint64_t compute = 640 * 117 * cyc;
            for (int port = 0; port < 2; ++port)
                book(m.t, 640 * cyc, 640 * beat_ddr, 12 * cyc * 640 + compute, 210 * ns * 640 + compute, 40, false);
            book(m.t + compute, 640 * cyc, 640 * beat_ddr, compute, compute, 40, true);
            m.t += 640 * 150 * cyc;
        } else if (m.kind == 1) {  // remap: one output row
            const uint64_t loop = 640 * 8 * cyc;
            book(m.t, 320 * cyc, 2560 * 1000 / 3838, 0, 0, 20, true);
            book(m.t + 50 * cyc, 1280 * cyc, 1280 * beat_ddr, loop, loop, 64, true);
            book(m.t + loop, 80 * cyc, 640 * 1000 / 3838, 0, 0, 5, true);
            m.t += loop + 400 * cyc;
        } else {  // VGA: one line
            book(m.t, 80 * cyc, 640 * 1000 / 3838, 0, 0, 5, true);
            m.t += 31'778 * ns;
        }
        q.push(m);
    }
    return out;
}

template <typename Link, typename Book>
void replay_frame(benchmark::State& state, Book book) {
    static const std::vector<Booking> bookings = frame_bookings();
    using sc_core::sc_time;
    double held = 0;  // intervals held, averaged over the bookings (outside the timing)
    {
        Link links[2];
        for (const Booking& b : bookings) {
            book(links[b.link], sc_time::from_value(b.now), sc_time::from_value(b.arrival), sc_time::from_value(b.occupy),
                 sc_time::from_value(b.span), b.chunks, b.catch_up);
            held += double(links[b.link].intervals());
        }
    }
    uint64_t pieces = 0;
    for (auto _ : state) {
        Link links[2];
        for (const Booking& b : bookings)
            benchmark::DoNotOptimize(book(links[b.link], sc_time::from_value(b.now), sc_time::from_value(b.arrival),
                                          sc_time::from_value(b.occupy), sc_time::from_value(b.span), b.chunks,
                                          b.catch_up));
        for (const Booking& b : bookings) pieces += uint64_t(b.chunks);
    }
    state.counters["pieces_per_s"] = benchmark::Counter(double(pieces), benchmark::Counter::kIsRate);
    state.counters["time_per_piece"] =
        benchmark::Counter(double(pieces), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["bookings"] = double(bookings.size());
    state.counters["intervals_held"] = held / double(bookings.size());
}

}  // namespace

// The model's calendar (svp/vp/link.h: flat array, one splice per transaction)
static void BM_CalendarFrame(benchmark::State& state) {
    replay_frame<svp::SharedLink>(state, [](svp::SharedLink& l, auto... a) { return l.book_spread_at(a...); });
}
BENCHMARK(BM_CalendarFrame)->Unit(benchmark::kMillisecond);

// The plain std::map calendar (the model's until this version), same bookings
static void BM_CalendarFramePlainMap(benchmark::State& state) {
    replay_frame<svp::test::PlainLink>(state, [](svp::test::PlainLink& l, auto... a) { return l.book_spread(a...); });
}
BENCHMARK(BM_CalendarFramePlainMap)->Unit(benchmark::kMillisecond);

// A sweep's grid before anything runs: expand (every point's identity,
// validated: what the sweep's parent and each Slurm task do) and one point's
// elaboration (placement, checks, resource estimate), now made once per
// point that runs, in the parent, and shared with the point's forked child
// (issue 22 item 3; before, expand elaborated every point of the grid and
// the child elaborated its point again).
static void BM_SweepExpand(benchmark::State& state) {
    svp::SweepRequest req;
    std::vector<std::string> p1, p2, mhz;
    for (int i = 1; i <= 10; ++i) p1.push_back(std::to_string(i)), p2.push_back(std::to_string(10 * i));
    for (int i = 0; i < int(state.range(0)) / 100; ++i) mhz.push_back(std::to_string(50 + i));
    const std::vector<svp::sweep_impl::Axis> axes{{"sgm.p1", p1}, {"sgm.p2", p2}, {"pl.clock_mhz", mhz}};
    const svp::PlatformConfig base = svp::sweep_impl::base_config(req);
    for (auto _ : state) benchmark::DoNotOptimize(svp::sweep_impl::expand(req, base, axes).size());
    state.counters["points"] = double(p1.size() * p2.size() * mhz.size());
}
BENCHMARK(BM_SweepExpand)->Arg(1000)->Unit(benchmark::kMillisecond);

static void BM_ElaboratePoint(benchmark::State& state) {
    svp::SweepRequest req;
    const std::vector<svp::sweep_impl::Axis> axes{{"sgm.blocks", {"3"}}};
    const svp::PlatformConfig base = svp::sweep_impl::base_config(req);
    for (auto _ : state) {
        svp::sweep_impl::Point p = svp::sweep_impl::make_point(req, base, axes, 0);
        svp::sweep_impl::elaborate_point(base, axes, p);
        benchmark::DoNotOptimize(p.res.bram36);
    }
}
BENCHMARK(BM_ElaboratePoint)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
