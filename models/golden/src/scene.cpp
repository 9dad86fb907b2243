// The built-in synthetic scene (see scene.h for the geometry and rendering).
#include "svp/golden/scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>
#include <vector>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"

namespace svp {
namespace {

// ---------------------------------------------------------------- hashing
// lowbias32 (Chris Wellons): a full-avalanche 32-bit integer mixer.
inline uint32_t mix32(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}
inline uint32_t hash2(uint32_t a, uint32_t b) { return mix32(b + mix32(a)); }
inline uint32_t hash3(uint32_t a, uint32_t b, uint32_t c) { return mix32(c + mix32(b + mix32(a))); }
// [0, 1) with 24 bits, exact in double.
inline double unit(uint32_t h) { return double(h >> 8) * (1.0 / 16777216.0); }

// ---------------------------------------------------------------- texture
// Value noise: hashed lattice values in [-1, 1], smoothstep-weighted bilinear
// interpolation (C1-continuous), so it can be sampled anywhere.
inline double lattice(int32_t i, int32_t j, uint32_t salt) {
    return unit(mix32(uint32_t(j) + mix32(uint32_t(i) ^ salt))) * 2.0 - 1.0;
}
inline double value_noise(double u, double v, uint32_t salt) {
    const double fu = std::floor(u), fv = std::floor(v);
    const int32_t iu = int32_t(fu), iv = int32_t(fv);
    double tu = u - fu, tv = v - fv;
    tu = tu * tu * (3.0 - 2.0 * tu);
    tv = tv * tv * (3.0 - 2.0 * tv);
    const double a = lattice(iu, iv, salt), b = lattice(iu + 1, iv, salt);
    const double c = lattice(iu, iv + 1, salt), d = lattice(iu + 1, iv + 1, salt);
    return a + (b - a) * tu + (c - a) * tv + (a - b - c + d) * tu * tv;
}

struct Octave {
    double inv_period, weight, ou, ov;
    uint32_t salt;
};
// Periods in pixels (non-harmonic so the lattices never line up) and weights.
// The finest octave (~3 px) gives every 7x7 census window structure; the
// coarse ones give the low-frequency shading that makes layers distinct.
constexpr int kOctaves = 5;
constexpr double kPeriod[kOctaves] = {57.0, 23.0, 9.7, 4.6, 3.1};
constexpr double kWeight[kOctaves] = {0.8, 0.7, 0.8, 1.1, 0.9};

struct Texture {
    Octave oct[kOctaves];
    double mean = 128, gain = 40;
    double at(double x, double y) const {
        double s = 0;
        for (const Octave& o : oct) s += o.weight * value_noise(x * o.inv_period + o.ou, y * o.inv_period + o.ov, o.salt);
        return mean + gain * s;
    }
};

// ---------------------------------------------------------------- layers
enum class Shape { All, Rect, Disc, Board };

struct Layer {
    Shape shape = Shape::All;
    double a = 0, b = 0, c = 0;     // d(x, y) = a + b*x + c*y (left-image coordinates)
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // Rect: [x0, x1) x [y0, y1)
    double cx = 0, cy = 0, r2 = 0;  // Disc: centre, radius^2; Board: centre
    double ca = 1, sa = 0, hw = 0, hh = 0;  // Board: axis (cos, sin), half sizes
    Texture tex;

