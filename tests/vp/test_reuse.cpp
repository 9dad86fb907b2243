// The SGM blocks and the remaps reuse the output of an earlier run whose input
// is byte-identical (sgm_block.h, remap_hls.h): with raw frames that change,
// repeat and change back, every disparity frame must still equal the golden
// model on the camera frame it came from, computed here with a plain
// transcription of the board's remap arithmetic on the maps the remap
// hardware decoded (independent of the remap model) and svp::sgm_disparity.
#include <gtest/gtest.h>
#include <filesystem>
#include <set>
#include <opencv2/imgproc.hpp>
#include "child.h"
#include "plain_board_remap.h"
#include "svp/golden/image_io.h"
#include "svp/golden/remap.h"
#include "svp/golden/scene.h"
#include "svp/golden/sgm.h"

namespace fs = std::filesystem;
using nlohmann::json;

TEST(BitExact, RawSequenceWithRepeatedAndChangingFrames) {
    const fs::path dir = fs::temp_directory_path() / ("svp_vp_reuse_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // camera frames: scene A, A, B, A (B: another seed), raw and distorted
    const int seeds[] = {1, 1, 2, 1};
    const std::string calib = (dir / "calib.yml").string();
    std::vector<std::pair<cv::Mat, cv::Mat>> raws;
    for (int i = 0; i < 4; ++i) {
        svp::SceneOptions o = svp::builtin_scene_options(320, 240, 64);
        o.seed = uint32_t(seeds[i]);
        const svp::RawScene r = svp::make_raw_scene(svp::make_scene(o), calib);  // the same camera each time
        raws.push_back({r.left_raw, r.right_raw});
        char n[64];
        std::snprintf(n, sizeof n, "l_%04d.png", i);
        svp::write_image((dir / n).string(), r.left_raw);
        std::snprintf(n, sizeof n, "r_%04d.png", i);
        svp::write_image((dir / n).string(), r.right_raw);
    }
    svp::RunRequest req;
    req.left = (dir / "l_%04d.png").string();
    req.right = (dir / "r_%04d.png").string();
    req.calib = calib;
    req.sets = {"image.width=320", "image.height=240", "sgm.disparities=64", "camera.fps=10"};
    req.frames = 4;
    req.out = (dir / "out").string();
    const json r = svp::test::run_child(req);
    ASSERT_TRUE(r["ok"].get<bool>()) << r.dump();
    const json& rep = r["report"];
    svp::FixedMap maps[2] = {svp::load_map(req.out + "/remap_left_map.yml"), svp::load_map(req.out + "/remap_right_map.yml")};
    svp::SgmConfig cfg;
    cfg.width = 320;
    cfg.height = 240;
    cfg.disparities = 64;
    std::set<int> seeds_seen;
    for (const json& f : rep["frame_detail"]) {
        const int64_t seq = f["camera_seq"].get<int64_t>();
        ASSERT_GE(seq, 1);
        const auto& raw = raws[std::min<size_t>(size_t(seq - 1), raws.size() - 1)];
        seeds_seen.insert(seeds[std::min<size_t>(size_t(seq - 1), raws.size() - 1)]);
        cv::Mat rl, rr;
        // (the remap IPs' board arithmetic, plainly: tests/vp/plain_board_remap.h)
        rl = svp::test::plain_board_remap(raw.first, maps[0]);
        rr = svp::test::plain_board_remap(raw.second, maps[1]);
        char n[64];
        std::snprintf(n, sizeof n, "/disparity_%04d.png", f["index"].get<int>());
        const cv::Mat got = svp::read_unchanged(req.out + n);
        EXPECT_EQ(cv::countNonZero(got != svp::sgm_disparity(rl, rr, cfg)), 0) << "frame " << f["index"] << " (camera frame " << seq << ")";
    }
    EXPECT_EQ(seeds_seen.size(), 2u) << "both scenes should reach the matcher";
    fs::remove_all(dir);
}
