#include "svp/golden/config.h"

#include <cerrno>
#include <cstdlib>
#include <limits>
#include "svp/golden/error.h"

namespace svp {

const ParamTable<SgmConfig>& SgmConfig::params() {
    using T = SgmConfig;
    using param::choice;
    static const ParamTable<T> t{{
        param::integer("image.width", &T::width, 16, 4096, "frame width"),
        param::integer("image.height", &T::height, 8, 4096, "frame height"),
        param::integer("sgm.blocks", &T::blocks, 1, 64, "SGM blocks per pipeline = image sections"),
        param::integer("sgm.disparities", &T::disparities, 1, 256, "D"),
        param::integer("sgm.window", &T::window, 3, 9, "census window w (odd)"),
        param::integer("sgm.p1", &T::p1, 0, 255, "P1"),
        param::integer("sgm.p2", &T::p2, 0, 255, "P2"),
        choice<T, CensusCompare>(
            "sgm.census_compare", &T::census_compare, {"lt", "le"},
            [](const std::string& v) { return v == "le" ? CensusCompare::Le : CensusCompare::Lt; },
            [](CensusCompare c) { return std::string(c == CensusCompare::Le ? "le" : "lt"); },
            "census bit I(q) < I(p) (SPEC) or <= (the board)"),
        param::integer("sgm.out_col_shift", &T::out_col_shift, -64, 64, "output columns late by this (the board: r)"),
        param::integer("sgm.section_overlap", &T::section_overlap, 0, 4096, "warm-up rows each block aggregates above its section"),
        choice<T, Edges>("sgm.edges", &T::edges, {"spec", "stream"},
                         [](const std::string& v) { return v == "stream" ? Edges::Stream : Edges::Spec; },
                         [](Edges e) { return std::string(e == Edges::Stream ? "stream" : "spec"); },
                         "image edges: SPEC 2/3/5, or the board's streamed window (centre c-r, zeros outside)"),
        choice<T, ShiftScope>("sgm.shift_scope", &T::shift_scope, {"smooth", "total"},
                              [](const std::string& v) { return v == "total" ? ShiftScope::Total : ShiftScope::Smooth; },
                              [](ShiftScope s) { return std::string(s == ShiftScope::Total ? "total" : "smooth"); },
                              "L = C + (S>>2) (SPEC 4) or (C + S) >> 2 (the board)"),
        param::integer("sgm.d_first", &T::d_first, 0, 255, "first disparity searched (the board: 1)"),
        param::integer("sgm.d_skip_top", &T::d_skip_top, 0, 255, "disparities not searched at the top: last = D-1-this (the board: 2)"),
        choice<T, Sections>("sgm.sections", &T::sections, {"spec", "driver"},
                            [](const std::string& v) { return v == "driver" ? Sections::Driver : Sections::Spec; },
                            [](Sections s) { return std::string(s == Sections::Driver ? "driver" : "spec"); },
                            "section geometry: SPEC 6, or the authors' driver (sgm.filter_size)"),
        param::integer("sgm.filter_size", &T::filter_size, 3, 15,
                       "the driver's FILTER_SIZE: sections of (H - 2*(F/2))/N rows (sgm.sections=driver)"),
        param::flag("sgm.drop_last_rows", &T::drop_last_rows, "rows y >= H - 2r are never written (0), as on the board"),
        param::flag("sgm.argmin_visible", &T::argmin_visible,
                    "the output argmin only over d <= x (right centre inside the image); L and M(p) over all (the board)"),
        choice<T, TopPad>("sgm.top_pad", &T::top_pad, {"spec", "wrap"},
                          [](const std::string& v) { return v == "wrap" ? TopPad::Wrap : TopPad::Spec; },
                          [](TopPad t) { return std::string(t == TopPad::Wrap ? "wrap" : "spec"); },
                          "the d+1 term at the last searched d: the pad never wins (SPEC 4), or pad + P1 and T "
                          "wrap in sgm.cost_bits bits (the board)"),
        param::flag("sgm.near_lag", &T::near_lag,
                    "the r+1 lowest searched d take the cost of d-1 (right window one column right; the board)"),
        param::integer("sgm.sum_bits", &T::sum_bits, 0, 16,
                       "bits of the path-sum adder S(d): 0 = exact (SPEC 4), else S wraps modulo 2^bits (the board: 8)"),
        choice<T, Salt>("sgm.salt", &T::salt, {"off", "stat"},
                        [](const std::string& v) { return v == "stat" ? Salt::Stat : Salt::Off; },
                        [](Salt s) { return std::string(s == Salt::Stat ? "stat" : "off"); },
                        "statistical salt at the output (seeded, rate = the dumps' curve against M(p); "
                        "quality estimates only, never where the board's salt is)"),
        param::integer("sgm.salt_seed", &T::salt_seed, 0, 2147483647, "seed of sgm.salt = stat (same seed, same output)"),
        param::integer("sgm.cost_bits", &T::cost_bits, 5, 8,
                       "bits of the stored cost vector (cost_row): L and the pads saturate at 2^bits-1 (SPEC: 8)"),
        param::canonical<T, unsigned>("sgm.paths", &T::paths, parse_paths, paths_text,
                                      "causal paths aggregated: l, tl, t, tr joined by + (SPEC 4: all four; S>>2 kept)"),
    }};
    return t;
}

namespace {
// SPEC 4's causal neighbours in its order: (x-1,y), (x-1,y-1), (x,y-1), (x+1,y-1).
constexpr const char* kPathNames[4] = {"l", "tl", "t", "tr"};
}  // namespace

unsigned parse_paths(const std::string& text) {
    const std::string what = "sgm.paths = '" + text + "'";
    if (text.empty()) throw Error(what + ": no path (give one or more of l, tl, t, tr joined by +)");
    unsigned set = 0;
    size_t begin = 0;
    while (true) {
        const size_t end = text.find('+', begin);
        const std::string name = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        int i = 0;
        while (i < 4 && name != kPathNames[i]) ++i;
        if (name.empty()) throw Error(what + ": an empty path name (l, tl, t, tr joined by +)");
        if (i == 4) throw Error(what + ": '" + name + "' is not a path (l, tl, t, tr)");
        if (set & (1u << i)) throw Error(what + ": path '" + name + "' is given twice");
        set |= 1u << i;
        if (end == std::string::npos) break;
        begin = end + 1;
    }
    return set;
}

std::string paths_text(unsigned paths) {
    std::string out;
    for (int i = 0; i < 4; ++i)
        if (paths & (1u << i)) out += (out.empty() ? "" : "+") + std::string(kPathNames[i]);
    return out;
}

int parse_int(const std::string& text, const std::string& what) {
    errno = 0;
    char* end = nullptr;
    long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno || v < std::numeric_limits<int>::min() ||
        v > std::numeric_limits<int>::max())
        throw Error(what + ": '" + text + "' is not a whole number");
    return int(v);
}

