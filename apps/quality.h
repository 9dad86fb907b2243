#pragma once
// Depth quality of a design point's arithmetic (issue 13): `run --quality SET`
// and `sweep --quality SET` score the golden model of the point's sgm.* keys
// on an evaluation set. Computed, never stored: the columns quality.rmse,
// quality.bad1, quality.bad5 and quality.invalid_pct are the mean over the
// set's pairs of what `stereo-vp eval --valid-only --x-min D` prints for each.
//
// The protocol, the same for every set (the one `stereo-vp accuracy` finds
// closest to the paper's table: x >= D, invalid pixels left out of RMSE and
// bad-T but counted in invalid_pct, every pixel of known ground truth):
//   rmse        sqrt(mean (d - gt)^2) over valid pixels with gt > 0 and x >= D
//   bad1, bad5  percent of those with |d - gt| > 1 (> 5)
//   invalid_pct percent of the pixels with gt > 0 and x >= D where d = 0
// Sets:
//   builtin     the built-in scene at the point's image size and D, against its
//               exact ground truth as run writes it (builtin_gt_x256.png: 1/256 px)
//   middlebury  the five Middlebury scenes of SHARED/reference/middlebury, as the
//               authors fed them to the board (grey, resized to the point's image
//               size), ground truth scaled to that width (`stereo-vp accuracy`)
//   DIR         a folder of NAME_left.png, NAME_right.png, NAME_gt.png triples
//               (8- or 16-bit ground truth, 0 = unknown, gt / --quality-gt-scale =
//               disparity in pixels), matched at their own size
#include <filesystem>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

namespace CLI {
class App;
}

namespace svp {

struct QualitySet {
    std::string spec;  // as given: builtin, middlebury or a folder
    enum class Kind { Builtin, Middlebury, Folder } kind = Kind::Builtin;
    std::filesystem::path dir;  // middlebury: SHARED/reference/middlebury; folder: the folder
    struct Triple {
        std::string name, left, right, gt;
    };
    std::vector<Triple> pairs;  // folder
    double gt_scale = 1;        // folder
    // What identifies the set's content in a cache (kind, files with sizes and times).
    std::string identity;
};

// Checks the set before anything runs (an empty folder, a pair without ground
// truth, a missing reference folder are refused in one line).
QualitySet load_quality_set(const std::string& spec, const std::string& shared, double gt_scale);

// The arithmetic a resolved configuration (flat key -> text) gives the golden
// model: its sgm.* keys, plus the image size where the set uses it. Points
// with the same key have the same quality.
std::string arithmetic_key(const QualitySet& set, const nlohmann::json& config);

// {rmse, bad1, bad5, invalid_pct, set, pairs, per_pair: [...]} for that arithmetic.
nlohmann::json compute_quality(const QualitySet& set, const nlohmann::json& config, unsigned threads);

// --quality SET, --quality-gt-scale S and --shared DIR on a subcommand (run,
// sweep, explore: the same options, the same meaning); `scored` says what gets
// the quality.* figures there ("the report", "every point", "every design").
void add_quality_options(CLI::App* cmd, std::string& set, double& gt_scale, std::string& shared, const std::string& scored);

}  // namespace svp
