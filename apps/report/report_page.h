#pragma once
// `stereo-vp report DIR [--out FILE] [--json]`: one self-contained HTML page
// of a run folder (report.json, frames, VCD, timeline) or a sweep folder
// (sweep.json or sweep.csv, plots; an explore folder writing the same files
// reads the same). Everything is inline: images as data: URIs, SVG plots as
// markup, the tool's own charts as SVG; only the links to the folder's files
// (VCD, timeline, CSV) are relative links. Text from the files is escaped.
#include <string>
#include <nlohmann/json.hpp>

namespace CLI {
class App;
}

namespace svp {

struct PageRequest {
    std::string dir;  // the run or sweep folder
    std::string out;  // the page (default DIR/report.html)
    std::string compare;  // --compare B: a second run folder (compare_runs)
};

// Writes the page (atomically) and returns what it holds: the `--json`
// document. Throws svp::Error with one line on bad input, before writing.
nlohmann::json write_report_page(const PageRequest& req);

// `report A --compare B`: two run folders' figures side by side with B - A and
// its % of A (fps, latency, power, resources, DDR, busy per block and port,
// what limits each). Returns the `--json` document {a, b, rows[], limited_by};
// `text` gets the terminal table. With req.out, also writes it as an HTML page
// (atomically). Throws svp::Error with one line on bad input, before writing.
nlohmann::json compare_runs(const PageRequest& req, std::string& text);

namespace cli {
void add_report_command(CLI::App& app);
}

}  // namespace svp
