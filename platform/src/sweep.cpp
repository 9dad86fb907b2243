#include "sweep.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include "platform_config.h"
#include "resources.h"
#include "run.h"
#include "svp/golden/error.h"

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;

namespace svp {
namespace {

using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------- the grid

struct Axis {
    std::string key;
    std::vector<std::string> values;
};

struct Point {
    size_t index = 0;
    std::vector<std::string> values;  // one per axis
    std::vector<std::string> sets;    // base --set then the grid values
    json config;                      // the resolved platform: identity of the point
    Resources res;
    std::string label;                // "sgm.blocks=3 pl.clock_mhz=150"
};

std::string one_line(std::string s) {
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
        if (!find_key(a.key)) throw Error("--grid '" + g + "': unknown key '" + a.key + "'");
        for (const Axis& b : axes)
            if (b.key == a.key) throw Error("--grid: key '" + a.key + "' is given twice");
        std::stringstream ss(g.substr(eq + 1));
        std::string v;
        while (std::getline(ss, v, ',')) {
            if (v.empty()) throw Error("--grid '" + g + "': empty value");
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

// Every point of the grid, validated: throws before anything runs.
std::vector<Point> expand(const SweepRequest& req, const std::vector<Axis>& axes) {
    std::vector<std::string> base_sets = req.sets;
    const PlatformConfig base = load_platform(req.platform, base_sets);  // validates --platform and --set
    // each value alone first, so the message names the grid entry
    for (const Axis& a : axes)
        for (const std::string& v : a.values) {
            PlatformConfig c = base;
            c.set(a.key, v, "--grid");
        }
    size_t total = 1;
    for (const Axis& a : axes) {
        total *= a.values.size();
        if (total > 100000) throw Error("--grid: more than 100000 points");
    }
    std::vector<Point> pts;
    std::set<std::string> seen;
    for (size_t i = 0; i < total; ++i) {
        Point p;
        p.index = i;
        size_t rest = i;
        p.values.resize(axes.size());
        for (size_t k = axes.size(); k-- > 0;) {  // the first axis varies slowest
            p.values[k] = axes[k].values[rest % axes[k].values.size()];
            rest /= axes[k].values.size();
        }
        p.sets = base_sets;
        PlatformConfig c = base;
        for (size_t k = 0; k < axes.size(); ++k) {
            p.sets.push_back(axes[k].key + "=" + p.values[k]);
            c.set(axes[k].key, p.values[k], "--grid");
            p.label += (k ? " " : "") + axes[k].key + "=" + p.values[k];
        }
        if (req.frames > 0) c.set("firmware.frames", std::to_string(req.frames), "--frames");
        p.config = config_json(c);
        if (!seen.insert(p.config.dump()).second) throw Error("--grid: point " + p.label + " repeats an earlier point");
        try {
            p.res = estimate_resources(c);
        } catch (const Error& e) {
            p.res.feasible = false;
            p.res.reason = one_line(e.what());
        }
        pts.push_back(std::move(p));
    }
    return pts;
}

json sweep_definition(const SweepRequest& req, const std::vector<Axis>& axes, size_t points) {
    json g = json::array();
    for (const Axis& a : axes) g.push_back({{"key", a.key}, {"values", a.values}});
    return {{"platform", req.platform}, {"sets", req.sets}, {"frames", req.frames}, {"grid", g}, {"points", points}};
}

std::vector<Axis> axes_of(const json& def) {
    std::vector<Axis> axes;
    for (const json& g : def.at("grid")) axes.push_back({g.at("key").get<std::string>(), g.at("values").get<std::vector<std::string>>()});
    return axes;
}

// ---------------------------------------------------------------- rows

const std::vector<std::string> kReportColumns = {
    "fps",           "latency_ms.min", "latency_ms.mean",   "latency_ms.max",   "resources.bram18k",
    "resources.bram36", "resources.bram_pct", "resources.lut", "resources.ff", "resources.dsp",
    "power_w.pl",    "power_w.ps",     "power_w.total"};

void flatten_numbers(const std::string& prefix, const json& j, json& out) {
    if (j.is_number()) out[prefix] = j;
    else if (j.is_object())
        for (const auto& [k, v] : j.items()) flatten_numbers(prefix + "." + k, v, out);
}

json number_or_null(const json& r, const std::string& a, const std::string& b = "") {
    if (!r.is_object() || !r.contains(a)) return nullptr;
    const json& v = b.empty() ? r.at(a) : (r.at(a).is_object() && r.at(a).contains(b) ? r.at(a).at(b) : json());
    return v.is_number() ? v : json();
}

json make_row(const Point& p, const std::vector<Axis>& axes, const json* report, const std::string& error, double wall_s) {
    json values = json::object();
    for (const std::string& c : kReportColumns) values[c] = nullptr;
    const Resources& res = p.res;
    values["resources.bram18k"] = res.bram18;
    values["resources.bram36"] = res.bram36;
    values["resources.bram_pct"] = res.bram_pct;
    values["resources.lut"] = res.lut;
    values["resources.ff"] = res.ff;
    values["resources.dsp"] = res.dsp;
    if (report) {
        const json& r = *report;
        values["fps"] = number_or_null(r, "fps");
        for (const char* s : {"min", "mean", "max"}) values[std::string("latency_ms.") + s] = number_or_null(r, "latency_ms", s);
        for (const char* s : {"bram18k", "bram36", "bram_pct", "lut", "ff", "dsp"}) {
            const json v = number_or_null(r, "resources", s);
            if (!v.is_null()) values[std::string("resources.") + s] = v;
        }
        if (r.contains("power_w") && r.at("power_w").is_object())  // its numeric fields, whatever they are
            for (const auto& [k, v] : r.at("power_w").items())
                if (v.is_number() && k != "fps") values["power_w." + k] = v;
        for (const auto& [k, v] : r.items())  // energy per frame, wherever the report puts it
            if (k.rfind("energy", 0) == 0) flatten_numbers(k, v, values);
    }
    json point = json::object();
    for (size_t k = 0; k < axes.size(); ++k) point[axes[k].key] = p.values[k];
    json row = {{"index", p.index},
                {"point", point},
                {"values", values},
                {"feasible", error.empty() && res.feasible},
                {"reason", error.empty() ? res.reason : error},
                {"simulated", report != nullptr},
                {"device", res.device.name},
                {"bram36_capacity", res.device.bram36},
                {"wall_s", wall_s},
                {"config", p.config}};
    if (report) {
        json r = *report;
        r.erase("config");  // it is the row's config
        row["report"] = r;
    }
    return row;
}

std::vector<std::string> columns_of(const std::vector<Axis>& axes, const std::vector<json>& rows) {
    std::vector<std::string> cols;
    for (const Axis& a : axes) cols.push_back(a.key);
    std::set<std::string> fixed(kReportColumns.begin(), kReportColumns.end());
    std::set<std::string> power_extra, other_extra;
    for (const json& r : rows)
        for (const auto& [k, v] : r.at("values").items()) {
            if (fixed.count(k)) continue;
            (k.rfind("power_w.", 0) == 0 ? power_extra : other_extra).insert(k);
        }
    cols.insert(cols.end(), kReportColumns.begin(), kReportColumns.end());
    cols.insert(cols.end(), power_extra.begin(), power_extra.end());
    cols.insert(cols.end(), other_extra.begin(), other_extra.end());
    cols.push_back("feasible");
    cols.push_back("reason");
    return cols;
}

std::string format_number(const json& v) {
    if (v.is_null()) return "";
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (v.is_number_integer()) return v.dump();
    if (!v.is_number()) return v.is_string() ? v.get<std::string>() : v.dump();
    const double d = v.get<double>();
    if (!std::isfinite(d)) return "";
    char b[64];
    if (d == std::floor(d) && std::fabs(d) < 1e15) std::snprintf(b, sizeof b, "%.0f", d);
    else std::snprintf(b, sizeof b, "%.6g", d);
    return b;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string make_csv(const std::vector<Axis>& axes, const std::vector<json>& rows) {
    const std::vector<std::string> cols = columns_of(axes, rows);
    std::string out;
    for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + csv_field(cols[i]);
    out += "\n";
    for (const json& r : rows) {
        for (size_t i = 0; i < cols.size(); ++i) {
            std::string cell;
            if (i < axes.size()) cell = r.at("point").at(cols[i]).get<std::string>();
            else if (cols[i] == "feasible") cell = r.at("feasible").get<bool>() ? "true" : "false";
            else if (cols[i] == "reason") cell = r.at("reason").get<std::string>();
            else if (r.at("values").contains(cols[i])) cell = format_number(r.at("values").at(cols[i]));
            out += (i ? "," : "") + csv_field(cell);
        }
        out += "\n";
    }
    return out;
}

void write_atomic(const fs::path& path, const std::string& text) {
    const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(getpid()));
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) throw Error(tmp.string() + ": cannot write");
        f << text;
        f.flush();
        if (!f) throw Error(tmp.string() + ": write failed");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp);
        throw Error(path.string() + ": cannot replace (" + ec.message() + ")");
    }
}

void write_results(const fs::path& dir, const json& def, const std::string& shard, const std::vector<Axis>& axes,
                   std::vector<json> rows) {
    std::sort(rows.begin(), rows.end(),
              [](const json& a, const json& b) { return a.at("index").get<size_t>() < b.at("index").get<size_t>(); });
    json j = {{"sweep", def}, {"shard", shard}, {"columns", columns_of(axes, rows)}, {"rows", rows}};
    // CSV first: sweep.json is what a resumed sweep trusts
    write_atomic(dir / "sweep.csv", make_csv(axes, rows));
    write_atomic(dir / "sweep.json", j.dump(1) + "\n");
}

json read_sweep_json(const fs::path& file) {
    std::ifstream f(file);
    if (!f) throw Error(file.string() + ": cannot read");
    json j;
    try {
        j = json::parse(f);
    } catch (const json::exception&) {
        throw Error(file.string() + ": not valid JSON");
    }
    if (!j.is_object() || !j.contains("sweep") || !j.contains("rows") || !j.at("rows").is_array())
        throw Error(file.string() + ": not a stereo-vp sweep");
    return j;
}

// ---------------------------------------------------------------- plots

bool numeric(const std::string& s) {
    try {
        parse_number(s, "");
        return true;
    } catch (const Error&) {
        return false;
    }
}

double value(const json& row, const std::string& col) {
    const json& v = row.at("values");
    if (!v.contains(col) || !v.at(col).is_number()) return NAN;
    return v.at(col).get<double>();
}

std::string gp_quote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

std::string num(double d) {
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", d);
    return b;
}

std::string axis_label(const std::string& key) {
    static const std::map<std::string, std::string> labels = {
        {"sgm.blocks", "SGM blocks (sgm.blocks)"},
        {"pl.clock_mhz", "PL clock FCLK0 (MHz, pl.clock_mhz)"},
        {"sgm.disparities", "disparity range D (pixels, sgm.disparities)"},
        {"sgm.window", "census window (pixels, sgm.window)"},
        {"image.width", "image width (pixels)"},
        {"image.height", "image height (pixels)"},
        {"ddr.mt_s", "DDR transfer rate (MT/s, ddr.mt_s)"},
        {"ps.cpu_mhz", "CPU clock (MHz, ps.cpu_mhz)"}};
    auto it = labels.find(key);
    return it != labels.end() ? it->second : key;
}

struct Plotter {
    std::vector<Axis> axes;
    std::vector<json> rows;
    std::string subtitle;  // "640x480, D=92, xc7z020"

