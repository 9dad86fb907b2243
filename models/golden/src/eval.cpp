#include "svp/golden/eval.h"

#include <cmath>
#include "svp/golden/error.h"

namespace svp {

EvalResult evaluate(const cv::Mat& disparity, const cv::Mat& gt, const EvalOptions& opt) {
    if (disparity.size() != gt.size())
        throw Error("disparity is " + std::to_string(disparity.cols) + "x" + std::to_string(disparity.rows) +
                    " but ground truth is " + std::to_string(gt.cols) + "x" + std::to_string(gt.rows));
    if (!opt.mask.empty() && opt.mask.size() != gt.size()) throw Error("mask size differs from ground truth");
    if (opt.gt_scale <= 0) throw Error("--gt-scale must be positive");
    cv::Mat d, g;
    disparity.convertTo(d, CV_64F);
    gt.convertTo(g, CV_64F, 1.0 / opt.gt_scale);
    EvalResult r;
    r.bad_pct.assign(opt.thresholds.size(), 0.0);
    std::vector<long> bad(opt.thresholds.size(), 0);
    double se = 0;
    for (int y = 0; y < g.rows; ++y)
        for (int x = std::max(0, opt.x_min); x < g.cols; ++x) {
            const double t = g.at<double>(y, x);
            if (t <= 0) continue;
            if (!opt.mask.empty() && opt.mask.at<uint8_t>(y, x) == 0) continue;
            const double v = d.at<double>(y, x), e = std::abs(v - t);
            ++r.pixels;
            if (v == 0) ++r.invalid;
            se += e * e;
            for (size_t i = 0; i < bad.size(); ++i) bad[i] += e > opt.thresholds[i];
        }
    if (r.pixels) {
        r.rmse = std::sqrt(se / r.pixels);
        for (size_t i = 0; i < bad.size(); ++i) r.bad_pct[i] = 100.0 * bad[i] / r.pixels;
    }
    return r;
}

}  // namespace svp
