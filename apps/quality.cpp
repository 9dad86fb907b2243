#include "apps/quality.h"
#include "util/install_paths.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include "apps/match.h"
#include "apps/reference_data.h"
#include "elab/ip_kind.h"
#include "svp/golden/config.h"
#include "svp/golden/disparity.h"
#include "svp/golden/error.h"
#include "svp/golden/eval.h"
#include "svp/golden/image_io.h"
#include "svp/golden/scene.h"

namespace svp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string text_of(const json& config, const std::string& key) {
    if (!config.contains(key)) throw Error("quality: the configuration has no " + key);
    const json& v = config.at(key);
    return v.is_string() ? v.get<std::string>() : v.dump();
}

int int_of(const json& config, const std::string& key) { return parse_int(text_of(config, key), key); }

// The sgm.* KEY=VALUE list of a resolved configuration (every key of the golden
// model's registry but the image size, which comes from the pair).
std::vector<std::string> sgm_sets(const json& config) {
    std::vector<std::string> sets;
    for (const KeySpec& k : SgmConfig::params().specs()) {
        if (k.key.rfind("image.", 0) == 0) continue;
        if (config.contains(k.key)) sets.push_back(k.key + "=" + text_of(config, k.key));
    }
    return sets;
}

// The registered disparity filters a configuration has (elab/ip_kind.h), in
// registration order: the frame the design shows is theirs.
std::vector<const IpKind*> filters_of(const json& config) {
    std::vector<const IpKind*> out;
    for (const IpKind* k : ip_kinds())
        if (k->role == "disparity_filter" && config.contains(k->prefix + ".count") && int_of(config, k->prefix + ".count") > 0)
            out.push_back(k);
    return out;
}

struct Pair {
    std::string name;
    cv::Mat left, right, gt;  // gt: stored units, 0 = unknown
    double gt_scale = 1;      // stored / gt_scale = disparity in pixels at this size
};

// The loaded pairs of a set at a size (middlebury and builtin depend on it), kept for the process.
std::vector<Pair> pairs_of(const QualitySet& set, const json& config) {
    static std::mutex mu;
    static std::map<std::string, std::vector<Pair>> cache;
    const int w = int_of(config, "image.width"), h = int_of(config, "image.height");
    std::string key = set.identity;
    if (set.kind == QualitySet::Kind::Builtin) key += " " + std::to_string(w) + "x" + std::to_string(h) + " D" + text_of(config, "sgm.disparities");
    if (set.kind == QualitySet::Kind::Middlebury) key += " " + std::to_string(w) + "x" + std::to_string(h);
    std::lock_guard<std::mutex> lock(mu);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    std::vector<Pair> out;
    if (set.kind == QualitySet::Kind::Builtin) {
        const Scene s = make_scene_shared(builtin_scene_options(w, h, int_of(config, "sgm.disparities")));
        Pair p;
        p.name = "builtin";
        p.left = s.left;
        p.right = s.right;
        // as `run` writes it (builtin_gt_x256.png): what eval reads back gives the same figures
        s.gt.convertTo(p.gt, CV_16U, 256.0);
        p.gt_scale = 256;
        out.push_back(p);
    } else if (set.kind == QualitySet::Kind::Middlebury) {
        for (const refdata::MiddleburyScene& s : refdata::middlebury_scenes()) {
            const refdata::SceneData d = refdata::load_scene(set.dir / s.name, s, cv::Size(w, h));
            Pair p;
            p.name = s.name;
            p.left = d.left;
            p.right = d.right;
            p.gt = d.gt_stored;
            p.gt_scale = d.gt_div / d.width_ratio;
            out.push_back(p);
        }
    } else {
        for (const QualitySet::Triple& t : set.pairs) {
            Pair p;
            p.name = t.name;
            p.left = read_grey(t.left);
            p.right = read_grey(t.right);
            p.gt = read_unchanged(t.gt);
            p.gt_scale = set.gt_scale;
            if (p.left.size() != p.right.size() || p.left.size() != p.gt.size())
                throw Error("quality set " + set.spec + ": " + t.name + ": left, right and ground truth differ in size");
            if (p.gt.channels() != 1 || (p.gt.depth() != CV_8U && p.gt.depth() != CV_16U))
                throw Error("quality set " + set.spec + ": " + t.gt + ": ground truth must be one channel of 8 or 16 bits");
            out.push_back(p);
        }
    }
    cache[key] = out;
    return out;
}

}  // namespace