    // x of a row on axis k: the value if the axis is numeric, else its ordinal
    bool axis_numeric(size_t k) const {
        for (const std::string& v : axes[k].values)
            if (!numeric(v)) return false;
        return true;
    }
    double x_of(const json& row, size_t k) const {
        const std::string v = row.at("point").at(axes[k].key).get<std::string>();
        if (axis_numeric(k)) return parse_number(v, axes[k].key);
        return double(std::find(axes[k].values.begin(), axes[k].values.end(), v) - axes[k].values.begin());
    }
    std::string xtics(size_t k) const {
        if (axis_numeric(k)) return "";
        std::string t = "set xtics (";
        for (size_t i = 0; i < axes[k].values.size(); ++i) t += (i ? ", " : "") + gp_quote(axes[k].values[i]) + " " + std::to_string(i);
        return t + ")\n";
    }
    // rows grouped by the values of every axis but k, in sweep order
    std::vector<std::pair<std::string, std::vector<const json*>>> series(size_t k) const {
        std::vector<std::pair<std::string, std::vector<const json*>>> out;
        for (const json& r : rows) {
            std::string name;
            for (size_t a = 0; a < axes.size(); ++a)
                if (a != k) name += (name.empty() ? "" : " ") + axes[a].key + "=" + r.at("point").at(axes[a].key).get<std::string>();
            auto it = std::find_if(out.begin(), out.end(), [&](const auto& s) { return s.first == name; });
            if (it == out.end()) out.push_back({name, {}}), it = out.end() - 1;
            it->second.push_back(&r);
        }
        return out;
    }