    double disp(double x, double y) const { return a + b * x + c * y; }
    bool covers(double x, double y) const {
        switch (shape) {
            case Shape::All: return true;
            case Shape::Rect: return x >= x0 && x < x1 && y >= y0 && y < y1;
            case Shape::Disc: {
                const double dx = x - cx, dy = y - cy;
                return dx * dx + dy * dy < r2;
            }
            case Shape::Board: {
                const double dx = x - cx, dy = y - cy;
                const double s = dx * ca + dy * sa, t = dy * ca - dx * sa;
                return std::abs(s) < hw && std::abs(t) < hh;
            }
        }
        return false;
    }
};

struct Builder {
    const SceneOptions& opt;
    double W, H, dmin, span;
    int next = 0;
    explicit Builder(const SceneOptions& o)
        : opt(o), W(o.width), H(o.height), dmin(o.min_disparity), span(o.max_disparity - o.min_disparity) {}
    // Seeded uniform in [lo, hi); each call draws the next value of the
    // sequence, so calls must be sequenced (never two in one argument list:
    // the evaluation order of arguments differs between compilers).
    double draw(double lo, double hi) { return lo + (hi - lo) * unit(hash3(opt.seed, 0x5ce9e000u, uint32_t(next++))); }
    double draw(const std::pair<double, double>& r) { return draw(r.first, r.second); }
    // Each layer: its own lattices, grain (period scale 0.85..1.15) and brightness.
    Texture texture(int layer) {
        Texture t;
        const double grain = draw(0.85, 1.15);
        for (int k = 0; k < kOctaves; ++k) {
            const uint32_t h = hash3(opt.seed, uint32_t(layer), uint32_t(k) + 0x7e47u);
            t.oct[k].inv_period = 1.0 / (kPeriod[k] * grain);
            t.oct[k].weight = kWeight[k];
            t.oct[k].salt = h;
            t.oct[k].ou = double(mix32(h + 1) % 4096u) + 0.37;  // decorrelates the layers' lattices
            t.oct[k].ov = double(mix32(h + 2) % 4096u) + 0.61;
        }
        // Means spread by the golden ratio so neighbouring layers differ in
        // brightness; mean and gain keep the default scene inside 3..252
        // (no clipping, so the per-view noise is never lost).
        const double phase = unit(hash2(opt.seed, 0xb1e55u)) + 0.618034 * layer;
        t.mean = 75.0 + 105.0 * (phase - std::floor(phase));
        t.gain = draw(26, 32);
        return t;
    }
    double level(double frac) const { return dmin + span * frac; }
    double ilevel(double frac) const { return std::floor(dmin + span * frac + 0.5); }  // integer disparity
};

std::vector<Layer> build_layers(const SceneOptions& opt) {
    Builder B(opt);
    std::vector<Layer> L;
    const double W = B.W, H = B.H;
    int id = 0;

    // Background: slanted plane, dmin at the top-left corner rising towards the
    // bottom (a receding floor/wall) and slightly to the right.
    {
        Layer l;
        l.shape = Shape::All;
        const double gx = B.draw(0.06, 0.12);  // share of the span across / down the image
        const double gy = B.draw(0.26, 0.34);
        l.b = B.span * gx / (W - 1);
        l.c = B.span * gy / (H - 1);
        l.a = B.dmin;
        l.tex = B.texture(id++);
        L.push_back(l);
    }
    using R = std::pair<double, double>;  // a seeded range, drawn in the order written
    auto rect = [&](R fx0, R fy0, R fw, R fh, R dfrac) {
        Layer l;
        l.shape = Shape::Rect;
        l.x0 = std::floor(W * B.draw(fx0));
        l.y0 = std::floor(H * B.draw(fy0));
        l.x1 = l.x0 + std::max(4.0, std::floor(W * B.draw(fw)));
        l.y1 = l.y0 + std::max(4.0, std::floor(H * B.draw(fh)));
        l.a = B.ilevel(B.draw(dfrac));
        l.tex = B.texture(id++);
        L.push_back(l);
    };
    auto disc = [&](R fcx, R fcy, R fr, R dfrac) {
        Layer l;
        l.shape = Shape::Disc;
        l.cx = W * B.draw(fcx);
        l.cy = H * B.draw(fcy);
        const double r = H * B.draw(fr);
        l.r2 = r * r;
        l.a = B.ilevel(B.draw(dfrac));
        l.tex = B.texture(id++);
        L.push_back(l);
    };
    // Large box face, fronto-parallel.
    rect({0.06, 0.12}, {0.08, 0.16}, {0.26, 0.32}, {0.34, 0.42}, {0.42, 0.50});
    // Disc (a round sign), fronto-parallel.
    disc({0.66, 0.74}, {0.24, 0.32}, {0.12, 0.15}, {0.58, 0.66});
    // Slanted board: a rectangle rotated by atan(7/24) ~ 16.3 deg (exact rational
    // cos/sin), its disparity rising across it from ~0.55 to ~0.88 of the span.
    {
        Layer l;
        l.shape = Shape::Board;
        l.cx = W * B.draw(0.44, 0.50);
        l.cy = H * B.draw(0.66, 0.72);
        l.ca = 24.0 / 25.0;
        l.sa = -7.0 / 25.0;
        l.hw = W * 0.19;
        l.hh = H * 0.12;
        const double dc = B.level(B.draw(0.70, 0.73));
        // d = dc + gs*s + gt*t in board coordinates; |gs|*hw + |gt|*hh <= 0.16 span.
        const double gs = B.span * 0.13 / l.hw, gt = -B.span * 0.03 / l.hh;
        const double bx = gs * l.ca - gt * l.sa, by = gs * l.sa + gt * l.ca;
        l.b = bx;
        l.c = by;
        l.a = dc - bx * l.cx - by * l.cy;
        l.tex = B.texture(id++);
        L.push_back(l);
    }
    // Small box in front of the big one, fronto-parallel.
    rect({0.16, 0.22}, {0.50, 0.56}, {0.10, 0.13}, {0.16, 0.20}, {0.76, 0.82});
    // Thin pole (~12 px at 640), fronto-parallel: a thin-structure test.
    rect({0.54, 0.58}, {0.04, 0.08}, {0.019, 0.019}, {0.44, 0.50}, {0.64, 0.68});
    // Nearest object: small disc at exactly max_disparity.
    disc({0.83, 0.88}, {0.66, 0.74}, {0.075, 0.09}, {1.0, 1.0});
    return L;
}

inline uint8_t to_u8(double v, int n) {
    const int i = int(std::floor(v + 0.5)) + n;
    return uint8_t(std::clamp(i, 0, 255));
}
inline int view_noise(int x, int y, uint32_t salt, int amp) {
    if (amp == 0) return 0;
    return int(hash3(salt, uint32_t(x), uint32_t(y)) % uint32_t(2 * amp + 1)) - amp;
}

void check_options(const SceneOptions& o) {
    if (o.width < 64 || o.height < 64 || o.width > 8192 || o.height > 8192)
        throw Error("scene size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                    " out of range (64..8192)");
    if (o.min_disparity <= 0 || o.max_disparity <= o.min_disparity || o.max_disparity > 255)
        throw Error("scene disparities must satisfy 0 < min (" + std::to_string(o.min_disparity) +
                    ") < max (" + std::to_string(o.max_disparity) + ") <= 255");
    if (o.max_disparity >= o.width / 2)
        throw Error("scene max disparity " + std::to_string(o.max_disparity) + " too large for width " +
                    std::to_string(o.width));
    if (o.noise < 0 || o.noise > 16) throw Error("scene noise " + std::to_string(o.noise) + " out of range (0..16)");
}

}  // namespace

Scene make_scene(const SceneOptions& opt) {
    check_options(opt);
    const std::vector<Layer> layers = build_layers(opt);
    const int W = opt.width, H = opt.height, n = int(layers.size());
    Scene s;
    s.left.create(H, W, CV_8UC1);
    s.right.create(H, W, CV_8UC1);
    s.gt.create(H, W, CV_32F);
    s.occlusion.create(H, W, CV_8UC1);
    const uint32_t salt_l = hash2(opt.seed, 0x1ef7u), salt_r = hash2(opt.seed, 0x5167u);

    // Per row, each layer's right-view solve xl = xr*inv[k] + off[k], i.e.
    // (xr + a + c*y) / (1 - b); exact (inv = 1, off = a) for fronto layers.
    std::vector<double> inv(n), off(n);
    for (int y = 0; y < H; ++y) {
        const double yd = y;
        for (int k = 0; k < n; ++k) {
            const Layer& l = layers[k];
            if (l.b == 0 && l.c == 0) {
                inv[k] = 1.0;
                off[k] = l.a;
            } else {
                inv[k] = 1.0 / (1.0 - l.b);
                off[k] = (l.a + l.c * yd) * inv[k];
            }
        }
        uint8_t* pl = s.left.ptr<uint8_t>(y);
        uint8_t* pr = s.right.ptr<uint8_t>(y);
        float* pg = s.gt.ptr<float>(y);
        uint8_t* po = s.occlusion.ptr<uint8_t>(y);
        for (int x = 0; x < W; ++x) {
            const double xd = x;
            // Left view: front-most layer at (x, y).
            int best = 0;
            double bd = layers[0].disp(xd, yd);
            for (int k = 1; k < n; ++k)
                if (layers[k].covers(xd, yd)) {
                    const double d = layers[k].disp(xd, yd);
                    if (d > bd) bd = d, best = k;
                }
            pl[x] = to_u8(layers[best].tex.at(xd, yd), view_noise(x, y, salt_l, opt.noise));
            pg[x] = float(bd);
            // Visible in the right view when its right ray xr = x - d is inside the
            // image and no other layer is nearer on that ray.
            const double xr = xd - bd;
            bool vis = xr >= 0;
            for (int k = 0; vis && k < n; ++k) {
                if (k == best) continue;
                const double xl = xr * inv[k] + off[k];
                if (layers[k].covers(xl, yd) && layers[k].disp(xl, yd) > bd) vis = false;
            }
            po[x] = vis ? 255 : 0;

            // Right view: front-most layer on the ray of right pixel x.
            int rb = -1;
            double rd = -1, rxl = 0;
            for (int k = 0; k < n; ++k) {
                const double xl = xd * inv[k] + off[k];
                if (!layers[k].covers(xl, yd)) continue;
                const double d = layers[k].disp(xl, yd);
                if (d > rd) rd = d, rb = k, rxl = xl;
            }
            pr[x] = to_u8(layers[rb].tex.at(rxl, yd), view_noise(x, y, salt_r, opt.noise));
        }
    }
    return s;
}

// ---------------------------------------------------------------- raw frames
namespace {

// Bilinear sample of an 8-bit image at (x, y), continued by reflection outside.
inline uint8_t sample_reflect(const cv::Mat& img, double x, double y) {
    const double fx = std::floor(x), fy = std::floor(y);
    const int ix = int(std::clamp(fx, -1e6, 1e6)), iy = int(std::clamp(fy, -1e6, 1e6));
    const double tx = x - fx, ty = y - fy;
    auto px = [&](int xx, int yy) -> double {
        xx = cv::borderInterpolate(xx, img.cols, cv::BORDER_REFLECT_101);
        yy = cv::borderInterpolate(yy, img.rows, cv::BORDER_REFLECT_101);
        return img.at<uint8_t>(yy, xx);
    };
    const double v = (1 - tx) * (1 - ty) * px(ix, iy) + tx * (1 - ty) * px(ix + 1, iy) +
                     (1 - tx) * ty * px(ix, iy + 1) + tx * ty * px(ix + 1, iy + 1);
    return uint8_t(std::clamp(int(std::floor(v + 0.5)), 0, 255));
}

cv::Mat distort_view(const cv::Mat& rect, const cv::Mat& M, const cv::Mat& D, const cv::Mat& R,
                     const cv::Mat& P) {
    const int W = rect.cols, H = rect.rows;
    cv::Mat pts(1, W * H, CV_64FC2);
    cv::Vec2d* p = pts.ptr<cv::Vec2d>();
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) p[size_t(y) * W + x] = cv::Vec2d(x, y);
    cv::Mat und;
    // Iterate to convergence (the 5-iteration default leaves ~0.1 px at the corners).
    cv::undistortPoints(pts, und, M, D, R, P,
                        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-9));
    const cv::Vec2d* q = und.ptr<cv::Vec2d>();
    cv::Mat raw(H, W, CV_8UC1);
    for (int y = 0; y < H; ++y) {
        uint8_t* o = raw.ptr<uint8_t>(y);
        for (int x = 0; x < W; ++x) {
            const cv::Vec2d r = q[size_t(y) * W + x];
            o[x] = sample_reflect(rect, r[0], r[1]);
        }
    }
    return raw;
}

}  // namespace

