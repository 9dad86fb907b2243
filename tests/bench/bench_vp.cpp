// Speed benchmarks (Google Benchmark): `make bench`, or build/tests/bench/svp_bench.
// BM_Run5Blocks times the default 5-block Zedboard run per simulated frame
// and reports simulated frames per wall-clock second. SystemC elaborates
// once per process, so each iteration simulates in a forked child; the
// child's own wall time for the simulation alone is reported as well.
#include <benchmark/benchmark.h>
#include <chrono>
#include "../vp/child.h"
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
BENCHMARK(BM_Run5Blocks)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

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
    for (auto _ : state) benchmark::DoNotOptimize(svp::remap_fixed(s.left, m));
}
BENCHMARK(BM_RemapFrame)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