    static std::string header(const std::string& png, const std::string& title) {
        return "set terminal pngcairo noenhanced size 960,640 font \"sans,11\"\nset output " + gp_quote(png) +
               "\nset title " + gp_quote(title) + "\nset grid\nset key outside bottom center horizontal\nset offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08\n";
    }

    // y against axis k; one line per combination of the other axes; infeasible points crossed
    std::string line_plot(const std::string& png, size_t k, const std::string& ycol, const std::string& title,
                          const std::string& ylabel, bool capacity) const {
        std::string s = header(png, title + " (" + subtitle + ")");
        s += "set xlabel " + gp_quote(axis_label(axes[k].key)) + "\nset ylabel " + gp_quote(ylabel) + "\n" + xtics(k);
        if (axis_numeric(k) && axes[k].key == "sgm.blocks") s += "set xtics 1\n";
        std::string plots;
        const auto ser = series(k);
        int n = 0;
        for (const auto& [name, rs] : ser) {
            std::string data;
            for (const json* r : rs) {
                const double y = value(*r, ycol);
                if (std::isfinite(y)) data += num(x_of(*r, k)) + " " + num(y) + "\n";
            }
            if (data.empty()) continue;
            s += "$S" + std::to_string(n) + " << EOD\n" + data + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$S" + std::to_string(n) +
                     " using 1:2 with linespoints lw 2 pt 7 ps 1.3 title " + gp_quote(name.empty() ? ycol : name);
            ++n;
        }
        std::string inf;
        for (const json& r : rows)
            if (!r.at("feasible").get<bool>() && std::isfinite(value(r, ycol)))
                inf += num(x_of(r, k)) + " " + num(value(r, ycol)) + "\n";
        if (!inf.empty()) {
            s += "$INF << EOD\n" + inf + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$INF using 1:2 with points pt 2 ps 3 lw 3 lc rgb \"#d62728\" title " +
                     gp_quote(capacity ? "does not fit the device" : "infeasible (model prediction)");
        }
        if (capacity) {
            std::map<double, double> cap;
            std::set<std::string> devs;
            for (const json& r : rows) {
                cap[x_of(r, k)] = std::max(cap[x_of(r, k)], r.at("bram36_capacity").get<double>());
                devs.insert(r.at("device").get<std::string>() + ": " + format_number(r.at("bram36_capacity")) + " BRAM36");
            }
            std::string data, dn;
            for (const auto& [x, c] : cap) data += num(x) + " " + num(c) + "\n";
            for (const std::string& d : devs) dn += (dn.empty() ? "" : ", ") + d;
            s += "$CAP << EOD\n" + data + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$CAP using 1:2 with lines dt 2 lw 3 lc rgb \"#d62728\" title " +
                     gp_quote("device capacity (" + dn + ")");
            s += "set yrange [0:*]\nset offsets graph 0.05, graph 0.05, graph 0.08, 0\n";
        }
        if (plots.empty()) return "";
        return s + "plot " + plots + "\n";
    }

