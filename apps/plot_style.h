#pragma once
// One look for every plot the tool draws (issue 24 item 3, "plots for a slide"): the gnuplot
// scripts of sweep (apps/sweep/plots.cpp) and explore (apps/explore/output.cpp) and the
// report page's own Pareto charts (apps/report/html.cpp) take their words, series styles and
// Pareto style from here.
//
//   - y labels in words with the unit in parentheses: quantity_label("fps") = "Frame rate (frames/s)"
//   - point and series labels naming the swept key with the value as the user wrote it:
//     point_label("sgm.blocks", "2") = "blocks=2", point_label("pl.clock_mhz", "150") = "150 MHz"
//   - series i: its own colour, point type AND dash type (lines that coincide stay visible:
//     the later series is drawn smaller and dashed over the earlier one)
//   - Pareto: dominated feasible points small blue dots, the front large green dots joined by a
//     dashed green staircase (the boundary of what the front dominates), crosses in red for
//     the designs that do not fit the device
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace svp::plot {

// ---------------------------------------------------------------- words

// A value column's name in words with its unit in parentheses ("" for an unknown column).
inline std::string quantity_words(const std::string& column) {
    static const std::map<std::string, std::string> words = {
        {"fps", "Frame rate (frames/s)"},
        {"power_w.total", "Total power (W)"},
        {"power_w.pl", "PL power (W)"},
        {"power_w.ps", "PS power (W)"},
        {"power_w.energy_per_frame_mj", "Energy per frame (mJ)"},
        {"latency_ms.mean", "Mean latency, capture to display (ms)"},
        {"latency_ms.min", "Minimum latency, capture to display (ms)"},
        {"latency_ms.max", "Maximum latency, capture to display (ms)"},
        {"resources.bram36", "BRAM used (36 Kb blocks)"},
        {"resources.bram18k", "BRAM used (18 Kb blocks)"},
        {"resources.bram_pct", "BRAM used (% of the device)"},
        {"resources.lut", "Logic used (LUTs)"},
        {"resources.ff", "Registers used (flip-flops)"},
        {"resources.dsp", "DSP slices used (DSP48)"},
        {"quality.bad5", "Pixels off by more than 5 px (%)"},
        {"quality.bad1", "Pixels off by more than 1 px (%)"},
        {"quality.rmse", "Disparity error, RMSE (px)"},
        {"quality.invalid_pct", "Pixels without a disparity (%)"}};
    auto it = words.find(column);
    return it != words.end() ? it->second : "";
}

// quantity_words, or the column's name with "(value)" for one it does not know
inline std::string quantity_label(const std::string& column) {
    const std::string w = quantity_words(column);
    return w.empty() ? column + " (value)" : w;
}

// One swept key with its value as the user wrote it, short enough for a point label:
// "blocks=2", "150 MHz", "D=92"; a key it does not know as "key=value".
inline std::string point_label(const std::string& key, const std::string& v) {
    static const std::map<std::string, std::pair<std::string, std::string>> form = {
        // key -> (prefix, suffix) around the value
        {"sgm.blocks", {"blocks=", ""}},
        {"pl.clock_mhz", {"", " MHz"}},
        {"sgm.disparities", {"D=", ""}},
        {"sgm.p1", {"P1=", ""}},
        {"sgm.p2", {"P2=", ""}},
        {"sgm.paths", {"paths=", ""}},
        {"sgm.cost_bits", {"cost bits=", ""}},
        {"sgm.window", {"census ", ""}},
        {"median.window", {"median ", ""}},
        {"image.width", {"width=", ""}},
        {"image.height", {"height=", ""}},
        {"ddr.mt_s", {"DDR ", " MT/s"}},
        {"ddr.read_latency_ns", {"DDR latency ", " ns"}},
        {"ps.cpu_mhz", {"CPU ", " MHz"}},
        {"camera.fps", {"camera ", " fps"}}};
    auto it = form.find(key);
    return it != form.end() ? it->second.first + v + it->second.second : key + "=" + v;
}

// The labels of several keys of one point, ", " between them: "blocks=2, 150 MHz".
inline std::string point_label(const std::vector<std::pair<std::string, std::string>>& kv) {
    std::string s;
    for (const auto& [k, v] : kv) s += (s.empty() ? "" : ", ") + point_label(k, v);
    return s;
}

// ---------------------------------------------------------------- series

inline constexpr const char* kSeriesColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                                 "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
inline constexpr int kSeriesCount = 8;  // distinct styles; a legend lists up to this many series

// gnuplot style of series i (0-based) of a line plot: colour, line width, dash type, point type
// and size all its own, the size falling with i so that a marker drawn over an earlier series'
// one leaves its rim visible, and dashes that let a line underneath show through.
inline std::string gp_series_style(int i) {
    static const char* dt[kSeriesCount] = {"1", "2", "3", "4", "5", "(16,6)", "(2,4,10,4)", "(24,4,4,4,4,4)"};
    // filled and open in turn (an open marker over a filled one shows both): filled circle, open
    // square, filled triangle, open diamond, filled square, open triangle, filled diamond, open circle
    static const int pt[kSeriesCount] = {7, 4, 9, 12, 5, 8, 13, 6};
    const int k = ((i % kSeriesCount) + kSeriesCount) % kSeriesCount;
    char ps[16];
    std::snprintf(ps, sizeof ps, "%.2g", std::max(1.0, 2.4 - 0.2 * k));
    return std::string("lc rgb \"") + kSeriesColours[k] + "\" lw " + (k == 0 ? "3" : "2") + " dt " + dt[k] + " pt " + std::to_string(pt[k]) +
           " ps " + ps;
}

// ---------------------------------------------------------------- Pareto

inline constexpr const char* kFrontColour = "#2ca02c";      // the Pareto front: its points and its staircase
inline constexpr const char* kDominatedColour = "#1f77b4";  // feasible, dominated
inline constexpr const char* kInfeasibleColour = "#d62728"; // does not fit the device
inline constexpr const char* kFrontTitle = "Pareto front";
inline constexpr const char* kDominatedTitle = "feasible, dominated";
inline constexpr const char* kInfeasibleTitle = "does not fit the device (predicted)";

// gnuplot styles of the three kinds of point and of the front's staircase (`with ...`)
inline std::string gp_dominated_style() { return std::string("with points pt 7 ps 1.3 lc rgb \"") + kDominatedColour + "\""; }
inline std::string gp_front_style() { return std::string("with points pt 7 ps 2.2 lc rgb \"") + kFrontColour + "\""; }
inline std::string gp_infeasible_style() { return std::string("with points pt 2 ps 2 lw 3 lc rgb \"") + kInfeasibleColour + "\""; }
inline std::string gp_staircase_style() { return std::string("with lines dt 2 lw 2 lc rgb \"") + kFrontColour + "\""; }

// The front's staircase: its points sorted by x, joined through the corner that both
// neighbours dominate (the worse x and the worse y of the two), so the line is the boundary
// of what the front dominates. x_max / y_max: the objective on that axis is maximised.
inline std::vector<std::pair<double, double>> staircase(std::vector<std::pair<double, double>> front, bool x_max, bool y_max) {
    std::sort(front.begin(), front.end());
    std::vector<std::pair<double, double>> out;
    for (size_t i = 0; i < front.size(); ++i) {
        if (i) {
            const auto& a = front[i - 1];
            const auto& b = front[i];
            out.push_back({x_max ? std::min(a.first, b.first) : std::max(a.first, b.first),
                           y_max ? std::min(a.second, b.second) : std::max(a.second, b.second)});
        }
        out.push_back(front[i]);
    }
    return out;
}

// ---------------------------------------------------------------- point labels

// gnuplot: the note saying how many points have no label, in the legend's column (right of the
// graph, at its foot), two lines; `what` e.g. "front designs", `where` the file listing them all
inline std::string gp_unlabelled_note(size_t n, const std::string& what, const std::string& where) {
    return "set label 1 \"" + std::to_string(n) + " " + what + " not labelled\\n(labels would overlap; " + where +
           " lists all)\" at graph 1.03, graph 0.08 left font \",10\"\n";
}

// Where a point's label goes: dx, dy in -1, 0, 1 (right of the point, centred on it, left; above,
// centred, below). A Pareto plot's first choice is the front's better side, diagonally (towards
// more of a maximised objective, less of a minimised one): nothing feasible lies beyond the
// front there, and its staircase runs through the worse corners, so it never crosses a label;
// then beside it on that side, then diagonally on the other side.
struct Side {
    int dx = 0, dy = 1;
    bool operator<(const Side& o) const { return dx != o.dx ? dx < o.dx : dy < o.dy; }
};
inline std::vector<Side> label_sides(bool x_max, bool y_max) {
    const int bx = x_max ? 1 : -1, by = y_max ? 1 : -1;
    // (no label centred above or below its point: in a dense front it reads as its neighbour's)
    return {{bx, by}, {bx, 0}, {-bx, by}};
}
// the gnuplot `with labels` options of a side (offsets in characters of the terminal's font)
inline std::string gp_label_style(Side sd) {
    const char* align = sd.dx > 0 ? "left" : sd.dx < 0 ? "right" : "center";
    const double ox = sd.dx * 1.0, oy = sd.dy * (sd.dx ? 0.9 : 1.1);
    char b[96];
    std::snprintf(b, sizeof b, "with labels %s offset %.1f,%.1f font \",10\" notitle", align, ox, oy);
    return b;
}

// The order in which to label n points sorted along a front: both ends, the middle, then the
// quarters, the eighths..., so that the labels that fit spread along it.
inline std::vector<size_t> spread_order(size_t n) {
    std::vector<size_t> out;
    if (n == 0) return out;
    out.push_back(0);
    if (n > 1) out.push_back(n - 1);
    std::vector<std::pair<size_t, size_t>> q = {{0, n - 1}};
    for (size_t k = 0; k < q.size(); ++k) {
        const auto [a, b] = q[k];
        if (b - a < 2) continue;
        const size_t m = (a + b) / 2;
        out.push_back(m);
        q.push_back({a, m}), q.push_back({m, b});
    }
    return out;
}

// Greedy placement of point labels where they overlap no label placed already and no point, the
// text box estimated from the graph's size in pixels and the data ranges it spans (10-pt sans
// ~7 px a character, 15 px a line; one character of offset ~9 px across, ~16 px up), inside the
// graph. A label that fits on no side is left out (the CSV lists every point).
struct LabelPlacer {
    double x_span = 1, y_span = 1;        // data units across / up the graph
    double graph_w = 780, graph_h = 480;  // px
    std::vector<Side> sides = {{0, 1}};
    struct Box {
        double x0, x1, y0, y1;
    };
    std::vector<Box> placed;
    std::vector<std::pair<double, double>> points;  // every point drawn (add them all first)
    double x_min = 0, y_min = 0;                    // the graph's lower ends (its upper ones: the spans above them)
    // the side the label of the point at (x, y) goes, or false when none is free
    bool place(double x, double y, const std::string& text, Side& side) {
        const double px = x_span / graph_w, py = y_span / graph_h, w = double(text.size()) * 7.0 * px, h = 15.0 * py;
        for (Side sd : sides) {
            const double cx = x + sd.dx * 9 * px, cy = y + sd.dy * (sd.dx ? 0.9 : 1.1) * 16 * py;  // the text's anchor
            Box b{sd.dx > 0 ? cx : sd.dx < 0 ? cx - w : cx - w / 2, sd.dx > 0 ? cx + w : sd.dx < 0 ? cx : cx + w / 2, cy - h / 2, cy + h / 2};
            bool clash = b.x0 < x_min || b.x1 > x_min + x_span || b.y0 < y_min || b.y1 > y_min + y_span;  // inside the graph
            for (const Box& o : placed) clash |= b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1;
            for (const auto& [qx, qy] : points)  // a marker: ~7 px around its point
                clash |= qx + 7 * px > b.x0 && qx - 7 * px < b.x1 && qy + 7 * py > b.y0 && qy - 7 * py < b.y1;
            if (clash) continue;
            placed.push_back(b);
            side = sd;
            return true;
        }
        return false;
    }
};

}  // namespace svp::plot
