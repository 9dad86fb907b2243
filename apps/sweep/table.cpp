// A record's values, the CSV (SPEC 12) and the summary sweep.json.
#include "apps/sweep/internal.h"

namespace svp::sweep_impl {

// ---------------------------------------------------------------- rows

const std::vector<std::string> kReportColumns = {
    "fps",           "latency_ms.min", "latency_ms.mean",   "latency_ms.max",   "resources.bram18k",
    "resources.bram36", "resources.bram_pct", "resources.lut", "resources.ff", "resources.dsp",
    "power_w.pl",    "power_w.ps",     "power_w.total"};

bool known_value_column(const std::string& k) {
    return std::find(kReportColumns.begin(), kReportColumns.end(), k) != kReportColumns.end() ||
           k.rfind("power_w.", 0) == 0 || k.rfind("energy", 0) == 0 || k == "quality.rmse" || k == "quality.bad1" ||
           k == "quality.bad5" || k == "quality.invalid_pct";
}

void flatten_numbers(const std::string& prefix, const json& j, json& out) {
    if (j.is_number()) out[prefix] = j;
    else if (j.is_object())
        for (const auto& [k, v] : j.items()) flatten_numbers(prefix + "." + k, v, out);
}

json number_or_null(const json& r, const std::string& a, const std::string& b) {
    if (!r.is_object() || !r.contains(a)) return nullptr;
    const json& v = b.empty() ? r.at(a) : (r.at(a).is_object() && r.at(a).contains(b) ? r.at(a).at(b) : json());
    return v.is_number() ? v : json();
}

// A point's outcome: "ok" (simulated; infeasible designs too), "failed" (the
// run refused or stopped with an error), "crashed" (no result: a signal or an
// exit). Resume keeps "ok" and runs the others again.
json make_row(const Point& p, const std::vector<Axis>& axes, const json* report, const std::string& error,
              const std::string& status, double wall_s) {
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
        if (r.contains("quality") && r.at("quality").is_object())  // sweep --quality
            for (const char* q : {"rmse", "bad1", "bad5", "invalid_pct"}) values[std::string("quality.") + q] = number_or_null(r, "quality", q);
    }
    json point = json::object();
    for (size_t k = 0; k < axes.size(); ++k) point[axes[k].key] = p.values[k];
    json row = {{"index", p.index},
                {"point", point},
                {"status", status},
                {"values", values},
                {"feasible", error.empty() && res.feasible},
                {"reason", error.empty() ? res.reason : error},
                {"simulated", report != nullptr},
                {"device", res.device.name},
                {"bram36_capacity", res.device.bram36},
                {"wall_s", wall_s},
                {"config", json::parse(p.config)}};
    // what limits the design (the report's throughput: elab/throughput.h), "" when not simulated
    std::string limit;
    if (report && report->contains("throughput") && report->at("throughput").is_object())
        limit = report->at("throughput").value("limited_by", "");
    row["limited_by"] = limit;
    if (report) {
        json r = *report;
        r.erase("config");  // it is the row's config
        row["report"] = r;
    }
    return row;
}

// What the CSV, the summary and the plots use of a record (not its config and report).
json lean(const json& record) {
    json r = json::object();
    for (const char* k : {"index", "point", "status", "values", "feasible", "reason", "simulated", "device",
                          "bram36_capacity", "wall_s", "limited_by"})
        if (record.contains(k)) r[k] = record.at(k);
    return r;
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
    cols.push_back("limited_by");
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
            else if (cols[i] == "limited_by") cell = r.value("limited_by", "");  // (records before issue 21: none)
            else if (r.at("values").contains(cols[i])) cell = format_number(r.at("values").at(cols[i]));
            out += (i ? "," : "") + csv_field(cell);
        }
        out += "\n";
    }
    return out;
}

// ---------------------------------------------------------------- outputs

// sweep.csv, the summary sweep.json and the plots, from the lean rows sorted by index.
void write_outputs(const fs::path& dir, const json& def, const std::string& shard, const std::vector<Axis>& axes,
                   std::vector<json> rows, const json& first_config, const Signals& sig, Leftovers& left, bool plots) {
    std::sort(rows.begin(), rows.end(),
              [](const json& a, const json& b) { return a.at("index").get<size_t>() < b.at("index").get<size_t>(); });
    sig.check();
    write_text((dir / "sweep.csv").string(), make_csv(axes, rows), true);
    sig.check();
    const json summary = {{"sweep", def},  {"shard", shard}, {"records", kRecords},
                          {"columns", columns_of(axes, rows)}, {"rows", rows}};
    write_text((dir / "sweep.json").string(), summary.dump(1) + "\n", true);
    sig.check();
    // a shard's (or --points') plots would be of its part of the grid, drawn again by
    // every task of a Slurm sweep or explore: the merge draws them once, of every point (issue 24)
    if (plots && shard.empty()) write_plots(dir, axes, rows, first_config, sig, left);
}

json sweep_result_json(const fs::path& out, const std::vector<json>& rows, size_t ran, size_t skipped, size_t merged_from,
                       double wall_s) {
    size_t ok = 0, failed = 0, crashed = 0, infeasible = 0;
    for (const json& r : rows) {
        const std::string st = r.contains("status") && r.at("status").is_string() ? r.at("status").get<std::string>() : "ok";
        ok += st == "ok";
        failed += st == "failed";
        crashed += st == "crashed";
        infeasible += r.contains("feasible") && r.at("feasible").is_boolean() && !r.at("feasible").get<bool>();
    }
    json plots = json::array();
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out, ec)) {
        const std::string n = e.path().filename().string();
        if (n[0] != '.' && (e.path().extension() == ".png" || e.path().extension() == ".svg")) plots.push_back(n);
    }
    std::sort(plots.begin(), plots.end());
    json j = {{"out", out.string()},
              {"csv", (out / "sweep.csv").string()},
              {"records", (out / kRecords).string()},
              {"summary", (out / "sweep.json").string()},
              {"plots", plots},
              {"points", rows.size()},
              {"ok", ok},
              {"failed", failed},
              {"crashed", crashed},
              {"infeasible", infeasible},
              {"ran", ran},
              {"skipped", skipped},
              {"wall_s", wall_s}};
    if (merged_from) j["merged_from"] = merged_from;
    return j;
}

}  // namespace svp::sweep_impl