double parse_double(const std::string& text, const std::string& what) {
    errno = 0;
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno)
        throw Error(what + ": '" + text + "' is not a number");
    return v;
}

static void check_range(const char* key, int v, int lo, int hi) {
    if (v < lo || v > hi)
        throw Error(std::string(key) + " = " + std::to_string(v) + " is out of range [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void SgmConfig::validate() const {
    check_range("image width", width, 1, 8192);
    check_range("image height", height, 1, 8192);
    check_range("sgm.disparities", disparities, 1, 256);
    check_range("sgm.window", window, 3, 9);
    if (window % 2 == 0)
        throw Error("sgm.window = " + std::to_string(window) + " must be odd (3, 5, 7 or 9)");
    check_range("sgm.p1", p1, 0, 255);
    check_range("sgm.p2", p2, 0, 255);
    if (p1 > p2)
        throw Error("sgm.p1 = " + std::to_string(p1) + " is larger than sgm.p2 = " +
                    std::to_string(p2));
    check_range("sgm.blocks", blocks, 1, 64);
    if (blocks > height)
        throw Error("sgm.blocks = " + std::to_string(blocks) + " is more than the " +
                    std::to_string(height) + " image rows");
    check_range("sgm.out_col_shift", out_col_shift, -64, 64);
    check_range("sgm.section_overlap", section_overlap, 0, height);
    check_range("sgm.d_first", d_first, 0, 255);
    check_range("sgm.d_skip_top", d_skip_top, 0, 255);
    if (d_first > d_last())
        throw Error("sgm.d_first = " + std::to_string(d_first) + " and sgm.d_skip_top = " +
                    std::to_string(d_skip_top) + " leave no disparity to search (D = " +
                    std::to_string(disparities) + ")");
    check_range("sgm.filter_size", filter_size, 3, 15);
    if (filter_size % 2 == 0)
        throw Error("sgm.filter_size = " + std::to_string(filter_size) + " must be odd");
    if (sections == Sections::Driver) {
        if (section_overlap != 0) throw Error("sgm.section_overlap applies to sgm.sections = spec only");
        if (height - 2 * (filter_size / 2) < blocks)
            throw Error("sgm.sections = driver: " + std::to_string(height) + " rows minus 2*(sgm.filter_size/2) " +
                        "leave less than one row per block");
    }
    if (board_path() && section_overlap != 0)
        throw Error("sgm.section_overlap cannot be combined with the board options (sgm.edges, sgm.shift_scope, "
                    "sgm.d_first, sgm.d_skip_top, sgm.sections, sgm.drop_last_rows, sgm.argmin_visible, sgm.top_pad, "
                    "sgm.near_lag, sgm.sum_bits, sgm.salt)");
    if (near_lag && d_first < 1)
        throw Error("sgm.near_lag needs sgm.d_first >= 1 (the first searched disparity takes the cost of d_first - 1)");
    check_range("sgm.cost_bits", cost_bits, 5, 8);
    if (sum_bits != 0 && (sum_bits < 4 || sum_bits > 16))
        throw Error("sgm.sum_bits = " + std::to_string(sum_bits) + " is not 0 (exact) or 4..16");
    if (salt_seed < 0) throw Error("sgm.salt_seed = " + std::to_string(salt_seed) + " is out of range [0, 2147483647]");
    if ((paths & kAllPaths) == 0 || (paths & ~kAllPaths) != 0)
        throw Error("sgm.paths: the set of paths must be a non-empty subset of l, tl, t, tr");
    if (disparities > width)
        throw Error("sgm.disparities = " + std::to_string(disparities) +
                    " is larger than the image width " + std::to_string(width));
}

bool SgmConfig::set(const std::string& key, const std::string& value) {
    if (key == "sgm.census_compare") {
        if (value == "lt") census_compare = CensusCompare::Lt;
        else if (value == "le") census_compare = CensusCompare::Le;
        else throw Error("sgm.census_compare: '" + value + "' is not lt or le");
        return true;
    }
    auto choose = [&](const char* a, const char* b) {
        if (value == a) return false;
        if (value == b) return true;
        throw Error(key + ": '" + value + "' is not " + a + " or " + b);
    };
    if (key == "sgm.edges") { edges = choose("spec", "stream") ? Edges::Stream : Edges::Spec; return true; }
    if (key == "sgm.shift_scope") {
        shift_scope = choose("smooth", "total") ? ShiftScope::Total : ShiftScope::Smooth;
        return true;
    }
    if (key == "sgm.sections") { sections = choose("spec", "driver") ? Sections::Driver : Sections::Spec; return true; }
    if (key == "sgm.drop_last_rows" || key == "sgm.argmin_visible" || key == "sgm.near_lag") {
        bool& flag = key == "sgm.drop_last_rows" ? drop_last_rows : key == "sgm.near_lag" ? near_lag : argmin_visible;
        if (value == "true" || value == "1" || value == "yes" || value == "on") flag = true;
        else if (value == "false" || value == "0" || value == "no" || value == "off") flag = false;
        else throw Error(key + ": '" + value + "' is not true or false");
        return true;
    }
    if (key == "sgm.top_pad") { top_pad = choose("spec", "wrap") ? TopPad::Wrap : TopPad::Spec; return true; }
    if (key == "sgm.salt") { salt = choose("off", "stat") ? Salt::Stat : Salt::Off; return true; }
    if (key == "sgm.paths") { paths = parse_paths(value); return true; }
    int* field = nullptr;
    if (key == "sgm.disparities") field = &disparities;
    else if (key == "sgm.window") field = &window;
    else if (key == "sgm.p1") field = &p1;
    else if (key == "sgm.p2") field = &p2;
    else if (key == "sgm.blocks") field = &blocks;
    else if (key == "sgm.out_col_shift") field = &out_col_shift;
    else if (key == "sgm.section_overlap") field = &section_overlap;
    else if (key == "sgm.d_first") field = &d_first;
    else if (key == "sgm.d_skip_top") field = &d_skip_top;
    else if (key == "sgm.filter_size") field = &filter_size;
    else if (key == "sgm.cost_bits") field = &cost_bits;
    else if (key == "sgm.sum_bits") field = &sum_bits;
    else if (key == "sgm.salt_seed") field = &salt_seed;
    else return false;
    *field = parse_int(value, key);
    return true;
}

}  // namespace svp
