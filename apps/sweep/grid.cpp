// The grid of a sweep: axes, the points, each point resolved and its resources estimated.
#include "apps/sweep/internal.h"
#include "apps/run.h"
#include "elab/platform_config.h"
#include "elab/soc.h"

namespace svp::sweep_impl {

// ---------------------------------------------------------------- the grid



std::string flat_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

std::vector<Axis> parse_grid(const std::vector<std::string>& grid) {
    std::vector<Axis> axes;
    for (const std::string& g : grid) {
        const auto eq = g.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == g.size())
            throw Error("--grid '" + g + "': expected KEY=V1,V2,...");
        Axis a;
        a.key = g.substr(0, eq);
        const KeySpec* spec = find_key(a.key);
        if (!spec) throw Error("--grid '" + g + "': unknown key '" + a.key + "'" + did_you_mean_key(a.key));
        for (const Axis& b : axes)
            if (b.key == a.key) throw Error("--grid: key '" + a.key + "' is given twice");
        std::stringstream ss(g.substr(eq + 1));
        std::string v;
        while (std::getline(ss, v, ',')) {
            if (v.empty()) throw Error("--grid '" + g + "': empty value");
            // a value with several spellings (sgm.paths: a set) in its canonical one, so the
            // sweep's columns and records print one set one way and "t+l,l+t" is a repeat
            if (spec->normalise) v = check_value(*spec, v, "--grid");
            if (std::find(a.values.begin(), a.values.end(), v) != a.values.end())
                throw Error("--grid '" + g + "': value '" + v + "' is given twice");
            a.values.push_back(v);
        }
        if (g.back() == ',') throw Error("--grid '" + g + "': empty value");
        axes.push_back(std::move(a));
    }
    return axes;
}

json config_json(const PlatformConfig& c) {
    json j = json::object();
    for (const auto& [k, v] : c.values()) j[k] = v;
    return j;
}

// The values of point `index` of the grid (the first axis varies slowest).
std::vector<std::string> values_at(const std::vector<Axis>& axes, size_t index) {
    std::vector<std::string> v(axes.size());
    for (size_t k = axes.size(); k-- > 0;) {
        v[k] = axes[k].values[index % axes[k].values.size()];
        index /= axes[k].values.size();
    }
    return v;
}

std::string label_of(const std::vector<Axis>& axes, const std::vector<std::string>& v) {
    std::string l;
    for (size_t k = 0; k < axes.size(); ++k) l += (k ? " " : "") + axes[k].key + "=" + v[k];
    return l;
}

// The configuration every point starts from (--platform, --set, --frames), validated.
PlatformConfig base_config(const SweepRequest& req) {
    PlatformConfig base = load_platform(req.platform, req.sets);  // validates --platform and --set
    // --frames in the range of the key it sets (firmware.frames, 1..100000)
    if (req.frames_set) base.set("firmware.frames", std::to_string(req.frames), "--frames");
    return base;
}

// Point `index` of the grid: its values set on `base` (already checked one by
// one) and its resolved configuration, its identity. Not elaborated here: a
// sweep's points are elaborated once each, as they run (elaborate_point).
Point make_point(const SweepRequest& req, const PlatformConfig& base, const std::vector<Axis>& axes, size_t index) {
    Point p;
    p.index = index;
    p.values = values_at(axes, index);
    p.sets = req.sets;
    PlatformConfig c = base;
    for (size_t k = 0; k < axes.size(); ++k) {
        p.sets.push_back(axes[k].key + "=" + p.values[k]);
        c.set(axes[k].key, p.values[k], "--grid");
    }
    p.label = label_of(axes, p.values);
    p.config = config_json(c).dump();  // (as text: a few kB a point, not a tree of strings)
    return p;
}

// The design as run elaborates it (elab/soc.h), kept whether or not its
// checks pass: the row shows its resources, the point's run its refusal.
void elaborate_point(const PlatformConfig& base, const std::vector<Axis>& axes, Point& p) {
    if (p.elaborated) return;
    PlatformConfig c = base;
    for (size_t k = 0; k < axes.size(); ++k) c.set(axes[k].key, p.values[k], "--grid");
    try {
        p.design = std::make_shared<const Design>(elaborate_unchecked(c));
        p.res = p.design->resources;
    } catch (const Error& e) {  // not even placed: no design, its first refusal
        p.res.feasible = false;
        p.res.reason = flat_line(e.what());
    }
    p.elaborated = true;
}

// Every point of the grid, validated: throws before anything runs.
std::vector<Point> expand(const SweepRequest& req, const PlatformConfig& base, const std::vector<Axis>& axes) {
    // each value alone first, so the message names the grid entry
    for (const Axis& a : axes)
        for (const std::string& v : a.values) {
            PlatformConfig c = base;
            c.set(a.key, v, "--grid");
        }
    size_t total = 1;
    for (const Axis& a : axes) {
        total *= a.values.size();
        if (total > kMaxPoints) throw Error("--grid: more than 100000 points");
    }
    std::vector<Point> pts;
    std::set<std::string> seen;
    for (size_t i = 0; i < total; ++i) {
        Point p = make_point(req, base, axes, i);
        if (!seen.insert(p.config).second) throw Error("--grid: point " + p.label + " repeats an earlier point");
        pts.push_back(std::move(p));
    }
    return pts;
}

json sweep_definition(const SweepRequest& req, const std::vector<Axis>& axes, size_t points) {
    json g = json::array();
    for (const Axis& a : axes) g.push_back({{"key", a.key}, {"values", a.values}});
    json d = {{"platform", req.platform}, {"sets", req.sets}, {"frames", req.frames_set ? req.frames : 0},
              {"grid", g}, {"points", points}};
    if (!req.quality.empty()) {
        d["quality"] = req.quality;
        if (req.quality_gt_scale != 1) d["quality_gt_scale"] = req.quality_gt_scale;
    }
    return d;
}

std::vector<Axis> axes_of(const json& def) {
    std::vector<Axis> axes;
    for (const json& g : def.at("grid")) axes.push_back({g.at("key").get<std::string>(), g.at("values").get<std::vector<std::string>>()});
    return axes;
}

}  // namespace svp::sweep_impl
