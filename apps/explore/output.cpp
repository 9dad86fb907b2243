// explore's own outputs: the Pareto filter, explore.csv / front.csv, the front plots.
#include <algorithm>
#include <cmath>
#include <set>
#include "apps/explore/internal.h"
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
    auto label = [](const Objective& o) {
        return o.name + " (" + o.unit + ", " + o.column + (o.maximise ? ", higher is better)" : ", lower is better)");
    };
    size_t front_n = 0;
    for (const Evaluated& e : evals) front_n += e.pareto;
    const std::string tag = std::to_string(getpid());
    std::vector<std::pair<fs::path, fs::path>> outputs;  // temporary -> final
    std::string script;
    for (size_t i = 0; i < objs.size(); ++i)
        for (size_t j = i + 1; j < objs.size(); ++j) {
            const std::string stem = i == 0 && j == 1 ? "front" : "front_" + objs[i].name + "_" + objs[j].name;
            std::string feas, inf, front, labels;
            std::vector<std::pair<double, double>> fr;
            // labels that would not overlap one drawn already (greedy, in the order of the
            // evaluations); the text box estimated from the plot's size (~800 x 560 px of
            // graph, 8-pt labels ~6.5 px a character, 14 px a line): every front design is in front.csv anyway
            double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
            for (const Evaluated& e : evals) {
                const double x = sweep_impl::value(e.row, objs[i].column), y = sweep_impl::value(e.row, objs[j].column);
                if (!std::isfinite(x) || !std::isfinite(y)) continue;
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
            const double xr = x1 > x0 ? (x1 - x0) * 1.1 : 1, yr = y1 > y0 ? (y1 - y0) * 1.16 : 1;
            struct Box {
                double x, y, w;
            };
            std::vector<Box> placed;
            size_t unlabelled = 0;
            for (const Evaluated& e : evals) {
                const double x = sweep_impl::value(e.row, objs[i].column), y = sweep_impl::value(e.row, objs[j].column);
                if (!std::isfinite(x) || !std::isfinite(y)) continue;
                const std::string xy = num(x) + " " + num(y) + "\n";
                if (e.pareto) {
                    fr.push_back({x, y});
                    std::string l;
                    for (const Axis& a : axes) l += (l.empty() ? "" : " ") + e.row.at("point").at(a.key).get<std::string>();
                    const double w = double(l.size()) * 6.5 / 800.0 * xr, h = 14.0 / 560.0 * yr;
                    bool clash = false;
                    for (const Box& b : placed)
                        clash |= std::abs(b.x - x) < (b.w + w) / 2 && std::abs(b.y - y) < h;
                    if (clash) {
                        ++unlabelled;
                    } else {
                        placed.push_back({x, y, w});
                        labels += num(x) + " " + num(y) + " " + gp_quote(l) + "\n";
                    }
                } else if (e.row.at("feasible").get<bool>()) {
                    feas += xy;
                } else {
                    inf += xy;
                }
            }
            std::sort(fr.begin(), fr.end());
            for (const auto& [x, y] : fr) front += num(x) + " " + num(y) + "\n";
            for (const char* ext : {".png", ".svg"}) {
                const bool svg = std::string(ext) == ".svg";
                const fs::path fin = dir / (stem + ext), tmp = dir / ("." + stem + ".tmp-" + tag + ext);
                left.add(tmp);
                outputs.push_back({tmp, fin});
                std::string s = std::string(svg ? "set terminal svg noenhanced size 1000,700 font \"sans,11\" background rgb \"white\""
                                                : "set terminal pngcairo noenhanced size 1000,700 font \"sans,11\"") +
                                "\nset output " + gp_quote(tmp.string()) + "\n";
                s += "set title " + gp_quote("Pareto front of " + std::to_string(evals.size()) + " designs evaluated: " +
                                             std::to_string(front_n) + " non-dominated (" + subtitle + ")") +
                     "\nset grid\nset key outside bottom center horizontal\nset offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08\n";
                s += "set xlabel " + gp_quote(label(objs[i])) + "\nset ylabel " + gp_quote(label(objs[j])) + "\n";
                std::string plots;
                auto add = [&](const std::string& name, const std::string& data, const std::string& style) {
                    if (data.empty()) return;
                    s += "$" + name + " << EOD\n" + data + "EOD\n";
                    plots += (plots.empty() ? "" : ", ") + ("$" + name) + " using 1:2 " + style;
                };
                add("F", feas, "with points pt 7 ps 1.2 lc rgb \"#1f77b4\" title \"feasible, dominated\"");
                add("INF", inf, "with points pt 2 ps 2 lw 2 lc rgb \"#d62728\" title \"infeasible (over the device, predicted)\"");
                add("P", front,
                    std::string(objs.size() == 2 ? "with linespoints lw 2" : "with points") +
                        " pt 4 ps 2.2 lc rgb \"#2ca02c\" title " +
                        gp_quote(objs.size() == 2 ? "Pareto front" : "non-dominated in all " + std::to_string(objs.size()) + " objectives"));
                if (!labels.empty()) {
                    std::string names;
                    for (const Axis& a : axes) names += (names.empty() ? "" : " ") + a.key;
                    if (unlabelled) names += " (" + std::to_string(unlabelled) + " not labelled where labels would overlap: front.csv lists all)";
                    s += "$L << EOD\n" + labels + "EOD\nset label 1 " + gp_quote("front labels: " + names) +
                         " at graph 0.01, graph 0.97 font \"sans,9\"\n";
                    plots += ", $L using 1:2:3 with labels offset 0,1.2 font \"sans,8\" notitle";
                }
                if (plots.empty()) continue;
                script += s + "plot " + plots + "\nset output\nunset label\n\n";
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
