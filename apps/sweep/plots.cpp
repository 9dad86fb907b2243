// The gnuplot plots of a sweep: fps and a six-panel summary (fps with the camera
// rate, power, energy per frame, latency, BRAM against capacity, LUTs) against
// every swept key; the Pareto front; BRAM; each as PNG and SVG, the script kept
// beside them. Words, series styles and the Pareto style: apps/plot_style.h.
#include "apps/sweep/internal.h"
#include "apps/plot_style.h"
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
extern char** environ;

namespace svp::sweep_impl {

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
        if (c == '\n') {  // a line break of a title
            q += "\\n";
            continue;
        }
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
        {"sgm.blocks", "SGM blocks (count, sgm.blocks)"},
        {"pl.clock_mhz", "PL clock FCLK0 (MHz, pl.clock_mhz)"},
        {"sgm.disparities", "Disparity range D (pixels, sgm.disparities)"},
        {"sgm.window", "Census window (pixels, sgm.window)"},
        {"image.width", "Image width (pixels, image.width)"},
        {"image.height", "Image height (pixels, image.height)"},
        {"ddr.mt_s", "DDR transfer rate (MT/s, ddr.mt_s)"},
        {"ddr.read_latency_ns", "DDR read latency (ns, ddr.read_latency_ns)"},
        {"ps.cpu_mhz", "CPU clock (MHz, ps.cpu_mhz)"}};
    auto it = labels.find(key);
    return it != labels.end() ? it->second : key + " (value)";
}