QualitySet load_quality_set(const std::string& spec, const std::string& shared_in, double gt_scale) {
    const std::string shared = shared_in.empty() ? default_shared_dir() : shared_in;
    QualitySet s;
    s.spec = spec;
    if (!(gt_scale > 0) || !std::isfinite(gt_scale))
        throw Error("--quality-gt-scale " + cv::format("%g", gt_scale) + " must be a positive number");
    if (gt_scale < kGtScaleMin || gt_scale > kGtScaleMax)  // eval's range (svp/golden/eval.h)
        throw Error("--quality-gt-scale " + cv::format("%g", gt_scale) + " is out of range [" + cv::format("%g", kGtScaleMin) + ", " +
                    cv::format("%g", kGtScaleMax) + "]");
    if (spec == "builtin") {
        s.kind = QualitySet::Kind::Builtin;
        s.identity = "builtin";
        return s;
    }
    if (spec == "middlebury") {
        s.kind = QualitySet::Kind::Middlebury;
        s.dir = refdata::reference_dir(shared, "middlebury");
        s.identity = "middlebury " + fs::absolute(s.dir).string();
        for (const refdata::MiddleburyScene& m : refdata::middlebury_scenes())
            for (const char* f : {m.left, m.right, m.gt}) {
                const fs::path p = s.dir / m.name / f;
                std::error_code ec;
                const auto size = fs::file_size(p, ec);
                if (ec) throw Error("quality set middlebury: " + p.string() + " is missing");
                s.identity += " " + std::to_string(size);
            }
        return s;
    }
    s.kind = QualitySet::Kind::Folder;
    s.dir = spec;
    s.gt_scale = gt_scale;
    if (!fs::is_directory(s.dir))
        throw Error("--quality '" + spec + "': not builtin, middlebury or a folder of NAME_left.png, NAME_right.png, NAME_gt.png");
    std::vector<std::string> lefts;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(s.dir, ec)) {
        const std::string n = e.path().filename().string();
        if (n.size() > 9 && n.compare(n.size() - 9, 9, "_left.png") == 0) lefts.push_back(n.substr(0, n.size() - 9));
    }
    if (ec) throw Error("quality set " + spec + ": cannot list (" + ec.message() + ")");
    std::sort(lefts.begin(), lefts.end());
    if (lefts.empty()) throw Error("quality set " + spec + ": no NAME_left.png / NAME_right.png / NAME_gt.png triples in it");
    s.identity = "folder " + fs::absolute(s.dir).string() + " scale " + cv::format("%.17g", gt_scale);
    for (const std::string& n : lefts) {
        QualitySet::Triple t{n, (s.dir / (n + "_left.png")).string(), (s.dir / (n + "_right.png")).string(),
                             (s.dir / (n + "_gt.png")).string()};
        if (!fs::is_regular_file(t.right)) throw Error("quality set " + spec + ": " + n + "_left.png has no " + n + "_right.png");
        if (!fs::is_regular_file(t.gt)) throw Error("quality set " + spec + ": " + n + "_left.png has no ground truth " + n + "_gt.png");
        for (const std::string& f : {t.left, t.right, t.gt}) {
            const auto size = fs::file_size(f, ec);
            const auto time = fs::last_write_time(f, ec);
            s.identity += " " + fs::path(f).filename().string() + ":" + std::to_string(size) + ":" +
                          std::to_string(time.time_since_epoch().count());
        }
        s.pairs.push_back(t);
    }
    return s;
}

std::string arithmetic_key(const QualitySet& set, const json& config) {
    std::string k = set.identity;
    if (set.kind != QualitySet::Kind::Folder)
        k += " image=" + text_of(config, "image.width") + "x" + text_of(config, "image.height");
    for (const std::string& s : sgm_sets(config)) k += " " + s;
    for (const IpKind* f : filters_of(config)) {
        k += " " + f->prefix;
        for (const KeySpec& ks : f->keys) k += " " + ks.key + "=" + text_of(config, ks.key);
    }
    return k;
}

json compute_quality(const QualitySet& set, const json& config, unsigned threads) {
    const std::vector<std::string> sets = sgm_sets(config);
    json per = json::array();
    double rmse = 0, bad1 = 0, bad5 = 0, inv = 0;
    const std::vector<Pair> pairs = pairs_of(set, config);
    for (const Pair& p : pairs) {
        const SgmConfig cfg = cli::sgm_config_from_sets(sets, p.left.cols, p.left.rows);
        cv::Mat d = disparity(p.left, p.right, cfg, threads);
        for (const IpKind* f : filters_of(config)) {
            IpContext c;
            c.width = d.cols;
            c.height = d.rows;
            std::map<std::string, std::string> values;
            for (const KeySpec& ks : f->keys) values[ks.key] = text_of(config, ks.key);
            c.key = [&values](const std::string& key) -> const std::string& { return values.at(key); };
            cv::Mat out(d.size(), CV_8UC1);
            f->golden(c, d.data, out.data);
            d = out;
        }
        EvalOptions o;
        o.gt_scale = p.gt_scale;
        o.thresholds = {1.0, 5.0};
        o.x_min = std::min(cfg.disparities, p.left.cols - 1);  // x >= D: columns with the full search range
        o.valid_only = true;
        const EvalResult r = evaluate(d, p.gt, o);
        if (r.pixels == 0) throw Error("quality set " + set.spec + ": " + p.name + ": no pixel of known ground truth at x >= D");
        const double ip = 100.0 * double(r.invalid) / double(r.pixels);
        per.push_back({{"name", p.name}, {"rmse", r.rmse}, {"bad1", r.bad_pct[0]}, {"bad5", r.bad_pct[1]}, {"invalid_pct", ip},
                       {"pixels", r.pixels}});
        rmse += r.rmse;
        bad1 += r.bad_pct[0];
        bad5 += r.bad_pct[1];
        inv += ip;
    }
    const double n = double(pairs.size());
    return {{"rmse", rmse / n}, {"bad1", bad1 / n}, {"bad5", bad5 / n}, {"invalid_pct", inv / n}, {"set", set.spec},
            {"pairs", per}};
}

void add_quality_options(CLI::App* cmd, std::string& set, double& gt_scale, std::string& shared, const std::string& scored) {
    cmd->add_option("--quality", set,
                    "score " + scored + "'s arithmetic on an evaluation set: builtin, middlebury (SHARED/reference) or a folder "
                    "of NAME_left.png/NAME_right.png/NAME_gt.png: quality.rmse, quality.bad1, quality.bad5, quality.invalid_pct");
    cmd->add_option("--quality-gt-scale", gt_scale, "a --quality folder's ground truth value per pixel of disparity (default 1)");
    cmd->add_option("--shared", shared, "the shared/ folder with reference/ (--quality middlebury)");
}

}  // namespace svp
