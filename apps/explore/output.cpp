// explore's own outputs: the Pareto filter, explore.csv / front.csv, the front plots.
#include <algorithm>
#include <cmath>
#include <set>
#include "apps/explore/internal.h"
#include "apps/plot_style.h"
#include "svp/golden/image_io.h"

namespace svp::explore_impl {

namespace {

bool on_table(const Evaluated& e) {
    return e.row.at("status") == "ok" && e.row.at("feasible").get<bool>() &&
           std::all_of(e.fitness.begin(), e.fitness.end(), [](double f) { return std::isfinite(f) && f < kInfeasible; });
}

// a dominates b: no worse in every objective, better in one (both minimised)
bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
    bool better = false;
    for (size_t i = 0; i < a.size(); ++i) {
        if (a[i] > b[i]) return false;
        better |= a[i] < b[i];
    }
    return better;
}

std::string cell(const json& row, const std::string& col) {
    const json& v = row.at("values");
    return v.contains(col) ? sweep_impl::format_number(v.at(col)) : "";
}

}  // namespace

// The non-dominated designs among the feasible ones that ran (a plain O(n^2) filter).
void mark_pareto(std::vector<Evaluated>& evals) {
    for (Evaluated& e : evals) {
        e.pareto = on_table(e);
        if (!e.pareto) continue;
        for (const Evaluated& o : evals)
            if (&o != &e && on_table(o) && dominates(o.fitness, e.fitness)) {
                e.pareto = false;
                break;
            }
    }
}

std::string explore_csv(const std::vector<Axis>& axes, const std::vector<Objective>& objs, const std::vector<Evaluated>& evals,
                        bool front_only) {
    std::vector<json> rows;
    for (const Evaluated& e : evals) rows.push_back(e.row);
    // the objectives' columns first, then the sweep's other value columns
    std::vector<std::string> values;
    for (const Objective& o : objs) values.push_back(o.column);
    std::set<std::string> skip(values.begin(), values.end());
    for (const Axis& a : axes) skip.insert(a.key);
    skip.insert("feasible");
    skip.insert("reason");
    for (const std::string& c : sweep_impl::columns_of(axes, rows))
        if (!skip.count(c)) values.push_back(c);

    std::vector<const Evaluated*> order;
    for (const Evaluated& e : evals)
        if (!front_only || e.pareto) order.push_back(&e);
    if (front_only)  // best first in the first objective
        std::stable_sort(order.begin(), order.end(),
                         [](const Evaluated* a, const Evaluated* b) { return a->fitness[0] < b->fitness[0]; });

    std::string out = "eval,generation";
    for (const Axis& a : axes) out += "," + sweep_impl::csv_field(a.key);
    for (const std::string& c : values) out += "," + sweep_impl::csv_field(c);
    out += ",status,feasible,pareto,reason\n";
    for (const Evaluated* e : order) {
        out += std::to_string(e->order) + "," + std::to_string(e->generation);
        for (const Axis& a : axes) out += "," + sweep_impl::csv_field(e->row.at("point").at(a.key).get<std::string>());
        for (const std::string& c : values) out += "," + sweep_impl::csv_field(cell(e->row, c));
        out += "," + e->row.at("status").get<std::string>() + "," + (e->row.at("feasible").get<bool>() ? "true" : "false") + "," +
               (e->pareto ? "1" : "0") + "," + sweep_impl::csv_field(e->row.at("reason").get<std::string>()) + "\n";
    }
    return out;
}

