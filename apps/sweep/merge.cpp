// sweep --merge: the shards' records checked, then joined into one folder.
#include "apps/sweep/internal.h"

namespace svp::sweep_impl {

void run_merge(const SweepRequest& req) {
    if (!req.grid.empty() || !req.sets.empty() || !req.platform.empty() || !req.shard.empty() || req.frames_set)
        throw Error("sweep --merge joins finished shards: it takes only the shard folders and --out");
    const fs::path out = prepare_out(req.out);
    // everything read and checked before anything is written
    std::vector<RecordFile> files(req.merge.size());
    json def;
    std::string def_from;
    std::map<size_t, std::pair<size_t, const Record*>> chosen;  // index -> (file, record)
    for (size_t f = 0; f < req.merge.size(); ++f) {
        const std::string& d = req.merge[f];
        if (!fs::is_directory(d)) throw Error(d + ": not a folder");
        read_records(d, files[f], true);
        if (def.is_null()) def = files[f].def, def_from = d;
        else if (files[f].def != def)
            throw Error(d + " is not a shard of the same sweep as " + def_from + " (grid, --set, --platform or --frames differ)");
        for (const auto& [i, r] : files[f].records) {
            auto it = chosen.find(i);
            if (it == chosen.end()) {
                chosen[i] = {f, &r};
                continue;
            }
            if (it->second.second->config != r.config)
                throw Error(d + " and " + req.merge[it->second.first] + " disagree on point " + std::to_string(i + 1));
            if (it->second.second->status != "ok" && r.status == "ok") it->second = {f, &r};  // a retry that worked
        }
    }
    const std::vector<Axis> axes = axes_of(def);
    const size_t total = def.at("points").get<size_t>();
    for (size_t i = 0; i < total; ++i)
        if (!chosen.count(i))
            throw Error("merge: point " + std::to_string(i + 1) + " of " + std::to_string(total) + " (" +
                        label_of(axes, values_at(axes, i)) + ") is in none of the folders (a shard missing or unfinished?)");
    std::string records = header_line(def, "").dump() + "\n";
    std::vector<json> rows;
    for (const auto& [i, fr] : chosen) {
        records += record_line(files[fr.first], *fr.second);
        rows.push_back(fr.second->lean);
    }
    const json first_config = json::parse(chosen.begin()->second.second->config);

    // written into a hidden folder (a new --out) or hidden files (an existing one), renamed at the end
    Signals sig;
    Leftovers left;
    const bool existed = fs::exists(out);
    const fs::path dir = existed ? out : out.parent_path() / ("." + out.filename().string() + ".partial-" + std::to_string(getpid()));
    if (!existed) {
        std::error_code ec;
        if (!fs::create_directory(dir, ec)) throw Error(out.string() + ": cannot create (" + ec.message() + ")");
        left.add(dir);
    }
    write_text((dir / kRecords).string(), records, true);
    write_outputs(dir, def, "", axes, rows, first_config, sig, left);
    if (!existed) {
        if (::rename(dir.c_str(), out.c_str()) != 0) io_error(out, "cannot create", errno);
        left.release(dir);
    }
    std::fprintf(stderr, "sweep: merged %zu points from %zu folders into %s/sweep.csv\n", rows.size(), req.merge.size(),
                 req.out.c_str());
    if (req.json) std::printf("%s\n", sweep_result_json(out, rows, 0, 0, req.merge.size(), 0.0).dump(1).c_str());
}

}  // namespace svp::sweep_impl