// Every plot: the legend outside the graph, at its right (never over the data or an axis
// label), ranges of the quantities from 0 (all of them are non-negative: "[0:*]", and no
// offset at the bottom, which would push gnuplot's axis below 0), room at the top for labels.
const char* const kKey = "set key outside right top vertical Left reverse noautotitle spacing 1.3 width 2 font \",11\"\n";
const char* const kOffsets = "set offsets graph 0.05, graph 0.05, graph 0.1, 0\n";
// reference lines (camera rate, device capacity): red, dashed unlike any series (plot_style.h)
const char* const kReference = "with lines dt (10,6) lw 2 lc rgb \"#d62728\"";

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
    // the x axis of key k: its label, ticks (every value of a short numeric axis, the values of a
    // non-numeric one at their ordinals) and range (from 0 at the lowest for a numeric key)
    std::string x_axis(size_t k) const {
        std::string s = "set xlabel " + gp_quote(axis_label(axes[k].key)) + "\n";
        if (!axis_numeric(k)) {
            s += "set xtics (";
            for (size_t i = 0; i < axes[k].values.size(); ++i) s += (i ? ", " : "") + gp_quote(axes[k].values[i]) + " " + std::to_string(i);
            return s + ")\nset xrange [-0.5:" + num(double(axes[k].values.size()) - 0.5) + "]\n";
        }
        if (axes[k].values.size() <= 12) {
            std::vector<double> v;
            for (const std::string& x : axes[k].values) v.push_back(parse_number(x, axes[k].key));
            std::sort(v.begin(), v.end());
            s += "set xtics (";
            for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
            s += ")\n";
        }
        return s + "set xrange [0<*:*]\n";
    }
    // the point's keys but k (all of them for k = npos), as a label: "blocks=2, 150 MHz"
    std::string label_of(const json& r, size_t k = std::string::npos) const {
        std::vector<std::pair<std::string, std::string>> kv;
        for (size_t a = 0; a < axes.size(); ++a)
            if (a != k) kv.push_back({axes[a].key, r.at("point").at(axes[a].key).get<std::string>()});
        return plot::point_label(kv);
    }
    // rows grouped by the values of every axis but k, in sweep order
    std::vector<std::pair<std::string, std::vector<const json*>>> series(size_t k) const {
        std::vector<std::pair<std::string, std::vector<const json*>>> out;
        for (const json& r : rows) {
            const std::string name = label_of(r, k);
            auto it = std::find_if(out.begin(), out.end(), [&](const auto& s) { return s.first == name; });
            if (it == out.end()) out.push_back({name, {}}), it = out.end() - 1;
            it->second.push_back(&r);
        }
        return out;
    }

    // the terminal follows the output's name: PNG, or SVG for a file the user can restyle and scale
    static std::string terminal(const std::string& out, int w, int h) {
        const bool svg = out.size() > 4 && out.compare(out.size() - 4, 4, ".svg") == 0;
        return std::string(svg ? "set terminal svg noenhanced size " : "set terminal pngcairo noenhanced size ") +
               std::to_string(w) + "," + std::to_string(h) + " font \"sans,12\"" + (svg ? " background rgb \"white\"" : "") +
               "\nset output " + gp_quote(out) + "\n";
    }
    // "x y" lines of one series (its finite values of `ycol` against axis k), gnuplot inline data
    std::string xy_data(const std::vector<const json*>& rs, size_t k, const std::string& ycol) const {
        std::string data;
        for (const json* r : rs) {
            const double y = value(*r, ycol);
            if (std::isfinite(y)) data += num(x_of(*r, k)) + " " + num(y) + "\n";
        }
        return data;
    }
    static std::string header(const std::string& out, const std::string& title) {
        return terminal(out, 1200, 675) + "set title " + gp_quote(title) + "\nset grid\n" + kKey + kOffsets;
    }

    // One panel of a summary: `ycol` against axis k, a line per combination of the other keys
    // (up to 8, in the figure's one legend; more are drawn as points, no legend, so labels never
    // pile up), optional dashed reference lines named on the line itself. The first panel drawn
    // places the legend, for all of them, at the bottom of the figure below every axis label.
    std::string panel(size_t k, const std::string& ycol, const std::string& title, const std::vector<std::pair<double, std::string>>& refs,
                      bool& key_drawn) const {
        std::string s = "set title " + gp_quote(title) + "\n" + x_axis(k) + "set ylabel " + gp_quote(plot::quantity_label(ycol)) + "\n";
        const auto ser = series(k);
        const bool cloud = ser.size() > size_t(plot::kSeriesCount);
        s += "set yrange [0:*]\n";
        std::string plots;
        int n = 0;
        for (const auto& [name, rs] : ser) {
            const std::string data = xy_data(rs, k, ycol);
            if (data.empty()) continue;
            const std::string v = "$P" + std::to_string(n);
            s += v + " << EOD\n" + data + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + v +
                     (cloud ? " using 1:2 with points pt 7 ps 1 lc rgb \"#801f77b4\" notitle"
                            : " using 1:2 with linespoints " + plot::gp_series_style(n) + " title " +
                                  gp_quote(name.empty() ? plot::quantity_label(ycol) : name));
            ++n;
        }
        if (plots.empty()) return "";
        const bool legend = !cloud && ser.size() > 1 && !key_drawn;
        s += legend ? "set key at screen 0.5, screen 0.012 center bottom horizontal Left reverse maxrows 2 font \",11\"\n" : "unset key\n";
        key_drawn |= legend;
        int l = 2;
        for (const auto& [y, what] : refs) {
            plots += ", " + num(y) + " " + kReference + " notitle";
            s += "set label " + std::to_string(l++) + " " + gp_quote(what) + " at graph 0.02, first " + num(y) +
                 " left offset 0,0.7 textcolor rgb \"#d62728\" font \",10\"\n";
        }
        return s + "plot " + plots + "\nunset label\nset xtics autofreq\nset xrange [*:*]\n";
    }

    // fps, power, energy per frame, latency and resources against one swept key, one figure:
    // fixed margins, the bottom 8 % for the shared legend (or the note of a cloud of points)
    std::string summary_plot(const std::string& out, size_t k, double camera_fps) const {
        std::string s = terminal(out, 1500, 1000) + "set grid\n" + kOffsets + "set multiplot layout 2,3 title " +
                        gp_quote(axes[k].key + " swept (" + subtitle + ")") + " margins 0.065, 0.985, 0.14, 0.92 spacing 0.075, 0.13\n";
        const size_t n_series = series(k).size();
        if (n_series > size_t(plot::kSeriesCount))
            s += "set label 1 " + gp_quote(std::to_string(n_series) + " combinations of the other keys, drawn as points") +
                 " at screen 0.5, screen 0.02 center font \",11\"\n";
        std::vector<std::pair<double, std::string>> cam;
        if (camera_fps > 0) cam.push_back({camera_fps, "camera rate"});
        bool key = false;
        const std::string p[] = {panel(k, "fps", "throughput", cam, key),
                                 panel(k, "power_w.total", "total power", {}, key),
                                 panel(k, "power_w.energy_per_frame_mj", "energy per frame", {}, key),
                                 panel(k, "latency_ms.mean", "latency, capture to display (mean)", {}, key),
                                 panel(k, "resources.bram_pct", "BRAM used", {{100, "device capacity"}}, key),
                                 panel(k, "resources.lut", "LUTs used", {}, key)};
        std::string body;
        for (const std::string& x : p) body += x.empty() ? "set multiplot next\n" : x;
        return s + body + "unset multiplot\n";
    }

    // y against axis k; one line per combination of the other axes; infeasible points crossed
    std::string line_plot(const std::string& out, size_t k, const std::string& ycol, const std::string& title, bool capacity) const {
        std::string s = header(out, title + " (" + subtitle + ")");
        s += x_axis(k) + "set ylabel " + gp_quote(plot::quantity_label(ycol)) + "\nset yrange [0:*]\n";
        std::string plots;
        const auto ser = series(k);
        const bool cloud = ser.size() > size_t(plot::kSeriesCount);  // too many for a legend: points, one colour
        int n = 0;
        for (const auto& [name, rs] : ser) {
            const std::string data = xy_data(rs, k, ycol);
            if (data.empty()) continue;
            s += "$S" + std::to_string(n) + " << EOD\n" + data + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$S" + std::to_string(n) +
                     (cloud ? std::string(" using 1:2 with points pt 7 ps 1.2 lc rgb \"#801f77b4\"") +
                                  (n ? " notitle" : " title " + gp_quote(std::to_string(ser.size()) + " combinations of the other keys"))
                            : " using 1:2 with linespoints " + plot::gp_series_style(n) + " title " +
                                  gp_quote(name.empty() ? plot::quantity_label(ycol) : name));
            ++n;
        }
        std::string inf;
        for (const json& r : rows)
            if (!r.at("feasible").get<bool>() && std::isfinite(value(r, ycol)))
                inf += num(x_of(r, k)) + " " + num(value(r, ycol)) + "\n";
        if (!inf.empty()) {
            s += "$INF << EOD\n" + inf + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$INF using 1:2 " + plot::gp_infeasible_style() + " title " +
                     gp_quote(capacity ? "does not fit the device" : "does not fit the device (model prediction)");
        }
        if (capacity) {
            std::map<double, double> cap;
            std::set<std::string> devs;
            for (const json& r : rows) {
                cap[x_of(r, k)] = std::max(cap[x_of(r, k)], r.at("bram36_capacity").get<double>());
                devs.insert(r.at("device").get<std::string>() + ": " + format_number(r.at("bram36_capacity")));
            }
            std::string data, dn;
            for (const auto& [x, c] : cap) data += num(x) + " " + num(c) + "\n";
            for (const std::string& d : devs) dn += (dn.empty() ? "" : ", ") + d;
            s += "$CAP << EOD\n" + data + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$CAP using 1:2 " + kReference + " title " +
                     gp_quote("capacity (" + dn + ")");
        }
        if (plots.empty()) return "";
        return s + "plot " + plots + "\n";
    }

    // power against fps: the feasible points dominated or on the front (max fps, min power,
    // the front's staircase), the infeasible ones crossed; labels naming the keys where they fit
    std::string pareto_plot(const std::string& out) const {
        std::string s = header(out, "Total power vs throughput, Pareto front (" + subtitle + ")");
        s += "set xlabel " + gp_quote(plot::quantity_label("fps")) + "\nset ylabel " + gp_quote(plot::quantity_label("power_w.total")) +
             "\nset xrange [0:*]\nset yrange [0:*]\nset offsets 0, graph 0.05, graph 0.1, 0\n";
        struct P {
            double f, p;
            const json* r;
            bool front = false;
        };
        std::vector<P> pts;
        for (const json& r : rows) {
            const double f = value(r, "fps"), p = value(r, "power_w.total");
            if (std::isfinite(f) && std::isfinite(p)) pts.push_back({f, p, &r});
        }
        if (pts.empty()) return "";
        // the front: the feasible points no other feasible point beats on both (more fps, less power)
        std::vector<std::pair<double, double>> front;
        for (P& a : pts) {
            if (!a.r->at("feasible").get<bool>()) continue;
            a.front = std::none_of(pts.begin(), pts.end(), [&](const P& b) {
                return &b != &a && b.r->at("feasible").get<bool>() && b.f >= a.f && b.p <= a.p && (b.f > a.f || b.p < a.p);
            });
            if (a.front) front.push_back({a.f, a.p});
        }
        std::string dom, inf, fr, stair;
        std::map<plot::Side, std::string> labels;  // the labels' data, by side
        double fmax = 0, pmax = 0;
        for (const P& a : pts) {
            const std::string xy = num(a.f) + " " + num(a.p) + "\n";
            (!a.r->at("feasible").get<bool>() ? inf : a.front ? fr : dom) += xy;
            fmax = std::max(fmax, a.f), pmax = std::max(pmax, a.p);
        }
        for (const auto& [x, y] : plot::staircase(front, true, false)) stair += num(x) + " " + num(y) + "\n";
        // labels where they overlap no label or point (1200 x 675 px, ~870 x 500 of graph)
        plot::LabelPlacer lp;
        lp.x_span = fmax * 1.05, lp.y_span = pmax * 1.1, lp.graph_w = 870, lp.graph_h = 500, lp.sides = plot::label_sides(true, false);
        for (const P& a : pts) lp.points.push_back({a.f, a.p});
        size_t unlabelled = 0;
        // the front's, spread along it (plot::spread_order), then, in a small sweep (12 points at
        // most), the others' (in a larger one their labels would crowd the front's staircase)
        for (int pass = 0; pass < (pts.size() <= 12 ? 2 : 1); ++pass) {
            std::vector<const P*> these;
            for (const P& a : pts)
                if (a.front == (pass == 0)) these.push_back(&a);
            std::sort(these.begin(), these.end(), [](const P* a, const P* b) { return a->f < b->f; });
            for (size_t i : plot::spread_order(these.size())) {
                const P& a = *these[i];
                const std::string l = label_of(*a.r);
                plot::Side side;
                if (lp.place(a.f, a.p, l, side))
                    labels[side] += num(a.f) + " " + num(a.p) + " " + gp_quote(l) + "\n";
                else
                    ++unlabelled;
            }
        }
        std::string plots;
        auto add = [&](const std::string& v, const std::string& data, const std::string& style) {
            if (data.empty()) return;
            s += "$" + v + " << EOD\n" + data + "EOD\n";
            plots += (plots.empty() ? "$" : ", $") + v + " using 1:2 " + style;
        };
        add("F", dom, plot::gp_dominated_style() + " title " + gp_quote(plot::kDominatedTitle));
        add("INF", inf, plot::gp_infeasible_style() + " title " + gp_quote(plot::kInfeasibleTitle));
        add("ST", stair, plot::gp_staircase_style() + " notitle");
        add("P", fr, plot::gp_front_style() + " title " + gp_quote(std::string(plot::kFrontTitle) + " (max fps, min power)"));
        for (const auto& [side, data] : labels) {
            const std::string v = "$L" + std::to_string(3 * (side.dx + 1) + side.dy + 1);
            s += v + " << EOD\n" + data + "EOD\n";
            plots += ", " + v + " using 1:2:3 " + plot::gp_label_style(side);
        }
        if (unlabelled)
            s += plot::gp_unlabelled_note(unlabelled, pts.size() <= 12 ? (unlabelled == 1 ? "point" : "points")
                                                                       : (unlabelled == 1 ? "front point" : "front points"),
                                          "sweep.csv");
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

// Runs `gnuplot` on `script` (a temporary file in `dir`); "" when it
// succeeded, else why not (its first error line). A stop request kills it.
std::string run_gnuplot(const std::string& gnuplot, const fs::path& dir, const std::string& script, const Signals& sig,
                        Leftovers& left) {
    const std::string tag = std::to_string(getpid());
    const fs::path gp = dir / (".sweep-plots.gp.tmp-" + tag), log = dir / (".sweep-plots.log.tmp-" + tag);
    left.add(log);
    write_text(gp.string(), script, true);
    left.add(gp);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::string gps = gp.string();
    char* argv[] = {const_cast<char*>(gnuplot.c_str()), const_cast<char*>(gps.c_str()), nullptr};
    // gnuplot starts with the caller's signal mask; a stop request kills it
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setsigmask(&attr, &sig.caller_mask());
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
    pid_t pid = 0;
    int status = 0;
    const int rc = posix_spawn(&pid, gnuplot.c_str(), &fa, &attr, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    if (rc == 0) {
        try {
            while (::waitpid(pid, &status, WNOHANG) == 0) sig.wait_child(200);
        } catch (const Stopped&) {
            ::kill(pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            throw;
        }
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
    left.release(gp);
    left.release(log);
    if (rc != 0) return std::strerror(rc);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return first_err.empty() ? "no message" : flat_line(first_err);
    return "";
}

void write_plots(const fs::path& dir, const std::vector<Axis>& axes, const std::vector<json>& rows_in, const json& config,
                 const Signals& sig, Leftovers& left) {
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
        const json& c = config;  // of the first point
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
    std::string script, user_script;  // the one run now (temporary outputs), the one kept (final names)
    auto add = [&](const std::string& name, const std::function<std::string(const std::string&)>& make) {
        // the temporary keeps the extension: the terminal (PNG or SVG) follows it
        const fs::path fin = dir / name,
                       tmp = dir / ("." + fs::path(name).stem().string() + ".tmp-" + tag + fs::path(name).extension().string());
        left.add(tmp);
        const std::string s = make(tmp.string());
        if (s.empty()) return;
        const std::string reset = "set output\nunset label\nset xtics autofreq\nset autoscale\nset key default\n\n";
        script += s + reset;
        user_script += "# ---- " + name + "\n" + make(name) + reset;
        outputs.push_back({tmp, fin});
    };
    // the camera's rate, a ceiling of the fps (unless swept)
    double camera_fps = 0;
    if (config.contains("camera.fps") && std::none_of(axes.begin(), axes.end(), [](const Axis& a) { return a.key == "camera.fps"; }))
        try {
            camera_fps = parse_number(config.at("camera.fps").get<std::string>(), "camera.fps");
        } catch (const Error&) {
        }
    for (size_t k = 0; k < axes.size(); ++k) {
        std::string key = axes[k].key;
        std::replace(key.begin(), key.end(), '.', '_');
        // every plot as PNG and as SVG, from the same script
        for (const char* ext : {".png", ".svg"})
            add("fps_vs_" + key + ext, [&](const std::string& p) { return pl.line_plot(p, k, "fps", "Throughput vs " + axes[k].key, false); });
        for (const char* ext : {".png", ".svg"})
            add("summary_vs_" + key + ext, [&](const std::string& p) { return pl.summary_plot(p, k, camera_fps); });
    }
    for (const char* ext : {".png", ".svg"}) add(std::string("power_vs_fps") + ext, [&](const std::string& p) { return pl.pareto_plot(p); });
    std::string first = axes[0].key;
    std::replace(first.begin(), first.end(), '.', '_');
    for (const char* ext : {".png", ".svg"})
        add("bram36_vs_" + first + ext, [&](const std::string& p) {
            return pl.line_plot(p, 0, "resources.bram36", "BRAM used vs " + axes[0].key, true);
        });
    if (outputs.empty()) return;

    const std::string err = run_gnuplot(gnuplot, dir, script, sig, left);
    std::error_code ec;
    if (!err.empty()) {
        std::fprintf(stderr, "stereo-vp: warning: gnuplot failed (%s): no plots\n", err.c_str());
        for (const auto& o : outputs) fs::remove(o.first, ec), left.release(o.first);
        return;
    }
    // the plotting script beside the data, to restyle and rerun: cd DIR && gnuplot sweep-plots.gp
    write_text((dir / "sweep-plots.gp").string(),
                 "# The plots of this sweep (stereo-vp sweep); the data is inline. Restyle and rerun:\n"
                 "#   gnuplot sweep-plots.gp     (in this folder)\n\n" + user_script, true);
    std::string names;
    for (const auto& [tmp, fin] : outputs) {
        fs::rename(tmp, fin, ec);
        if (!ec) names += " " + fin.filename().string(), left.release(tmp);
    }
    std::fprintf(stderr, "sweep: plots:%s\n", names.c_str());
}

}  // namespace svp::sweep_impl