RawScene make_raw_scene(const Scene& scene, const std::string& calib_path) {
    if (scene.left.empty() || scene.left.type() != CV_8UC1 || scene.right.type() != CV_8UC1 ||
        scene.left.size() != scene.right.size())
        throw Error("raw scene: the scene must be two 8-bit grey images of the same size");
    const int W = scene.left.cols, H = scene.left.rows;
    const double s = W / 640.0;  // keep the field of view when the size changes
    const double ccx = (W - 1) * 0.5, ccy = (H - 1) * 0.5;
    const cv::Mat M1 = (cv::Mat_<double>(3, 3) << 600.0 * s, 0, ccx + 3.2 * s, 0, 600.0 * s, ccy - 2.6 * s, 0, 0, 1);
    const cv::Mat M2 = (cv::Mat_<double>(3, 3) << 603.5 * s, 0, ccx - 2.1 * s, 0, 602.8 * s, ccy + 3.7 * s, 0, 0, 1);
    const cv::Mat D1 = (cv::Mat_<double>(1, 5) << -0.080, 0.020, 0.0004, -0.0003, 0.0);
    const cv::Mat D2 = (cv::Mat_<double>(1, 5) << -0.076, 0.018, -0.0002, 0.0005, 0.0);
    cv::Mat R;
    cv::Rodrigues(cv::Vec3d(0.0035, -0.0085, 0.0050), R);  // ~0.60 deg
    const cv::Mat T = (cv::Mat_<double>(3, 1) << -0.06, 0.002, 0.0);
    {
        // Written to memory, then by the checked writer (a full disk fails
        // here, naming the file, rather than leaving a truncated calibration).
        cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
        fs << "image_width" << W << "image_height" << H << "M1" << M1 << "D1" << D1 << "M2" << M2
           << "D2" << D2 << "R" << R << "T" << T;
        write_text(calib_path, fs.releaseAndGetString());
    }
    // Exactly the call of maps_from_calibration (remap.cpp).
    cv::Mat R1, R2, P1, P2, Q;
    const cv::Size size(W, H);
    cv::stereoRectify(M1, D1, M2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0, size);
    RawScene raw;
    raw.left_raw = distort_view(scene.left, M1, D1, R1, P1);
    raw.right_raw = distort_view(scene.right, M2, D2, R2, P2);
    return raw;
}

}  // namespace svp
