// The gnuplot plots of a sweep: fps and a six-panel summary (fps with the camera
// rate, power, energy per frame, latency, BRAM against capacity, LUTs) against
// every swept key, PNG and SVG; the Pareto front; BRAM; the script kept beside them.
#include "apps/sweep/internal.h"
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

    // the terminal follows the output's name: PNG, or SVG for a file the user can restyle and scale
    static std::string terminal(const std::string& out, int w, int h) {
        const bool svg = out.size() > 4 && out.compare(out.size() - 4, 4, ".svg") == 0;
        return std::string(svg ? "set terminal svg noenhanced size " : "set terminal pngcairo noenhanced size ") +
               std::to_string(w) + "," + std::to_string(h) + " font \"sans,11\"" + (svg ? " background rgb \"white\"" : "") +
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
    static std::string header(const std::string& png, const std::string& title) {
        return terminal(png, 960, 640) + "set title " + gp_quote(title) +
               "\nset grid\nset key outside bottom center horizontal\nset offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08\n";
    }

    // One panel of a summary: `ycol` against axis k, a line per combination of
    // the other keys (up to 8 with a legend; more are drawn as points, no
    // legend, so labels never pile up), an optional dashed reference line.
    std::string panel(size_t k, const std::string& ycol, const std::string& title, const std::string& ylabel,
                      const std::vector<std::pair<double, std::string>>& refs) const {
        std::string s = "set title " + gp_quote(title) + "\nset xlabel " + gp_quote(axis_label(axes[k].key)) + "\nset ylabel " +
                        gp_quote(ylabel) + "\n" + xtics(k);
        if (axis_numeric(k) && axes[k].key == "sgm.blocks") s += "set xtics 1\n";
        const auto ser = series(k);
        const bool legend = ser.size() <= 8;
        s += legend ? "set key outside bottom center horizontal font \",9\"\nset bmargin 7\n" : "unset key\nset bmargin\n";
        s += ycol == "power_w.total" ? "set yrange [*:*]\n" : "set yrange [0:*]\n";  // (power: its static part is most of it)
        std::string plots;
        int n = 0;
        for (const auto& [name, rs] : ser) {
            const std::string data = xy_data(rs, k, ycol);
            if (data.empty()) continue;
            const std::string v = "$P" + std::to_string(n++);
            s += v + " << EOD\n" + data + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + v + (legend ? " using 1:2 with linespoints lw 2 pt 7 ps 1 title " +
                                                                                 gp_quote(name.empty() ? ycol : name)
                                                                           : " using 1:2 with points pt 7 ps 0.6 lc rgb \"#1f77b480\" notitle");
        }
        if (plots.empty()) return "";
        for (const auto& [y, what] : refs)
            plots += ", " + num(y) + " with lines dt 2 lw 2 lc rgb \"#d62728\" title " + gp_quote(what);
        if (!legend) s += "set label 1 " + gp_quote(std::to_string(ser.size()) + " combinations of the other keys (points)") +
                          " at graph 0.02, graph 0.95 font \",9\"\n";
        return s + "plot " + plots + "\nunset label 1\nset xtics autofreq\n";
    }

    // fps, power, energy per frame, latency and resources against one swept key, one figure
    std::string summary_plot(const std::string& out, size_t k, double camera_fps) const {
        std::string s = terminal(out, 1500, 1000) + "set grid\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n" +
                        "set multiplot layout 2,3 title " + gp_quote(axes[k].key + " swept (" + subtitle + ")") + "\n";
        std::vector<std::pair<double, std::string>> cam;
        if (camera_fps > 0) cam.push_back({camera_fps, "camera rate"});
        const std::string p[] = {
            panel(k, "fps", "throughput", "frames/s (fps)", cam),
            panel(k, "power_w.total", "total power", "W (power_w.total)", {}),
            panel(k, "power_w.energy_per_frame_mj", "energy per frame", "mJ (power_w.energy_per_frame_mj)", {}),
            panel(k, "latency_ms.mean", "latency, capture to display (mean)", "ms (latency_ms.mean)", {}),
            panel(k, "resources.bram_pct", "BRAM used", "% of the device (resources.bram_pct)", {{100, "device capacity"}}),
            panel(k, "resources.lut", "LUTs used", "LUT (resources.lut)", {})};
        std::string body;
        for (const std::string& x : p) body += x.empty() ? "set multiplot next\n" : x;
        return s + body + "unset multiplot\n";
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
            const std::string data = xy_data(rs, k, ycol);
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
        const std::string reset = "set output\nunset label\nset xtics autofreq\nset autoscale\n\n";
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
        add("fps_vs_" + key + ".png", [&](const std::string& p) {
            return pl.line_plot(p, k, "fps", "Throughput vs " + axes[k].key, "throughput (frames/s)", false);
        });
        for (const char* ext : {".png", ".svg"})
            add("summary_vs_" + key + ext, [&](const std::string& p) { return pl.summary_plot(p, k, camera_fps); });
    }
    add("power_vs_fps.png", [&](const std::string& p) { return pl.pareto_plot(p); });
    std::string first = axes[0].key;
    std::replace(first.begin(), first.end(), '.', '_');
    add("bram36_vs_" + first + ".png", [&](const std::string& p) {
        return pl.line_plot(p, 0, "resources.bram36", "BRAM36 used vs " + axes[0].key, "BRAM36 tiles (resources.bram36)", true);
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