    std::string pareto_plot(const std::string& png) const {
        std::string s = header(png, "Total power vs throughput, Pareto front (" + subtitle + ")");
        s += "set xlabel \"throughput (frames/s)\"\nset ylabel \"total power (W, power_w.total)\"\n";
        std::string feas, inf, labels;
        std::vector<std::pair<double, double>> cand;
        for (const json& r : rows) {
            const double f = value(r, "fps"), p = value(r, "power_w.total");
            if (!std::isfinite(f) || !std::isfinite(p)) continue;
            std::string lbl;
            for (const Axis& a : axes) lbl += (lbl.empty() ? "" : " ") + r.at("point").at(a.key).get<std::string>();
            labels += num(f) + " " + num(p) + " " + gp_quote(lbl) + "\n";
            if (r.at("feasible").get<bool>()) {
                feas += num(f) + " " + num(p) + "\n";
                cand.push_back({f, p});
            } else {
                inf += num(f) + " " + num(p) + "\n";
            }
        }
        if (feas.empty() && inf.empty()) return "";
        // Pareto front: max fps, min power, over the feasible points
        std::sort(cand.begin(), cand.end(), [](auto a, auto b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
        std::vector<std::pair<double, double>> front;
        double best = INFINITY;
        for (const auto& c : cand)
            if (c.second < best) front.push_back(c), best = c.second;
        std::reverse(front.begin(), front.end());
        std::string plots;
        if (!feas.empty()) {
            s += "$F << EOD\n" + feas + "EOD\n";
            plots += "$F using 1:2 with points pt 7 ps 1.6 lc rgb \"#1f77b4\" title \"feasible\"";
        }
        if (!inf.empty()) {
            s += "$INF << EOD\n" + inf + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") +
                     "$INF using 1:2 with points pt 2 ps 2.5 lw 3 lc rgb \"#d62728\" title \"infeasible on the device (predicted)\"";
        }
        if (!front.empty()) {
            std::string d;
            for (const auto& f : front) d += num(f.first) + " " + num(f.second) + "\n";
            s += "$P << EOD\n" + d + "EOD\n";
            plots += ", $P using 1:2 with linespoints lw 2 pt 4 ps 2.4 lc rgb \"#2ca02c\" title \"Pareto front (max fps, min power)\"";
        }
        if (rows.size() <= 40) {
            std::string names;
            for (const Axis& a : axes) names += (names.empty() ? "" : " ") + a.key;
            s += "$L << EOD\n" + labels + "EOD\n";
            plots += ", $L using 1:2:3 with labels offset 0,1.2 font \"sans,9\" notitle";
            s += "set label 1 " + gp_quote("labels: " + names) + " at graph 0.01, graph 0.97 font \"sans,9\"\n";
        }
        return s + "plot " + plots + "\n";
    }
};

std::string find_in_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "/usr/bin:/bin");
    std::string d;
    while (std::getline(ss, d, ':')) {
        const fs::path p = fs::path(d.empty() ? "." : d) / name;
        if (access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p.string();
    }
    return "";
}

void write_plots(const fs::path& dir, const std::vector<Axis>& axes, const std::vector<json>& rows_in) {
    if (rows_in.empty() || axes.empty()) return;
    const std::string gnuplot = find_in_path("gnuplot");
    if (gnuplot.empty()) {
        std::fprintf(stderr, "stereo-vp: warning: gnuplot is not installed: no plots (sweep.csv and sweep.json are written)\n");
        return;
    }
    Plotter pl;
    pl.axes = axes;
    pl.rows = rows_in;
    std::sort(pl.rows.begin(), pl.rows.end(),
              [](const json& a, const json& b) { return a.at("index").get<size_t>() < b.at("index").get<size_t>(); });
    {
        const json& c = pl.rows.front().at("config");
        auto get = [&](const char* k) { return c.contains(k) ? c.at(k).get<std::string>() : std::string("?"); };
        auto swept = [&](const char* k) {
            return std::any_of(axes.begin(), axes.end(), [&](const Axis& a) { return a.key == k; });
        };
        pl.subtitle = (swept("image.width") || swept("image.height") ? std::string("image swept")
                                                                       : get("image.width") + "x" + get("image.height"));
        if (!swept("sgm.disparities")) pl.subtitle += ", D=" + get("sgm.disparities");
        if (!swept("platform.device")) pl.subtitle += ", " + get("platform.device");
        if (!swept("pl.clock_mhz")) pl.subtitle += ", " + get("pl.clock_mhz") + " MHz";
    }
    const std::string tag = std::to_string(getpid());
    std::vector<std::pair<fs::path, fs::path>> outputs;  // temp -> final
    std::string script;
    auto add = [&](const std::string& name, const std::function<std::string(const std::string&)>& make) {
        const fs::path fin = dir / name, tmp = dir / ("." + name + ".tmp-" + tag);
        const std::string s = make(tmp.string());
        if (s.empty()) return;
        script += s + "set output\nunset label\nset xtics autofreq\nset autoscale\n\n";
        outputs.push_back({tmp, fin});
    };
    for (size_t k = 0; k < axes.size(); ++k) {
        if (axes[k].key == "sgm.blocks")
            add("fps_vs_sgm_blocks.png", [&](const std::string& p) {
                return pl.line_plot(p, k, "fps", "Throughput vs SGM blocks", "throughput (frames/s)", false);
            });
        if (axes[k].key == "pl.clock_mhz")
            add("fps_vs_pl_clock_mhz.png", [&](const std::string& p) {
                return pl.line_plot(p, k, "fps", "Throughput vs PL clock", "throughput (frames/s)", false);
            });
    }
    add("power_vs_fps.png", [&](const std::string& p) { return pl.pareto_plot(p); });
    std::string first = axes[0].key;
    std::replace(first.begin(), first.end(), '.', '_');
    add("bram36_vs_" + first + ".png", [&](const std::string& p) {
        return pl.line_plot(p, 0, "resources.bram36", "BRAM36 used vs " + axes[0].key, "BRAM36 tiles (resources.bram36)", true);
    });
    if (outputs.empty()) return;

    const fs::path gp = dir / (".sweep-plots.gp.tmp-" + tag), log = dir / (".sweep-plots.log.tmp-" + tag);
    write_atomic(gp, script);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::string gps = gp.string();
    char* argv[] = {const_cast<char*>(gnuplot.c_str()), const_cast<char*>(gps.c_str()), nullptr};
    pid_t pid = 0;
    int status = 0;
    const int rc = posix_spawn(&pid, gnuplot.c_str(), &fa, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc == 0)
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
    std::string first_err;
    {
        std::ifstream f(log);
        std::string l;
        while (std::getline(f, l))
            if (first_err.empty() && l.find_first_not_of(" \t") != std::string::npos && l.find("arning") == std::string::npos)
                first_err = l;
    }
    std::error_code ec;
    fs::remove(gp, ec);
    fs::remove(log, ec);
    if (rc != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "stereo-vp: warning: gnuplot failed (%s): no plots\n",
                     rc ? std::strerror(rc) : one_line(first_err).c_str());
        for (const auto& o : outputs) fs::remove(o.first, ec);
        return;
    }
    std::string names;
    for (const auto& [tmp, fin] : outputs) {
        fs::rename(tmp, fin, ec);
        if (!ec) names += " " + fin.filename().string();
    }
    std::fprintf(stderr, "sweep: plots:%s\n", names.c_str());
}

// ---------------------------------------------------------------- running

struct Child {
    size_t point;
    fs::path result, log;
    Clock::time_point t0;
};

[[noreturn]] void child_main(const SweepRequest& req, const Point& p, const fs::path& result, const fs::path& log) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
    }
    json out;
    const auto t0 = Clock::now();
    try {
        RunRequest rr;
        rr.platform = req.platform;
        rr.sets = p.sets;
        rr.frames = req.frames;
        rr.quiet = true;
        rr.write_images = false;
        rr.ignore_capacity = true;  // simulate what would not fit: the row still says infeasible
        out["report"] = run_platform(rr);
    } catch (const std::exception& e) {
        out["error"] = one_line(e.what());
    } catch (...) {
        out["error"] = "unknown error";
    }
    out["wall_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
    {
        const fs::path tmp = result.string() + ".part";
        std::ofstream f(tmp);
        f << out.dump();
        f.close();
        if (f) std::rename(tmp.c_str(), result.c_str());
    }
    std::fflush(nullptr);
    _exit(0);
}