// The front plots: every pair of objectives, PNG and SVG from one script (kept beside them as
// front-plots.gp), in the Pareto style of apps/plot_style.h (the sweep's and the report's).
std::vector<std::string> write_front_plots(const fs::path& dir, const std::vector<Axis>& axes, const std::vector<Objective>& objs,
                                           const std::vector<Evaluated>& evals, const std::string& subtitle,
                                           const sweep_impl::Signals& sig, sweep_impl::Leftovers& left) {
    using sweep_impl::gp_quote;
    using sweep_impl::num;
    if (evals.empty()) return {};
    const std::string gnuplot = sweep_impl::find_in_path("gnuplot");
    if (gnuplot.empty()) {
        std::fprintf(stderr, "stereo-vp: warning: gnuplot is not installed: no front plot (explore.csv and front.csv are written)\n");
        return {};
    }
    // "Frame rate (frames/s), higher is better"
    auto label = [](const Objective& o) {
        std::string w = plot::quantity_words(o.column);
        if (w.empty()) w = o.name + " (" + o.unit + ")";
        return w + (o.maximise ? ", higher is better" : ", lower is better");
    };
    size_t front_n = 0;
    for (const Evaluated& e : evals) front_n += e.pareto;
    const std::string tag = std::to_string(getpid());
    std::vector<std::pair<fs::path, fs::path>> outputs;  // temporary -> final
    std::string script, user_script;  // the one run now (temporary outputs), the one kept (final names)
    for (size_t i = 0; i < objs.size(); ++i)
        for (size_t j = i + 1; j < objs.size(); ++j) {
            const std::string stem = i == 0 && j == 1 ? "front" : "front_" + objs[i].name + "_" + objs[j].name;
            std::string feas, inf, front;
            std::map<plot::Side, std::string> labels;  // the front's labels' data, by side
            std::vector<std::pair<double, double>> fr;
            // labels where they overlap no label or point (~850 x 490 px of graph): every front design is in front.csv anyway
            double x1 = 0, y1 = 0;
            for (const Evaluated& e : evals) {
                const double x = sweep_impl::value(e.row, objs[i].column), y = sweep_impl::value(e.row, objs[j].column);
                if (!std::isfinite(x) || !std::isfinite(y)) continue;
                x1 = std::max(x1, x), y1 = std::max(y1, y);
            }
            plot::LabelPlacer lp;  // the axes run from 0 (every objective is non-negative)
            lp.x_span = x1 > 0 ? x1 * 1.05 : 1, lp.y_span = y1 > 0 ? y1 * 1.1 : 1, lp.graph_w = 850, lp.graph_h = 490;
            lp.sides = plot::label_sides(objs[i].maximise, objs[j].maximise);
            for (const Evaluated& e : evals) {
                const double x = sweep_impl::value(e.row, objs[i].column), y = sweep_impl::value(e.row, objs[j].column);
                if (std::isfinite(x) && std::isfinite(y)) lp.points.push_back({x, y});
            }
            size_t unlabelled = 0;
            struct Lbl {
                double x, y;
                std::string text;
            };
            std::vector<Lbl> to_label;
            for (const Evaluated& e : evals) {
                const double x = sweep_impl::value(e.row, objs[i].column), y = sweep_impl::value(e.row, objs[j].column);
                if (!std::isfinite(x) || !std::isfinite(y)) continue;
                const std::string xy = num(x) + " " + num(y) + "\n";
                if (e.pareto) {
                    fr.push_back({x, y});
                    std::vector<std::pair<std::string, std::string>> kv;
                    for (const Axis& a : axes) kv.push_back({a.key, e.row.at("point").at(a.key).get<std::string>()});
                    to_label.push_back({x, y, plot::point_label(kv)});
                } else if (e.row.at("feasible").get<bool>()) {
                    feas += xy;
                } else {
                    inf += xy;
                }
            }
            // the front's labels spread along it (plot::spread_order)
            std::stable_sort(to_label.begin(), to_label.end(), [](const Lbl& a, const Lbl& b) { return a.x < b.x; });
            for (size_t k : plot::spread_order(to_label.size())) {
                const Lbl& l = to_label[k];
                plot::Side side;
                if (lp.place(l.x, l.y, l.text, side))
                    labels[side] += num(l.x) + " " + num(l.y) + " " + gp_quote(l.text) + "\n";
                else
                    ++unlabelled;
            }
            // two objectives: the front as a staircase; more: its points only (a pair's projection is no front)
            if (objs.size() == 2)
                for (const auto& [x, y] : plot::staircase(fr, objs[i].maximise, objs[j].maximise)) front += num(x) + " " + num(y) + "\n";
            std::string points;
            std::sort(fr.begin(), fr.end());
            for (const auto& [x, y] : fr) points += num(x) + " " + num(y) + "\n";
            auto make = [&](const std::string& out) {
                const bool svg = out.size() > 4 && out.compare(out.size() - 4, 4, ".svg") == 0;
                std::string s = std::string(svg ? "set terminal svg noenhanced size 1200,675 font \"sans,12\" background rgb \"white\""
                                                : "set terminal pngcairo noenhanced size 1200,675 font \"sans,12\"") +
                                "\nset output " + gp_quote(out) + "\n";
                s += "set title " + gp_quote("Pareto front of " + std::to_string(evals.size()) + " designs evaluated: " +
                                             std::to_string(front_n) + " non-dominated\n" + subtitle) +
                     "\nset grid\nset key outside right top vertical Left reverse noautotitle spacing 1.3 font \",10\"\n"
                     "set offsets 0, graph 0.05, graph 0.1, 0\n";  // (none left and bottom: the axes start at 0)
                s += "set xlabel " + gp_quote(label(objs[i])) + "\nset ylabel " + gp_quote(label(objs[j])) +
                     "\nset xrange [0:*]\nset yrange [0:*]\n";
                std::string plots;
                auto add = [&](const std::string& name, const std::string& data, const std::string& style) {
                    if (data.empty()) return;
                    s += "$" + name + " << EOD\n" + data + "EOD\n";
                    plots += (plots.empty() ? "" : ", ") + ("$" + name) + " using 1:2 " + style;
                };
                add("F", feas, plot::gp_dominated_style() + " title " + gp_quote(plot::kDominatedTitle));
                add("INF", inf, plot::gp_infeasible_style() + " title " + gp_quote(plot::kInfeasibleTitle));
                add("ST", front, plot::gp_staircase_style() + " notitle");
                add("P", points,
                    plot::gp_front_style() + " title " +
                        gp_quote(objs.size() == 2 ? std::string(plot::kFrontTitle)
                                                  : "non-dominated in all " + std::to_string(objs.size()) + " objectives"));
                for (const auto& [side, data] : labels) {
                    const std::string v = "$L" + std::to_string(3 * (side.dx + 1) + side.dy + 1);
                    s += v + " << EOD\n" + data + "EOD\n";
                    plots += ", " + v + " using 1:2:3 " + plot::gp_label_style(side);
                }
                if (unlabelled) s += plot::gp_unlabelled_note(unlabelled, unlabelled == 1 ? "front design" : "front designs", "front.csv");
                if (plots.empty()) return std::string();
                return s + "plot " + plots + "\nset output\nunset label\n\n";
            };
            for (const char* ext : {".png", ".svg"}) {
                const fs::path fin = dir / (stem + ext), tmp = dir / ("." + stem + ".tmp-" + tag + ext);
                const std::string s = make(tmp.string());
                if (s.empty()) continue;
                left.add(tmp);
                outputs.push_back({tmp, fin});
                script += s;
                user_script += "# ---- " + stem + ext + "\n" + make(stem + ext);
            }
        }
    std::error_code ec;
    if (script.empty()) return {};
    const std::string err = sweep_impl::run_gnuplot(gnuplot, dir, script, sig, left);
    if (!err.empty()) {
        std::fprintf(stderr, "stereo-vp: warning: gnuplot failed (%s): no front plot\n", err.c_str());
        for (const auto& o : outputs) fs::remove(o.first, ec), left.release(o.first);
        return {};
    }
    // the plotting script beside the data, to restyle and rerun: cd DIR && gnuplot front-plots.gp
    write_text((dir / "front-plots.gp").string(),
                           "# The front plots of this exploration (stereo-vp explore); the data is inline. Restyle and rerun:\n"
                           "#   gnuplot front-plots.gp     (in this folder)\n\n" + user_script,
                           true);
    std::vector<std::string> names;
    for (const auto& [tmp, fin] : outputs) {
        if (!fs::exists(tmp)) {
            left.release(tmp);
            continue;
        }
        fs::rename(tmp, fin, ec);
        if (!ec) names.push_back(fin.filename().string()), left.release(tmp);
    }
    return names;
}

}  // namespace svp::explore_impl
