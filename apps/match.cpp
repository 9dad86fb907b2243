#include "apps/match.h"

#include "svp/golden/error.h"
#include "svp/golden/disparity.h"

namespace svp::cli {

SgmConfig sgm_config_from_sets(const std::vector<std::string>& sets, int width, int height) {
    SgmConfig cfg;
    cfg.width = width;
    cfg.height = height;
    for (const std::string& kv : sets) {
        auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("--set '" + kv + "': expected KEY=VALUE");
        const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
        if (!cfg.set(key, value))
            throw Error("unknown key '" + key + "' (match takes the sgm.* keys: stereo-vp keys lists them)");
    }
    cfg.validate();
    return cfg;
}

cv::Mat match_disparity(const cv::Mat& left, const cv::Mat& right, const std::vector<std::string>& sets,
                        unsigned threads) {
    if (left.type() != CV_8UC1 || right.type() != CV_8UC1) throw Error("match: images must be 8-bit grey (SPEC 1)");
    if (left.size() != right.size())
        throw Error("left is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) + " but right is " +
                    std::to_string(right.cols) + "x" + std::to_string(right.rows));
    const SgmConfig cfg = sgm_config_from_sets(sets, left.cols, left.rows);
    // The one call of the golden model for `match`: the SPEC kernel, or the
    // board's arithmetic when a board-faithful key is set.
    return disparity(left, right, cfg, threads);
}

}  // namespace svp::cli