std::string last_line(const fs::path& file) {
    std::ifstream f(file);
    std::string l, last;
    while (std::getline(f, l))
        if (l.find_first_not_of(" \t") != std::string::npos) last = l;
    return one_line(last);
}

void parse_shard(const std::string& s, size_t& k, size_t& n) {
    const auto slash = s.find('/');
    auto bad = [&] { return Error("--shard '" + s + "': expected K/N with 1 <= K <= N"); };
    if (slash == std::string::npos) throw bad();
    try {
        size_t a = 0, b = 0;
        const long kk = std::stol(s.substr(0, slash), &a), nn = std::stol(s.substr(slash + 1), &b);
        if (a != slash || b != s.size() - slash - 1 || kk < 1 || nn < 1 || kk > nn) throw bad();
        k = size_t(kk);
        n = size_t(nn);
    } catch (const std::logic_error&) {
        throw bad();
    }
}

fs::path prepare_out(const std::string& out) {
    if (out.empty()) throw Error("sweep: --out DIR is required");
    const fs::path p = fs::absolute(out);
    if (fs::exists(p) && !fs::is_directory(p)) throw Error(out + ": exists and is not a folder");
    if (!fs::is_directory(p.parent_path())) throw Error(out + ": parent folder " + p.parent_path().string() + " does not exist");
    return p;
}

