// The decision space of `explore` (--grid) and its objectives (--objectives).
#include <cmath>
#include "apps/explore/internal.h"
#include "elab/platform_config.h"
#include "svp/golden/error.h"

namespace svp::explore_impl {

namespace {

// A bare KEY takes the registry's range only when it is this short (bases,
// strides and the like span billions: give those a range).
constexpr double kMaxRegistryValues = 1000;

std::string number_text(double v, bool integer) {
    char b[64];
    if (integer) std::snprintf(b, sizeof b, "%lld", (long long)std::llround(v));
    else std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

std::vector<std::string> registry_values(const KeySpec& k, const std::string& g) {
    const std::string hint = "; give its values: --grid " + g + "=V1,V2,... or " + g + "=LO:HI[:STEP]";
    switch (k.kind) {
        case KeySpec::Flag:
            return {"false", "true"};
        case KeySpec::Text:
            if (k.choices.empty()) throw Error("--grid '" + g + "': " + g + " is free text, it has no list of values" + hint);
            return k.choices;
        case KeySpec::Int: {
            if (!k.choices.empty()) return k.choices;
            if (k.max - k.min + 1 > kMaxRegistryValues)
                throw Error("--grid '" + g + "': the range of " + g + " [" + number_text(k.min, true) + ", " +
                            number_text(k.max, true) + "] has more than " + number_text(kMaxRegistryValues, true) +
                            " values" + hint);
            std::vector<std::string> v;
            for (double x = k.min; x <= k.max; ++x) v.push_back(number_text(x, true));
            return v;
        }
        case KeySpec::Real:
            throw Error("--grid '" + g + "': " + g + " is a real number; give its values: --grid " + g + "=V1,V2,... or " + g +
                        "=LO:HI:STEP");
    }
    return {};
}

// LO:HI[:STEP] (STEP 1 for whole numbers; a real key needs one).
std::vector<std::string> range_values(const KeySpec& k, const std::string& g, const std::string& r) {
    auto bad = [&](const std::string& why) { return Error("--grid '" + g + "': " + why); };
    if (k.kind != KeySpec::Int && k.kind != KeySpec::Real) throw bad(k.key + " is not a number: give its values V1,V2,...");
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t c; (c = r.find(':', start)) != std::string::npos; start = c + 1) parts.push_back(r.substr(start, c - start));
    parts.push_back(r.substr(start));
    if (parts.size() < 2 || parts.size() > 3) throw bad("expected KEY=LO:HI or KEY=LO:HI:STEP");
    const double lo = parse_number(parts[0], "--grid " + k.key + " LO"), hi = parse_number(parts[1], "--grid " + k.key + " HI");
    const bool integer = k.kind == KeySpec::Int;
    if (parts.size() == 2 && !integer) throw bad(k.key + " is a real number: give a step, LO:HI:STEP");
    const double step = parts.size() == 3 ? parse_number(parts[2], "--grid " + k.key + " STEP") : 1.0;
    if (!(step > 0)) throw bad("STEP must be > 0");
    if (hi < lo) throw bad("HI is below LO");
    if (integer && (lo != std::floor(lo) || step != std::floor(step))) throw bad(k.key + " takes whole numbers: LO and STEP must be whole");
    const double n = std::floor((hi - lo) / step * (1 + 1e-12) + 1e-9) + 1;
    if (n > double(sweep_impl::kMaxPoints)) throw bad("more than 100000 values");
    std::vector<std::string> v;
    for (double i = 0; i < n; ++i) v.push_back(number_text(lo + i * step, integer));
    return v;
}

}  // namespace

std::vector<Axis> parse_space(const std::vector<std::string>& grid, const PlatformConfig& base) {
    if (grid.empty()) throw Error("explore: give at least one --grid KEY, KEY=V1,V2,... or KEY=LO:HI[:STEP]");
    std::vector<Axis> axes;
    double total = 1;
    for (const std::string& g : grid) {
        const auto eq = g.find('=');
        Axis a;
        a.key = g.substr(0, eq);
        if (a.key.empty() || (eq != std::string::npos && eq + 1 == g.size()))
            throw Error("--grid '" + g + "': expected KEY, KEY=V1,V2,... or KEY=LO:HI[:STEP]");
        const KeySpec* k = find_key(a.key);
        if (!k) throw Error("--grid '" + g + "': unknown key '" + a.key + "'" + did_you_mean_key(a.key));
        for (const Axis& b : axes)
            if (b.key == a.key) throw Error("--grid: key '" + a.key + "' is given twice");
        if (eq == std::string::npos) {
            a.values = registry_values(*k, a.key);
        } else if (g.find(':', eq) != std::string::npos && g.find(',', eq) == std::string::npos) {
            a.values = range_values(*k, g, g.substr(eq + 1));
        } else {
            const std::string list = g.substr(eq + 1);
            size_t start = 0;
            for (;;) {
                const size_t c = list.find(',', start);
                const std::string v = list.substr(start, c == std::string::npos ? std::string::npos : c - start);
                if (v.empty()) throw Error("--grid '" + g + "': empty value");
                a.values.push_back(v);
                if (c == std::string::npos) break;
                start = c + 1;
            }
        }
        // every value in the key's range on the base configuration, none twice (numbers by value)
        for (size_t i = 0; i < a.values.size(); ++i) {
            PlatformConfig c = base;
            c.set(a.key, a.values[i], "--grid");
            a.values[i] = c.text(a.key);  // as the resolved configuration holds it (flags: true/false)
            for (size_t j = 0; j < i; ++j) {
                bool same = a.values[j] == a.values[i];
                if (!same && (k->kind == KeySpec::Int || k->kind == KeySpec::Real))
                    same = parse_number(a.values[j], a.key) == parse_number(a.values[i], a.key);
                if (same) throw Error("--grid '" + g + "': value '" + a.values[i] + "' is given twice");
            }
        }
        total *= double(a.values.size());
        if (total > double(sweep_impl::kMaxPoints))
            throw Error("--grid: the space has more than 100000 designs (the most a record file holds); narrow the ranges");
        axes.push_back(std::move(a));
    }
    return axes;
}

namespace {
struct KnownObjective {
    const char* name;
    const char* column;
    bool maximise;
    const char* unit;
};
// The quality columns come from `sweep --quality SET` (bad pixels, RMSE, invalid share of a data set).
const KnownObjective kObjectives[] = {
    {"fps", "fps", true, "frames/s"},
    {"power", "power_w.total", false, "W"},
    {"energy", "power_w.energy_per_frame_mj", false, "mJ/frame"},
    {"latency", "latency_ms.mean", false, "ms"},
    {"bram", "resources.bram36", false, "BRAM36"},
    {"lut", "resources.lut", false, "LUT"},
    {"ff", "resources.ff", false, "FF"},
    {"dsp", "resources.dsp", false, "DSP"},
    {"bad5", "quality.bad5", false, "%"},
    {"bad1", "quality.bad1", false, "%"},
    {"rmse", "quality.rmse", false, "px"},
    {"invalid_pct", "quality.invalid_pct", false, "%"},
};
}  // namespace

std::string known_objectives() {
    std::string s;
    for (const KnownObjective& o : kObjectives) s += (s.empty() ? "" : ", ") + std::string(o.name);
    return s;
}

std::vector<Objective> parse_objectives(const std::string& list) {
    std::vector<Objective> objs;
    size_t start = 0;
    for (;;) {
        const size_t c = list.find(',', start);
        const std::string n = list.substr(start, c == std::string::npos ? std::string::npos : c - start);
        const KnownObjective* k = nullptr;
        for (const KnownObjective& o : kObjectives)
            if (n == o.name) k = &o;
        if (!k)
            throw Error("--objectives '" + list + "': unknown objective '" + n + "' (known: " + known_objectives() + ")");
        for (const Objective& o : objs)
            if (o.name == n) throw Error("--objectives '" + list + "': '" + n + "' is given twice");
        const std::string column = k->column;
        objs.push_back({n, column, k->maximise, k->unit});
        if (c == std::string::npos) break;
        start = c + 1;
    }
    if (objs.size() < 2) throw Error("--objectives '" + list + "': give two or more (NSGA-II searches for a Pareto front)");
    return objs;
}

}  // namespace svp::explore_impl