void run_merge(const SweepRequest& req) {
    if (!req.grid.empty() || !req.sets.empty() || !req.platform.empty() || !req.shard.empty() || req.frames)
        throw Error("sweep --merge joins finished shards: it takes only the shard folders and --out");
    const fs::path out = prepare_out(req.out);
    json def;
    std::string def_from;
    std::map<size_t, json> rows;
    std::map<size_t, std::string> from;
    for (const std::string& d : req.merge) {
        const fs::path f = fs::path(d) / "sweep.json";
        if (!fs::is_regular_file(f)) throw Error(d + ": no sweep.json (not a sweep output folder)");
        const json j = read_sweep_json(f);
        if (def.is_null()) def = j.at("sweep"), def_from = d;
        else if (j.at("sweep") != def)
            throw Error(d + " is not a shard of the same sweep as " + def_from + " (grid, --set, --platform or --frames differ)");
        for (const json& r : j.at("rows")) {
            const size_t i = r.at("index").get<size_t>();
            auto it = rows.find(i);
            if (it == rows.end()) rows[i] = r, from[i] = d;
            else if (it->second.at("config") != r.at("config"))
                throw Error(d + " and " + from[i] + " disagree on point " + std::to_string(i + 1));
        }
    }
    const std::vector<Axis> axes = axes_of(def);
    const size_t total = def.at("points").get<size_t>();
    for (size_t i = 0; i < total; ++i)
        if (!rows.count(i)) {
            // name the missing point
            std::string label;
            size_t rest = i;
            std::vector<std::string> v(axes.size());
            for (size_t k = axes.size(); k-- > 0;) v[k] = axes[k].values[rest % axes[k].values.size()], rest /= axes[k].values.size();
            for (size_t k = 0; k < axes.size(); ++k) label += (k ? " " : "") + axes[k].key + "=" + v[k];
            throw Error("merge: point " + std::to_string(i + 1) + " of " + std::to_string(total) + " (" + label +
                        ") is in none of the folders (a shard missing or unfinished?)");
        }
    std::vector<json> all;
    for (auto& [i, r] : rows)
        if (i < total) all.push_back(r);
    fs::create_directories(out);
    write_results(out, def, "", axes, all);
    std::fprintf(stderr, "sweep: merged %zu points from %zu folders into %s/sweep.csv\n", all.size(), req.merge.size(),
                 req.out.c_str());
    write_plots(out, axes, all);
}

}  // namespace

void run_sweep(const SweepRequest& req) {
    if (!req.merge.empty()) return run_merge(req);
    if (req.grid.empty()) throw Error("sweep: give at least one --grid KEY=V1,V2,... (or --merge DIR...)");
    if (req.frames < 0) throw Error("--frames " + std::to_string(req.frames) + ": must be >= 1");
    if (req.jobs < 0) throw Error("--jobs " + std::to_string(req.jobs) + ": must be >= 1");
    size_t shard_k = 1, shard_n = 1;
    if (!req.shard.empty()) parse_shard(req.shard, shard_k, shard_n);
    const fs::path out = prepare_out(req.out);

    // everything validated before anything runs or is written
    const std::vector<Axis> axes = parse_grid(req.grid);
    const std::vector<Point> points = expand(req, axes);
    const json def = sweep_definition(req, axes, points.size());

    // resume: rows of a previous run of this sweep, matched by resolved configuration
    std::map<std::string, size_t> by_config;
    for (const Point& p : points) by_config[p.config.dump()] = p.index;
    std::map<size_t, json> done;
    const fs::path json_file = out / "sweep.json";
    if (fs::exists(json_file)) {
        const json old = read_sweep_json(json_file);
        size_t foreign = 0;
        std::string example;
        for (const json& r : old.at("rows")) {
            auto it = r.contains("config") ? by_config.find(r.at("config").dump()) : by_config.end();
            if (it == by_config.end()) {
                if (!foreign++ && r.contains("point")) {
                    for (const auto& [k, v] : r.at("point").items()) example += (example.empty() ? "" : " ") + k + "=" + v.get<std::string>();
                }
                continue;
            }
            json row = r;
            const Point& p = points[it->second];
            row["index"] = p.index;
            json point = json::object();
            for (size_t k = 0; k < axes.size(); ++k) point[axes[k].key] = p.values[k];
            row["point"] = point;
            done[p.index] = row;
        }
        if (foreign)
            throw Error(json_file.string() + " holds " + std::to_string(foreign) + " point(s) that are not in this sweep (e.g. " +
                        (example.empty() ? std::string("another configuration") : example) +
                        "); use another --out or remove it");
    }

    std::vector<size_t> todo;
    size_t mine = 0, skipped = 0;
    for (const Point& p : points) {
        if (p.index % shard_n != shard_k - 1) continue;
        ++mine;
        if (done.count(p.index)) ++skipped;
        else todo.push_back(p.index);
    }
    const int jobs = req.jobs > 0 ? req.jobs : std::max(1, int(std::thread::hardware_concurrency()));
    fs::create_directories(out);
    if (skipped)
        std::fprintf(stderr, "sweep: skipped %zu of %zu points already in %s\n", skipped, mine, json_file.string().c_str());
    std::fprintf(stderr, "sweep: %zu point(s) to run%s, %d at a time\n", todo.size(),
                 shard_n > 1 ? (" (shard " + req.shard + " of " + std::to_string(points.size()) + ")").c_str() : "", jobs);

    auto all_rows = [&] {
        std::vector<json> v;
        for (auto& [i, r] : done) v.push_back(r);
        return v;
    };
    const std::string shard = shard_n > 1 ? req.shard : "";
    write_results(out, def, shard, axes, all_rows());

    const auto t_start = Clock::now();
    const fs::path tmpdir = fs::temp_directory_path();
    std::map<pid_t, Child> running;
    size_t next = 0, finished = skipped;
    while (next < todo.size() || !running.empty()) {
        while (next < todo.size() && int(running.size()) < jobs) {
            const Point& p = points[todo[next++]];
            const std::string stem = "svp-sweep-" + std::to_string(getpid()) + "-" + std::to_string(p.index);
            Child c{p.index, tmpdir / (stem + ".json"), tmpdir / (stem + ".log"), Clock::now()};
            std::fflush(nullptr);
            const pid_t pid = fork();
            if (pid < 0) throw Error(std::string("fork failed: ") + std::strerror(errno));
            if (pid == 0) child_main(req, p, c.result, c.log);
            running[pid] = c;
        }
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) {
            if (errno == EINTR) continue;
            throw Error(std::string("waitpid failed: ") + std::strerror(errno));
        }
        auto it = running.find(pid);
        if (it == running.end()) continue;
        const Child c = it->second;
        running.erase(it);
        const Point& p = points[c.point];
        const double wall = std::chrono::duration<double>(Clock::now() - c.t0).count();

        json result;
        std::string error;
        if (fs::exists(c.result)) {
            std::ifstream f(c.result);
            try {
                result = json::parse(f);
            } catch (const json::exception&) {
                error = "simulation wrote an unreadable result";
            }
        } else {
            const std::string tail = last_line(c.log);
            error = WIFSIGNALED(status) ? "simulation crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                                        : "simulation exited with status " + std::to_string(WEXITSTATUS(status));
            if (!tail.empty()) error += ": " + tail;
        }
        std::error_code ec;
        fs::remove(c.result, ec);
        fs::remove(c.log, ec);
        if (result.contains("error")) error = result.at("error").get<std::string>();
        const json* report = result.contains("report") ? &result.at("report") : nullptr;
        json row = make_row(p, axes, report, error, wall);
        done[p.index] = row;
        write_results(out, def, shard, axes, all_rows());

        ++finished;
        std::string what;
        const json& fps = row.at("values").at("fps");
        if (fps.is_number()) {
            char b[48];
            std::snprintf(b, sizeof b, "%.3g fps", fps.get<double>());
            what = b;
        }
        if (!error.empty()) what += (what.empty() ? "" : " ") + std::string("failed: ") + error;
        else if (!row.at("feasible").get<bool>()) what += " (infeasible: " + row.at("reason").get<std::string>() + ")";
        std::fprintf(stderr, "[%zu/%zu] %s: %s\n", finished, mine, p.label.c_str(), what.c_str());
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t_start).count();
    std::fprintf(stderr, "sweep: %zu point(s) in %.1f s (%zu run, %zu skipped); results in %s\n", mine, wall, todo.size(),
                 skipped, (out / "sweep.csv").string().c_str());
    write_plots(out, axes, all_rows());
}

namespace cli {

void add_sweep_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("sweep", "design-space sweep: run the platform over a grid of keys (one process per point)");
    auto req = std::make_shared<SweepRequest>();
    cmd->add_option("--platform", req->platform, "platform description: YAML or a Vivado .hwh (default platform/zedboard.yml)");
    cmd->add_option("--set", req->sets, "KEY=VALUE override fixed for every point");
    cmd->add_option("--grid", req->grid, "KEY=V1,V2,... swept key (repeatable: cartesian product, first slowest)");
    cmd->add_option("--frames", req->frames, "disparity frames per point (firmware.frames)");
    cmd->add_option("--jobs", req->jobs, "points run in parallel (default: number of cores)");
    cmd->add_option("--shard", req->shard, "K/N: run every N-th point starting at point K (1-based)");
    cmd->add_option("--merge", req->merge, "join the sweep.json of these shard folders into --out");
    cmd->add_option("--out", req->out, "output folder (sweep.csv, sweep.json, *.png)")->required();
    cmd->callback([=] { run_sweep(*req); });
}

}  // namespace cli
}  // namespace svp
