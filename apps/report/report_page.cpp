#include "apps/report/report_page.h"
#include "elab/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <CLI/CLI.hpp>
#include <kainjow/mustache.hpp>
#include <opencv2/imgcodecs.hpp>
#include "apps/report/html.h"
#include "apps/sweep/internal.h"  // parse_json (nesting-checked), csv_field
#include "elab/resources.h"      // load_device: capacities of a sweep's device
#include "svp/golden/error.h"
#include "svp/golden/eval.h"
#include "svp/golden/image_io.h"
#include "svp/golden/input_limits.h"

namespace svp {

// apps/report/templates/, compiled in by cmake/Embed.cmake (report_templates.cpp)
namespace report_templates {
const char* find(std::string_view name);
}

namespace fs = std::filesystem;
using nlohmann::json;
using page::esc;
using page::fmt;
using mdata = kainjow::mustache::data;

namespace {
// A template of apps/report/templates/ filled with `d` (Mustache: {{x}} is escaped
// text, {{{x}}} markup the code made). A template that does not parse is a bug of
// the build, said as such.
std::string render(const char* name, const mdata& d) {
    const char* text = report_templates::find(name);
    if (!text) throw Error(std::string("report: no template ") + name + " was compiled in (apps/report/templates)");
    kainjow::mustache::mustache m{std::string(text)};
    if (!m.is_valid()) throw Error(std::string("report: template ") + name + ": " + m.error_message());
    m.set_custom_escape([](const std::string& t) { return esc(t); });  // one escaping for the whole page
    std::string out = m.render(d);
    if (!m.is_valid()) throw Error(std::string("report: template ") + name + ": " + m.error_message());
    return out;
}
mdata list() { return mdata(mdata::type::list); }
}  // namespace

namespace {
// What limits the design, from the report's throughput (elab/throughput.h); reports
// written before issue 21 have none
std::string limited_by_text(const nlohmann::json& r) {
    std::string l = svp::limited_by_line(r);
    if (l.empty()) return "not in this report (written before the throughput analysis)";
    const std::string head = "  limited by     ";
    if (l.rfind(head, 0) == 0) l = l.substr(head.size());
    while (!l.empty() && l.back() == '\n') l.pop_back();
    return l;
}
}  // namespace

namespace {

// Limits on what the page reads (each far above what a run or sweep writes).
constexpr size_t kJsonBytes = 256u << 20;      // report.json (~25 kB), sweep.json (~1.5 kB a point)
constexpr size_t kCsvBytes = 256u << 20;
constexpr size_t kSvgBytes = 32u << 20;        // one plot (gnuplot's: ~120 kB)
constexpr size_t kImageBytes = 64u << 20;      // one embedded image
constexpr size_t kTimelineBytes = 512u << 20;  // the timeline holds at most 200,000 events (~25 MB)
constexpr size_t kMaxFrameImages = 6;          // disparity frames shown (evenly spaced); the rest are linked

// ---------------------------------------------------------------- reading

json load_json(const fs::path& p) {
    const std::string text = read_text_file(p.string(), kJsonBytes, "file");
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(p.string() + ": is empty");
    json j = sweep_impl::parse_json(text, p.string());
    if (!j.is_object()) throw Error(p.string() + ": not a JSON object");
    return j;
}

// j[a][b]... as a number, NaN when absent or not a number
double num(const json& j, std::initializer_list<const char*> path) {
    const json* c = &j;
    for (const char* k : path) {
        if (!c->is_object() || !c->contains(k)) return NAN;
        c = &c->at(k);
    }
    return c->is_number() ? c->get<double>() : NAN;
}
std::string str(const json& j, std::initializer_list<const char*> path) {
    const json* c = &j;
    for (const char* k : path) {
        if (!c->is_object() || !c->contains(k)) return "";
        c = &c->at(k);
    }
    if (c->is_string()) return c->get<std::string>();
    if (c->is_null()) return "";
    return c->dump();
}
std::string cell(double v, int digits = 4) { return std::isfinite(v) ? fmt(v, digits) : "&mdash;"; }

bool ends_with(const std::string& s, const std::string& e) { return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0; }
bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

std::vector<std::string> folder_files(const fs::path& dir) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string n = e.path().filename().string();
        if (n.empty() || n[0] == '.' || !e.is_regular_file(ec)) continue;
        out.push_back(n);
    }
    std::sort(out.begin(), out.end());
    return out;
}

// A relative link to a file of the folder, from the page's folder.
std::string rel_link(const fs::path& dir, const std::string& name, const fs::path& page_dir) {
    std::error_code ec;
    fs::path r = fs::relative(fs::absolute(dir) / name, fs::absolute(page_dir), ec);
    if (ec || r.empty()) r = fs::absolute(dir) / name;
    std::string s = r.generic_string(), o;
    // percent-encode what a URL path cannot hold as is (the name is the user's)
    for (unsigned char c : s) {
        if (std::isalnum(c) || std::strchr("-._~/", c)) o += char(c);
        else {
            char b[4];
            std::snprintf(b, sizeof b, "%%%02X", c);
            o += b;
        }
    }
    return o;
}

std::string human_bytes(uintmax_t b) {
    char s[32];
    if (b >= (1u << 20)) std::snprintf(s, sizeof s, "%.1f MB", b / 1048576.0);
    else if (b >= 1024) std::snprintf(s, sizeof s, "%.1f kB", b / 1024.0);
    else std::snprintf(s, sizeof s, "%ju B", b);
    return s;
}

// ---------------------------------------------------------------- the page

struct Page {
    std::string kind, title, subtitle;
    fs::path dir, page_dir;
    std::vector<std::pair<std::string, std::string>> toc;  // id, heading
    mdata sections = list();                                // id, heading, html (page.html)
    json images = json::array(), plots = json::array(), charts = json::array(), links = json::array(), notes = json::array();
    int svg_count = 0;

    void section(const std::string& id, const std::string& heading, const std::string& html) {
        toc.push_back({id, heading});
        mdata sec;
        sec.set("id", id);
        sec.set("heading", heading);
        sec.set("html", html);
        sections.push_back(sec);
    }
    // A note on the page (and in --json): what is missing and how to get it.
    std::string note(const std::string& text) {
        notes.push_back(text);
        return "<p class=\"note\">" + esc(text) + "</p>\n";
    }
    std::string link(const std::string& name, const std::string& label = "") {
        links.push_back(name);
        return "<a href=\"" + esc(rel_link(dir, name, page_dir)) + "\">" + esc(label.empty() ? name : label) + "</a>";
    }

    // An image as a data: URI, after checking that it decodes (a broken file
    // is named in a note instead of an image that would not load).
    std::string image_file(const std::string& name, const std::string& alt, int show_width = 0) {
        const fs::path p = dir / name;
        std::string bytes;
        try {
            bytes = read_text_file(p.string(), kImageBytes, "image");
        } catch (const Error& e) {
            return note(e.what());
        }
        cv::Mat m;
        {
            CaughtStderr quiet;
            try {
                m = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, bytes.data()), cv::IMREAD_UNCHANGED);
            } catch (const cv::Exception&) {
            }
        }
        if (m.empty()) return note(name + ": not a readable image; left out");
        const bool png = bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
        const bool jpeg = bytes.size() > 3 && (unsigned char)bytes[0] == 0xFF && (unsigned char)bytes[1] == 0xD8;
        std::string mime = png ? "image/png" : "image/jpeg";
        if (!png && !jpeg) {  // (PGM, BMP, TIFF: not every browser shows them) as PNG
            std::vector<uchar> buf;
            cv::imencode(".png", m, buf);
            bytes.assign(buf.begin(), buf.end());
            mime = "image/png";
        }
        images.push_back(name);
        return img_tag(bytes, mime, m.cols, m.rows, alt, show_width);
    }
    std::string image_mat(const cv::Mat& m, const std::string& what, const std::string& alt, int show_width = 0) {
        std::vector<uchar> buf;
        if (m.empty() || !cv::imencode(".png", m, buf)) return note(what + ": could not be drawn");
        images.push_back(what);
        return img_tag(std::string(buf.begin(), buf.end()), "image/png", m.cols, m.rows, alt, show_width);
    }
    static std::string img_tag(const std::string& bytes, const std::string& mime, int w, int h, const std::string& alt, int show_width) {
        const int sw = show_width > 0 && show_width < w ? show_width : w;
        const int sh = int(std::lround(double(h) * sw / w));
        return "<img src=\"data:" + mime + ";base64," + page::base64(bytes) + "\" width=\"" + std::to_string(sw) + "\" height=\"" +
               std::to_string(sh) + "\" alt=\"" + esc(alt) + "\">";
    }
    // (the figure is as wide as its image, so a long caption wraps under it)
    std::string figure(const std::string& img, const std::string& caption) {
        std::string style;
        const size_t w = img.rfind("<img ", 0) == 0 ? img.find(" width=\"") : std::string::npos;
        if (w != std::string::npos) style = " style=\"max-width:" + img.substr(w + 8, img.find('"', w + 8) - (w + 8)) + "px\"";
        return "<figure" + style + ">" + img + "<figcaption>" + caption + "</figcaption></figure>\n";
    }
    // Every plot of the folder: SVG inlined as markup, PNG as data: URI (a PNG
    // with an SVG of the same name is the same plot: the SVG is shown).
    std::string plots_html(const std::vector<std::string>& files) {
        std::set<std::string> svg_stems;
        for (const auto& f : files)
            if (ends_with(f, ".svg")) svg_stems.insert(f.substr(0, f.size() - 4));
        std::string h, pngs, svgs;
        for (const auto& f : files) {
            if (ends_with(f, ".svg")) {
                std::string why, markup;
                try {
                    markup = page::inline_svg(read_text_file((dir / f).string(), kSvgBytes, "plot"), "s" + std::to_string(svg_count + 1) + "-",
                                              why);
                } catch (const Error& e) {
                    why = e.what();
                }
                if (markup.empty()) {
                    h += note(f + ": " + why + "; left out");
                    continue;
                }
                plots.push_back(f);
                ++svg_count;
                svgs += figure("<div class=\"svgbox\">" + markup + "</div>", esc(f) + " (SVG, inline)");
            } else if (ends_with(f, ".png") && !svg_stems.count(f.substr(0, f.size() - 4))) {
                const std::string img = image_file(f, f, 640);
                if (starts_with(img, "<p")) {
                    h += img;
                    continue;
                }
                plots.push_back(f);
                pngs += figure(img, esc(f));
            }
        }
        return h + "<div class=\"grid\">\n" + pngs + "</div>\n" + svgs;
    }
    std::string files_table(const std::vector<std::string>& files, const std::map<std::string, std::string>& what) {
        mdata rows = list();
        for (const auto& f : files) {
            std::error_code ec;
            const uintmax_t sz = fs::file_size(dir / f, ec);
            std::string w;
            for (const auto& [pat, text] : what)
                if (f == pat || (ends_with(pat, "*") && starts_with(f, pat.substr(0, pat.size() - 1))) ||
                    (starts_with(pat, "*") && ends_with(f, pat.substr(1))))
                    w = text;
            mdata row;
            row.set("link", link(f));
            row.set("size", ec ? std::string() : human_bytes(sz));
            row.set("what", w);
            rows.push_back(row);
        }
        mdata d;
        d.set("files", rows);
        return render("files.html", d);
    }

    std::string html() const {
        mdata d;
        d.set("title", title);
        d.set("subtitle", subtitle);  // markup (escaped where it is made)
        d.set("css", std::string(report_templates::find("page.css") ? report_templates::find("page.css") : ""));
        d.set("sections", sections);
        return render("page.html", d);
    }
};

// rows of key (text) and value (markup)
std::string kv_table(const std::vector<std::pair<std::string, std::string>>& rows) {
    mdata l = list();
    for (const auto& [k, v] : rows) {
        mdata row;
        row.set("key", k);
        row.set("value", v);
        l.push_back(row);
    }
    mdata d;
    d.set("rows", l);
    return render("kv.html", d);
}

// ---------------------------------------------------------------- a run

// Per-frame latencies (ms) from a timeline: "scanout of camera frame S" minus
// "capture S-1" (the capture instant is the frame complete in DDR, as the
// report's latency_ms). Empty when the file has none.
struct Latencies {
    std::vector<double> ms;
    std::vector<std::pair<int, double>> frames;  // camera seq, latency
    bool truncated = false;
};

Latencies timeline_latencies(const fs::path& p) {
    const std::string text = read_text_file(p.string(), kTimelineBytes, "timeline");
    sweep_impl::check_depth(text, p.string());
    Latencies out;
    std::map<long, double> capture, scanout;
    // only the frame instants are kept while parsing (the rest is dropped as it is read)
    json::parser_callback_t keep = [](int, json::parse_event_t ev, json& j) {
        if (ev != json::parse_event_t::object_end || !j.is_object() || !j.contains("ph")) return true;
        const json& n = j.contains("name") ? j.at("name") : json();
        return j.at("ph") == "i" && n.is_string() &&
               (starts_with(n.get<std::string>(), "capture ") || starts_with(n.get<std::string>(), "scanout of camera frame "));
    };
    json t;
    try {
        t = json::parse(text, keep);
    } catch (const json::exception&) {
        throw Error(p.string() + ": not valid JSON (a Chrome trace-event file was expected)");
    }
    if (!t.is_object() || !t.contains("traceEvents") || !t.at("traceEvents").is_array())
        throw Error(p.string() + ": not a trace-event file (no traceEvents array)");
    out.truncated = t.contains("otherData") && t.at("otherData").is_object() && t.at("otherData").value("truncated", false) == true;
    for (const json& e : t.at("traceEvents")) {
        if (!e.is_object() || !e.contains("ts") || !e.at("ts").is_number()) continue;
        const std::string n = e.at("name").get<std::string>();
        const double ts = e.at("ts").get<double>();
        try {
            if (starts_with(n, "capture ")) capture[std::stol(n.substr(8))] = ts;
            else scanout.emplace(std::stol(n.substr(24)), ts);
        } catch (const std::exception&) {
        }
    }
    for (const auto& [seq, ts] : scanout) {
        auto c = capture.find(seq - 1);
        if (seq < 1 || c == capture.end()) continue;
        const double ms = (ts - c->second) / 1e3;  // trace-event ts are microseconds
        out.ms.push_back(ms);
        out.frames.push_back({int(seq), ms});
    }
    return out;
}

std::string resources_table(const json& res, const Device* dev) {
    struct R {
        const char* name;
        double used, cap;
    };
    auto cap_of = [&](const char* used, const char* pct, double device) {
        if (device > 0) return device;
        const double u = num(res, {used}), p = num(res, {pct});
        return p > 0 ? u / p * 100 : NAN;
    };
    const std::vector<R> rows = {
        {"BRAM36", num(res, {"bram36"}), dev ? dev->bram36 : num(res, {"bram36_capacity"})},
        {"LUT", num(res, {"lut"}), cap_of("lut", "lut_pct", dev ? dev->lut : 0)},
        {"FF", num(res, {"ff"}), cap_of("ff", "ff_pct", dev ? dev->ff : 0)},
        {"DSP", num(res, {"dsp"}), cap_of("dsp", "dsp_pct", dev ? dev->dsp : 0)},
    };
    mdata l = list();
    for (const R& r : rows) {
        const double pct = r.cap > 0 ? 100 * r.used / r.cap : NAN;
        mdata row;
        row.set("over", pct > 100);
        row.set("name", r.name);
        row.set("used", cell(r.used, 6));
        row.set("capacity", cell(r.cap, 6));
        row.set("pct", cell(pct, 3));
        row.set("bar", page::pct_bar(pct));
        l.push_back(row);
    }
    mdata d;
    d.set("device", str(res, {"device"}));
    d.set("rows", l);
    return render("resources.html", d);
}

// The figures the summary shows, each a finite number >= 0 when given (null:
// not measured, shown as such). A string or a negative count was rendered as
// if measured ("fps abc", -5 BRAM36 "fits"): the page's headline would be
// wrong without a word, so the file is refused, naming the field.
void check_run_figures(const json& r, const std::string& file) {
    static const std::vector<std::vector<const char*>> figures = {
        {"fps"}, {"frame_period_ms"}, {"latency_ms", "min"}, {"latency_ms", "mean"}, {"latency_ms", "max"},
        {"power_w", "total"}, {"power_w", "pl"}, {"power_w", "ps"}, {"power_w", "energy_per_frame_mj"},
        {"resources", "bram36"}, {"resources", "bram_pct"}, {"resources", "bram36_capacity"}, {"resources", "lut"},
        {"resources", "lut_pct"}, {"resources", "ff"}, {"resources", "ff_pct"}, {"resources", "dsp"}, {"resources", "dsp_pct"},
        {"ddr", "mb_s"}, {"ddr", "peak_mb_s"}, {"ddr", "utilisation_pct"}, {"camera", "fps"},
        {"sim", "simulated_s"}, {"sim", "wall_s"},
    };
    for (const auto& path : figures) {
        const json* c = &r;
        std::string name;
        for (const char* k : path) {
            if (!c->is_object()) {
                throw Error(file + ": " + name + " is not an object");
            }
            name += (name.empty() ? "" : ".") + std::string(k);
            if (!c->contains(k)) {
                c = nullptr;
                break;
            }
            c = &c->at(k);
        }
        if (!c || c->is_null()) continue;
        if (!c->is_number()) throw Error(file + ": " + name + " = " + c->dump() + " is not a number");
        const double v = c->get<double>();
        if (!std::isfinite(v) || v < 0) throw Error(file + ": " + name + " = " + c->dump() + " is out of range (a number >= 0)");
    }
}

// The run page (a run folder's report.json and files), one section per
// method, each filling its template (templates/run_*.html) in page order.
struct RunPage {
    Page& pg;
    const json& r;
    const json& cfg;                 // the run's resolved keys
    const std::vector<std::string> files;  // the folder's files
    const int D;                     // sgm.disparities (the colour scale)
    std::string timeline, vcd;       // the folder's timeline (trace events) and VCD ("" = none)

    RunPage(Page& page, const json& report);
    bool has(const std::string& n) const { return std::find(files.begin(), files.end(), n) != files.end(); }
    std::string key(const char* k) const { return str(cfg, {k}); }
    static const json& obj(const json& j, const char* k) {
        static const json none = json::object();
        return j.contains(k) && j.at(k).is_object() ? j.at(k) : none;
    }
    static const json& arr(const json& j, const char* k) {
        static const json none = json::array();
        return j.contains(k) && j.at(k).is_array() ? j.at(k) : none;
    }
    void summary();
    void resources();
    void frames();
    void latency();
    void activity();
    void power();
    void files_list();
    void config();
};

RunPage::RunPage(Page& page, const json& report)
    : pg(page), r(report), cfg(obj(report, "config")), files(folder_files(page.dir)), D(std::atoi(str(cfg, {"sgm.disparities"}).c_str())) {
    // the timeline: the first .json but report.json whose start is a trace-event file
    for (const auto& f : files) {
        if (!ends_with(f, ".json") || f == "report.json") continue;
        std::string head(4096, '\0');
        std::ifstream in(pg.dir / f, std::ios::binary);
        in.read(head.data(), std::streamsize(head.size()));
        head.resize(size_t(std::max<std::streamsize>(0, in.gcount())));
        if (head.find("\"traceEvents\"") != std::string::npos) {
            timeline = f;
            break;
        }
    }
    for (const auto& f : files)
        if (ends_with(f, ".vcd")) {
            vcd = f;
            break;
        }
}

// summary (templates/run_summary.html)
void RunPage::summary() {
    mdata d;
    d.set("fps", cell(num(r, {"fps"})));
    d.set("frame_period_ms", cell(num(r, {"frame_period_ms"})));
    if (obj(r, "throughput").contains("basis")) d.set("basis", str(r, {"throughput", "basis"}));
    d.set("limited_by", limited_by_text(r));
    d.set("latency_min", cell(num(r, {"latency_ms", "min"})));
    d.set("latency_mean", cell(num(r, {"latency_ms", "mean"})));
    d.set("latency_max", cell(num(r, {"latency_ms", "max"})));
    d.set("latency_samples", str(r, {"latency_ms", "samples"}));
    d.set("power_total", cell(num(r, {"power_w", "total"}), 3));
    d.set("power_pl", cell(num(r, {"power_w", "pl"}), 3));
    d.set("power_ps", cell(num(r, {"power_w", "ps"}), 3));
    d.set("energy_mj", cell(num(r, {"power_w", "energy_per_frame_mj"})));
    d.set("bram36", cell(num(r, {"resources", "bram36"})));
    d.set("bram_pct", cell(num(r, {"resources", "bram_pct"}), 3));
    d.set("lut", cell(num(r, {"resources", "lut"}), 6));
    d.set("ff", cell(num(r, {"resources", "ff"}), 6));
    d.set("dsp", cell(num(r, {"resources", "dsp"}), 6));
    d.set("feasible", obj(r, "resources").value("feasible", true) != false);
    d.set("reason", str(r, {"resources", "reason"}));
    d.set("ddr_mb_s", cell(num(r, {"ddr", "mb_s"})));
    d.set("ddr_peak_mb_s", cell(num(r, {"ddr", "peak_mb_s"})));
    d.set("ddr_pct", cell(num(r, {"ddr", "utilisation_pct"}), 3));
    d.set("camera_frames", str(r, {"camera", "frames"}));
    d.set("camera_dropped", str(r, {"camera", "dropped"}));
    d.set("camera_fps", cell(num(r, {"camera", "fps"})));
    d.set("vga_shown", str(r, {"vga", "frames_shown"}));
    d.set("vga_underflows", str(r, {"vga", "underflows"}));
    d.set("simulated_s", cell(num(r, {"sim", "simulated_s"})));
    d.set("wall_s", cell(num(r, {"sim", "wall_s"}), 3));
    d.set("config_source", str(r, {"config_source"}));
    pg.section("summary", "Summary", render("run_summary.html", d));
}

// resources against capacity (templates/run_resources.html)
void RunPage::resources() {
    const json& res = obj(r, "resources");
    Device dev;
    bool known = false;
    try {
        dev = load_device(str(res, {"device"}));
        known = true;
    } catch (const Error&) {
    }
    mdata d, mods = list();
    d.set("table", resources_table(res, known ? &dev : nullptr));
    d.set("has_modules", res.contains("modules") && res.at("modules").is_array());
    for (const json& m : arr(res, "modules")) {
        mdata row;
        row.set("name", str(m, {"name"}));
        for (const char* k : {"bram18", "lut", "ff", "dsp"}) row.set(k, cell(num(m, {k}), 6));
        mods.push_back(row);
    }
    d.set("modules", mods);
    pg.section("resources", "Resources against the device's capacity", render("run_resources.html", d));
}

// frames: input, ground truth, disparity, VGA (templates/run_frames.html)
void RunPage::frames() {
    std::vector<std::string> disp;  // disparity_NNNN.png (values)
    for (const auto& f : files)
        if (starts_with(f, "disparity_") && ends_with(f, ".png") && !ends_with(f, "_colour.png")) disp.push_back(f);
    constexpr int kShow = 420;  // px: two inputs in a row, ground truth | disparity | VGA in the next
    mdata d, inputs = list();
    const std::string mode = key("camera.mode");
    for (const char* side : {"left", "right"}) {
        const std::string n = std::string("camera_") + side + "_0000.png";
        if (!has(n)) continue;
        mdata in;
        in.set("figure", pg.figure(pg.image_file(n, n, kShow), std::string(side) + " camera, first frame (" + esc(n) + ")" +
                                                               (mode == "raw" ? ": raw, distorted; the remap IPs rectify it" : "")));
        inputs.push_back(in);
    }
    d.set("inputs", inputs);
    if (!has("camera_left_0000.png")) d.set("input_note", pg.note("no input frames in this folder (camera_left_0000.png)"));
    cv::Mat gt;
    std::string gt_html;
    if (has("builtin_gt_x256.png")) {
        try {
            gt = read_unchanged((pg.dir / "builtin_gt_x256.png").string());
        } catch (const Error& e) {
            gt_html += pg.note(e.what());
        }
        if (!gt.empty()) {
            cv::Mat g8;
            gt.convertTo(g8, CV_8U, gt.depth() == CV_16U ? 1.0 / 256 : 1.0);
            gt_html += pg.figure(pg.image_mat(colour_disparity(g8, std::max(1, D - 1)), "builtin_gt_x256.png", "ground truth", kShow),
                                 "ground truth, exact (builtin_gt_x256.png = disparity &times; 256), in the disparity's colours");
        }
    } else {
        gt_html = pg.note("no ground truth in this folder: the built-in scene writes builtin_gt_x256.png; for --left/--right inputs "
                          "compare with stereo-vp eval --gt");
    }
    d.set("ground_truth", gt_html);
    if (!disp.empty()) {
        const std::string last = disp.back();
        const std::string colour = last.substr(0, last.size() - 4) + "_colour.png";
        d.set("disparity", pg.figure(has(colour) ? pg.image_file(colour, colour, kShow) : pg.image_file(last, last, kShow),
                                     "disparity, last frame (" + esc(has(colour) ? colour : last) +
                                         "; jet colours, near = red, 0 = invalid)"));
    } else {
        d.set("disparity", pg.note("no disparity frames in this folder (disparity_NNNN.png)"));
    }
    d.set("vga", has("vga.png") ? pg.figure(pg.image_file("vga.png", "vga.png", kShow), "what the VGA monitor shows at the end (vga.png, RGB444)")
                                : pg.note("no vga.png in this folder"));
    if (!disp.empty() && !gt.empty()) {
        try {
            const cv::Mat dm = read_unchanged((pg.dir / disp.back()).string());
            EvalOptions o;
            o.gt_scale = gt.depth() == CV_16U ? 256 : 1;
            o.x_min = std::clamp(D, 0, gt.cols - 1);
            const EvalResult e = evaluate(dm, gt, o);
            mdata a;
            a.set("file", disp.back());
            a.set("x_min", std::to_string(o.x_min));
            a.set("rmse", fmt(e.rmse, 3));
            a.set("bad1", fmt(e.bad_pct[0], 3));
            a.set("bad5", fmt(e.bad_pct[1], 3));
            a.set("invalid_pct", fmt(e.pixels ? 100.0 * e.invalid / e.pixels : 0, 3));
            d.set("accuracy", render("run_accuracy.html", a));
        } catch (const Error& e) {
            d.set("accuracy", pg.note(std::string("accuracy not computed: ") + e.what()));
        }
    }
    if (disp.size() > 1) {
        mdata every, thumbs = list();
        std::vector<size_t> pick;
        for (size_t i = 0; i < std::min(disp.size(), kMaxFrameImages); ++i)
            pick.push_back(disp.size() <= kMaxFrameImages ? i : i * (disp.size() - 1) / (kMaxFrameImages - 1));
        for (size_t i : pick) {
            const std::string n = disp[i], colour = n.substr(0, n.size() - 4) + "_colour.png";
            mdata t;
            t.set("figure", pg.figure(pg.image_file(has(colour) ? colour : n, n, 240), pg.link(n)));
            thumbs.push_back(t);
        }
        every.set("thumbs", thumbs);
        every.set("more", disp.size() > kMaxFrameImages);
        every.set("shown", std::to_string(kMaxFrameImages));
        every.set("total", std::to_string(disp.size()));
        d.set("every", every);
    }
    pg.section("frames", "Frames: input, ground truth, disparity, VGA", render("run_frames.html", d));
}

// latency histogram (per frame, from the timeline; templates/run_latency.html)
void RunPage::latency() {
    mdata d;
    if (timeline.empty()) {
        d.set("note", pg.note("report.json has only the latency's min / mean / max (" + fmt(num(r, {"latency_ms", "min"})) + " / " +
                              fmt(num(r, {"latency_ms", "mean"})) + " / " + fmt(num(r, {"latency_ms", "max"})) +
                              " ms); the per-frame latencies are in a timeline: stereo-vp run --out DIR --timeline DIR/timeline.json"));
    } else {
        Latencies lat;
        std::string bad;
        try {
            lat = timeline_latencies(pg.dir / timeline);
        } catch (const Error& e) {
            bad = e.what();
        }
        if (!bad.empty()) {
            d.set("note", pg.note(bad + "; no latency histogram"));
        } else if (lat.ms.empty()) {
            d.set("note", pg.note(timeline + ": no frame was both captured and shown in it"));
        } else {
            d.set("chart", true);
            d.set("svg", page::histogram_svg(lat.ms, "Latency per frame (capture in DDR \u2192 first scanout)", "latency (ms)"));
            pg.charts.push_back("latency histogram");
            mdata frames = list();
            for (const auto& [seq, ms] : lat.frames) {
                mdata f;
                f.set("seq", std::to_string(seq));
                f.set("ms", fmt(ms, 5));
                frames.push_back(f);
            }
            d.set("frames", frames);
            d.set("timeline_link", pg.link(timeline));
            std::string checks;
            double mean = 0;
            for (double v : lat.ms) mean += v;
            mean /= double(lat.ms.size());
            const double rep = num(r, {"latency_ms", "mean"});
            if (std::isfinite(rep) && std::fabs(mean - rep) > 1e-3 * std::max(1.0, std::fabs(rep)))
                checks += pg.note(timeline + ": its latencies (mean " + fmt(mean) + " ms) differ from report.json's (" + fmt(rep) +
                                  " ms): the timeline may be of another run");
            if (lat.truncated) checks += pg.note(timeline + ": the timeline was truncated (max_events); frames may be missing");
            d.set("checks", checks);
        }
    }
    pg.section("latency", "Latency", render("run_latency.html", d));
}

// activity: blocks and ports (templates/run_activity.html)
void RunPage::activity() {
    mdata d, blocks = list(), ports = list();
    for (const json& b : arr(r, "blocks")) {
        mdata row;
        row.set("name", str(b, {"name"}));
        row.set("busy_pct", cell(num(b, {"busy_pct"}), 3));
        row.set("cycles_per_pixel", cell(num(b, {"cycles_per_pixel"})));
        row.set("rows", cell(num(b, {"rows"}), 8));
        row.set("runs", cell(num(b, {"runs"}), 8));
        row.set("bar", page::pct_bar(num(b, {"busy_pct"})));
        blocks.push_back(row);
    }
    for (const json& p : arr(r, "ports")) {
        mdata row;
        row.set("name", str(p, {"name"}));
        row.set("mb_s", cell(num(p, {"mb_s"})));
        row.set("capacity_mb_s", cell(num(p, {"capacity_mb_s"})));
        row.set("utilisation_pct", cell(num(p, {"utilisation_pct"}), 3));
        row.set("bar", page::pct_bar(num(p, {"utilisation_pct"})));
        ports.push_back(row);
    }
    d.set("blocks", blocks);
    d.set("ports", ports);
    pg.section("activity", "Blocks and ports", render("run_activity.html", d));
}

// power (templates/run_power.html)
void RunPage::power() {
    const json& pw = obj(r, "power_w");
    mdata d, rows = list(), mods = list();
    for (const char* k : {"pl_static", "pl_dynamic", "pl", "ps_static", "ps_cpu", "ddr", "camera", "ps", "total"}) {
        if (!pw.contains(k)) continue;
        mdata row;
        row.set("key", k);
        row.set("watts", cell(num(pw, {k}), 3));
        rows.push_back(row);
    }
    d.set("rows", rows);
    d.set("has_modules", pw.contains("modules") && pw.at("modules").is_array());
    for (const json& m : arr(pw, "modules")) {
        mdata row;
        row.set("name", str(m, {"name"}));
        row.set("dynamic_w", cell(num(m, {"dynamic_w"}), 3));
        row.set("activity", cell(num(m, {"activity"}), 3));
        row.set("activity_from", str(m, {"activity_from"}));
        mods.push_back(row);
    }
    d.set("modules", mods);
    if (pw.contains("model")) d.set("model", str(pw, {"model"}));
    pg.section("power", "Power", render("run_power.html", d));
}

// files: the VCD, the timeline and the rest (templates/run_files.html)
void RunPage::files_list() {
    mdata d;
    if (vcd.empty()) d.set("vcd_note", pg.note("no VCD in this folder: stereo-vp run --out DIR --vcd DIR/waves.vcd"));
    else d.set("vcd_link", pg.link(vcd));
    if (timeline.empty()) d.set("timeline_note", pg.note("no timeline in this folder: stereo-vp run --out DIR --timeline DIR/timeline.json"));
    else d.set("timeline_link", pg.link(timeline));
    std::map<std::string, std::string> what = {
        {"report.json", "the run's report"},
        {"register_trace.txt", "firmware register accesses: time ns, R/W, address, value"},
        {"vga.png", "the VGA monitor's last frame"},
        {"builtin_gt_x256.png", "ground truth of the built-in scene, disparity x 256"},
        {"builtin_calibration.yml", "the built-in scene's stereo calibration"},
        {"camera_*", "the camera's first frame"},
        {"disparity_*", "disparity frame (values, SPEC 1)"},
        {"*_colour.png", "disparity frame, colour-mapped"},
        {"remap_*", "the rectification map the remap IP decoded"},
        {"*.vcd", "waveforms (VCD)"},
        {"report.html", "this page"}};
    if (!timeline.empty()) what[timeline] = "timeline (trace events)";
    d.set("count", std::to_string(files.size()));
    d.set("table", pg.files_table(files, what));
    pg.section("files", "Files", render("run_files.html", d));
}

// configuration (templates/run_config.html)
void RunPage::config() {
    std::set<std::string> defaulted;
    for (const json& k : arr(r, "defaults_used"))
        if (k.is_string()) defaulted.insert(k.get<std::string>());
    mdata d, keys = list();
    for (const auto& [k, v] : cfg.items()) {
        mdata row;
        row.set("key", k);
        row.set("value", v.is_string() ? v.get<std::string>() : v.dump());
        row.set("defaulted", defaulted.count(k) > 0);
        keys.push_back(row);
    }
    d.set("count", std::to_string(cfg.size()));
    d.set("keys", keys);
    pg.section("config", "Configuration", render("run_config.html", d));
}

void run_page(Page& pg, const json& r) {
    RunPage p(pg, r);
    auto key = [&p](const char* k) { return p.key(k); };
    pg.kind = "run";
    pg.title = "stereo-vp run: " + pg.dir.filename().string();
    pg.subtitle = esc(key("platform.name").empty() ? "platform" : key("platform.name")) + ", " + esc(str(r, {"resources", "device"})) +
                  ", " + esc(key("sgm.blocks")) + " SGM blocks, D=" + esc(key("sgm.disparities")) + ", " + esc(key("image.width")) + "x" +
                  esc(key("image.height")) + ", " + esc(key("pl.clock_mhz")) + " MHz PL, " + esc(str(r, {"frames"})) + " frames";
    // the sections in page order
    p.summary();
    p.resources();
    p.frames();
    p.latency();
    p.activity();
    p.power();
    p.files_list();
    p.config();
}

// ---------------------------------------------------------------- a sweep (or an explore)

struct Row {
    std::map<std::string, std::string> point;  // swept key -> value
    std::map<std::string, json> values;        // column -> number (or other scalar)
    bool feasible = true, front_marked = false;
    std::string status = "ok", reason, device;
    double bram36_capacity = NAN;
};

struct Sweep {
    std::vector<std::string> keys;     // the swept keys, in order
    std::vector<std::string> columns;  // value columns, in the file's order
    std::vector<Row> rows;
    json def;                          // the sweep's definition (sweep.json), or null
    std::string source;                // the file read
    bool has_front_column = false;
};

bool truthy(const json& v) {
    if (v.is_boolean()) return v.get<bool>();
    if (v.is_number()) return v.get<double>() != 0;
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        return s == "true" || s == "1" || s == "yes" || s == "*" || s == "front";
    }
    return false;
}

// The columns that are not values shown as numbers.
bool is_meta_column(const std::string& c) { return c == "feasible" || c == "reason" || c == "status" || c == "front"; }

Sweep read_sweep_json(const fs::path& p) {
    const json j = load_json(p);
    Sweep s;
    s.source = p.filename().string();
    if (!j.contains("rows") || !j.at("rows").is_array()) throw Error(p.string() + ": has no \"rows\" array (not a sweep summary)");
    if (j.contains("sweep") && j.at("sweep").is_object()) {
        s.def = j.at("sweep");
        if (s.def.contains("grid") && s.def.at("grid").is_array())
            for (const json& a : s.def.at("grid"))
                if (a.is_object() && a.contains("key") && a.at("key").is_string()) s.keys.push_back(a.at("key").get<std::string>());
    }
    size_t i = 0;
    for (const json& r : j.at("rows")) {
        const std::string where = p.string() + ": row " + std::to_string(i++);
        if (!r.is_object() || !r.contains("point") || !r.at("point").is_object() || !r.contains("values") || !r.at("values").is_object())
            throw Error(where + " has no \"point\" and \"values\" objects");
        Row row;
        for (const auto& [k, v] : r.at("point").items()) {
            row.point[k] = v.is_string() ? v.get<std::string>() : v.dump();
            if (std::find(s.keys.begin(), s.keys.end(), k) == s.keys.end()) s.keys.push_back(k);
        }
        for (const auto& [k, v] : r.at("values").items()) {
            if (k == "front") {
                row.front_marked = truthy(v), s.has_front_column = true;
                continue;
            }
            if (v.is_structured()) continue;
            row.values[k] = v;
            if (std::find(s.columns.begin(), s.columns.end(), k) == s.columns.end()) s.columns.push_back(k);
        }
        if (r.contains("feasible") && r.at("feasible").is_boolean()) row.feasible = r.at("feasible").get<bool>();
        row.status = str(r, {"status"}).empty() ? "ok" : str(r, {"status"});
        row.reason = str(r, {"reason"});
        row.device = str(r, {"device"});
        row.bram36_capacity = num(r, {"bram36_capacity"});
        if (r.contains("front")) row.front_marked = truthy(r.at("front")), s.has_front_column = true;
        // other scalar fields an explore may add (quality, ranks): shown as columns
        for (const auto& [k, v] : r.items()) {
            static const std::set<std::string> known = {"index", "point", "status", "values", "feasible", "reason", "simulated",
                                                        "device", "bram36_capacity", "wall_s", "config", "report", "front"};
            if (known.count(k) || v.is_structured() || v.is_null()) continue;
            row.values[k] = v;
            if (std::find(s.columns.begin(), s.columns.end(), k) == s.columns.end()) s.columns.push_back(k);
        }
        s.rows.push_back(std::move(row));
    }
    // the file's own column order when it gives one (sweep.json "columns")
    if (j.contains("columns") && j.at("columns").is_array()) {
        std::vector<std::string> ordered;
        for (const json& c : j.at("columns"))
            if (c.is_string() && std::find(s.columns.begin(), s.columns.end(), c.get<std::string>()) != s.columns.end())
                ordered.push_back(c.get<std::string>());
        for (const auto& c : s.columns)
            if (std::find(ordered.begin(), ordered.end(), c) == ordered.end()) ordered.push_back(c);
        s.columns = ordered;
    }
    return s;
}

// RFC 4180 records of a CSV text (quoted fields may hold commas, quotes, newlines).
// A closing quote ends its field: text after it (`"a"b,`) is refused with its
// line, since it was glued to the field and a later quote then swallowed the
// line break, losing the next row.
std::vector<std::vector<std::string>> parse_csv(const std::string& t, const std::string& where) {
    std::vector<std::vector<std::string>> out;
    std::vector<std::string> rec;
    std::string f;
    bool q = false, any = false, closed = false;  // closed: a quoted field just ended
    size_t line = 1, opened = 1;                  // physical lines (a quoted field may span several)
    for (size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (q) {
            if (c == '"' && i + 1 < t.size() && t[i + 1] == '"') f += '"', ++i;
            else if (c == '"') q = false, closed = true;
            else f += c, line += c == '\n';
        } else if (closed && c != ',' && c != '\n' && c != '\r') {
            throw Error(where + ": line " + std::to_string(line) + ": text after a quoted field's closing quote (a field is \"...\" or unquoted)");
        } else if (c == '"') {
            if (!f.empty()) throw Error(where + ": line " + std::to_string(line) + ": a quote inside an unquoted field (quote the whole field)");
            q = true, any = true, opened = line;
        } else if (c == ',') {
            rec.push_back(f), f.clear(), any = true, closed = false;
        } else if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < t.size() && t[i + 1] == '\n') ++i;
            if (any || !f.empty()) rec.push_back(f), out.push_back(rec);
            rec.clear(), f.clear(), any = false, closed = false;
            ++line;
        } else {
            f += c, any = true;
        }
    }
    if (q) throw Error(where + ": line " + std::to_string(opened) + ": a quoted field is not closed (the file is cut short?)");
    if (any || !f.empty()) rec.push_back(f), out.push_back(rec);
    return out;
}

Sweep read_sweep_csv(const fs::path& p) {
    const std::string text = read_text_file(p.string(), kCsvBytes, "file");
    const auto recs = parse_csv(text, p.string());
    if (recs.empty()) throw Error(p.string() + ": is empty");
    const auto& head = recs[0];
    Sweep s;
    s.source = p.filename().string();
    // the swept keys come first, up to the first value column
    size_t nkeys = 0;
    auto is_value = [](const std::string& c) {
        return c == "fps" || starts_with(c, "latency_ms.") || starts_with(c, "resources.") || starts_with(c, "power_w.") ||
               starts_with(c, "quality.") || is_meta_column(c);
    };
    while (nkeys < head.size() && !is_value(head[nkeys])) ++nkeys;
    if (nkeys == head.size() || std::find(head.begin(), head.end(), "fps") == head.end())
        throw Error(p.string() + ": not a sweep table (no fps column after the swept keys)");
    s.keys.assign(head.begin(), head.begin() + long(nkeys));
    for (size_t c = nkeys; c < head.size(); ++c)
        if (!is_meta_column(head[c])) s.columns.push_back(head[c]);
        else if (head[c] == "front") s.has_front_column = true;
    for (size_t i = 1; i < recs.size(); ++i) {
        if (recs[i].size() != head.size())
            throw Error(p.string() + ": line " + std::to_string(i + 1) + " has " + std::to_string(recs[i].size()) + " fields, the header " +
                        std::to_string(head.size()));
        Row row;
        for (size_t c = 0; c < head.size(); ++c) {
            const std::string& v = recs[i][c];
            if (c < nkeys) row.point[head[c]] = v;
            else if (head[c] == "feasible") row.feasible = v != "false";
            else if (head[c] == "reason") row.reason = v;
            else if (head[c] == "status") row.status = v.empty() ? "ok" : v;
            else if (head[c] == "front") row.front_marked = truthy(json(v));
            else if (v.empty()) row.values[head[c]] = nullptr;
            else {
                char* end = nullptr;
                const double d = std::strtod(v.c_str(), &end);
                row.values[head[c]] = end && *end == 0 ? json(d) : json(v);
            }
        }
        s.rows.push_back(std::move(row));
    }
    return s;
}

double rv(const Row& r, const std::string& c) {
    auto it = r.values.find(c);
    return it != r.values.end() && it->second.is_number() ? it->second.get<double>() : NAN;
}

std::string label_of(const Sweep& s, const Row& r) {
    std::string l;
    for (const auto& k : s.keys) {
        auto it = r.point.find(k);
        l += (l.empty() ? "" : " ") + k + "=" + (it != r.point.end() ? it->second : "?");
    }
    return l;
}

void sweep_page(Page& pg, const Sweep& s, bool explore) {
    const std::vector<std::string> files = folder_files(pg.dir);
    pg.kind = explore ? "explore" : "sweep";
    pg.title = std::string(explore ? "stereo-vp explore: " : "stereo-vp sweep: ") + pg.dir.filename().string();
    size_t infeasible = 0;
    std::map<std::string, size_t> status;
    for (const Row& r : s.rows) {
        status[r.status]++;
        infeasible += !r.feasible;
    }
    std::string keys;
    for (const auto& k : s.keys) keys += (keys.empty() ? "" : ", ") + k;
    pg.subtitle = std::to_string(s.rows.size()) + " points over " + esc(keys.empty() ? "no swept key" : keys) + " (from " + esc(s.source) + ")";

    // capacities of each device named by the rows (for LUT/FF/DSP %)
    std::map<std::string, Device> devices;
    for (const Row& r : s.rows)
        if (!r.device.empty() && !devices.count(r.device)) {
            try {
                devices[r.device] = load_device(r.device);
            } catch (const Error&) {
                devices[r.device] = Device{};
            }
        }
    auto pct_of = [&](const Row& r, const std::string& col) {
        if (col == "resources.bram36") {
            const double p = rv(r, "resources.bram_pct");
            if (std::isfinite(p)) return p;
            const double cap = std::isfinite(r.bram36_capacity) ? r.bram36_capacity : devices.count(r.device) ? devices[r.device].bram36 : 0;
            return cap > 0 ? 100 * rv(r, col) / cap : NAN;
        }
        auto it = devices.find(r.device);
        if (it == devices.end()) return double(NAN);
        const double cap = col == "resources.lut" ? it->second.lut : col == "resources.ff" ? it->second.ff : it->second.dsp;
        return cap > 0 ? 100 * rv(r, col) / cap : NAN;
    };

    // the fronts: fps against each cost, among the feasible simulated points
    struct FrontSpec {
        std::string col, title, xlabel;
    };
    // (axis labels: the words and units of every plot, apps/plot_style.h)
    std::vector<FrontSpec> specs = {{"power_w.total", "fps vs total power", plot::quantity_label("power_w.total")},
                                    {"resources.bram36", "fps vs BRAM", plot::quantity_label("resources.bram36")}};
    if (std::find(s.columns.begin(), s.columns.end(), "quality.bad5") != s.columns.end())
        specs.push_back({"quality.bad5", "fps vs quality (bad 5)", plot::quantity_label("quality.bad5")});
    std::vector<std::set<size_t>> fronts;  // row indices on each front
    std::string charts;
    for (const auto& sp : specs) {
        std::vector<page::ChartPoint> pts;
        std::vector<size_t> idx;
        for (size_t i = 0; i < s.rows.size(); ++i) {
            const Row& r = s.rows[i];
            page::ChartPoint p;
            p.x = rv(r, sp.col);
            p.y = rv(r, "fps");
            p.feasible = r.feasible && r.status == "ok";
            p.tip = label_of(s, r) + "\nfps " + fmt(p.y) + "\n" + sp.col + " " + fmt(p.x) + (r.feasible ? "" : "\ndoes not fit: " + r.reason) +
                    (r.status == "ok" ? "" : "\nstatus " + r.status);
            pts.push_back(p);
            idx.push_back(i);
        }
        page::pareto_front(pts);
        std::set<size_t> on;
        for (size_t k = 0; k < pts.size(); ++k)
            if (pts[k].front) on.insert(idx[k]), pts[k].tip += "\non the Pareto front";
        fronts.push_back(on);
        size_t plotted = 0;
        for (const auto& p : pts) plotted += std::isfinite(p.x) && std::isfinite(p.y);
        // one chart and its front (templates/sweep_front.html)
        mdata d;
        if (plotted == 0) {
            d.set("note", pg.note(sp.title + ": no point has both values"));
        } else {
            d.set("chart", true);
            d.set("svg", page::scatter_svg(pts, sp.title, sp.xlabel, plot::quantity_label("fps")));
            pg.charts.push_back(sp.title);
            // the front's points, readable without hovering
            std::vector<size_t> on_sorted(on.begin(), on.end());
            std::sort(on_sorted.begin(), on_sorted.end(), [&](size_t a, size_t b) { return rv(s.rows[a], sp.col) < rv(s.rows[b], sp.col); });
            mdata front = list();
            for (size_t i : on_sorted) {
                mdata row;
                row.set("label", label_of(s, s.rows[i]));
                row.set("fps", cell(rv(s.rows[i], "fps")));
                row.set("x", cell(rv(s.rows[i], sp.col)));
                front.push_back(row);
            }
            d.set("count", std::to_string(on.size()));
            d.set("col", sp.col);
            d.set("front", front);
        }
        charts += render("sweep_front.html", d);
    }

    // -- summary
    {
        std::vector<std::pair<std::string, std::string>> rows;
        if (s.def.is_object() && s.def.contains("grid") && s.def.at("grid").is_array())
            for (const json& a : s.def.at("grid")) {
                std::string vals;
                if (a.contains("values") && a.at("values").is_array())
                    for (const json& v : a.at("values")) vals += (vals.empty() ? "" : ", ") + (v.is_string() ? v.get<std::string>() : v.dump());
                rows.push_back({"grid " + str(a, {"key"}), esc(vals)});
            }
        else
            for (const auto& k : s.keys) {
                std::vector<std::string> vals;
                for (const Row& r : s.rows)
                    if (std::find(vals.begin(), vals.end(), r.point.at(k)) == vals.end()) vals.push_back(r.point.at(k));
                std::string v;
                for (const auto& x : vals) v += (v.empty() ? "" : ", ") + x;
                rows.push_back({"key " + k, esc(v)});
            }
        if (s.def.is_object()) {
            std::string sets;
            if (s.def.contains("sets") && s.def.at("sets").is_array())
                for (const json& v : s.def.at("sets")) sets += (sets.empty() ? "" : " ") + (v.is_string() ? v.get<std::string>() : v.dump());
            rows.push_back({"fixed --set", sets.empty() ? "none" : esc(sets)});
            rows.push_back({"platform", esc(str(s.def, {"platform"}).empty() ? "built-in Zedboard (platform/zedboard.yml)" : str(s.def, {"platform"}))});
            // (a sweep without --frames records 0: the platform's own count, not zero frames; issue 24)
            const std::string fr = str(s.def, {"frames"});
            rows.push_back({"frames per point", esc(fr.empty() || fr == "0" ? "the platform's firmware.frames" : fr)});
        }
        std::string st;
        for (const auto& [k, n] : status) st += (st.empty() ? "" : ", ") + std::to_string(n) + " " + k;
        rows.push_back({"points", std::to_string(s.rows.size()) + " (" + esc(st) + "), " + std::to_string(infeasible) + " do not fit the device"});
        size_t best = s.rows.size();
        for (size_t i = 0; i < s.rows.size(); ++i)
            if (s.rows[i].feasible && std::isfinite(rv(s.rows[i], "fps")) && (best == s.rows.size() || rv(s.rows[i], "fps") > rv(s.rows[best], "fps")))
                best = i;
        if (best < s.rows.size())
            rows.push_back({"fastest that fits", "<b>" + cell(rv(s.rows[best], "fps")) + " fps</b> at " + esc(label_of(s, s.rows[best])) + " (" +
                                                     cell(rv(s.rows[best], "power_w.total"), 3) + " W, " + cell(rv(s.rows[best], "resources.bram36")) +
                                                     " BRAM36)"});
        pg.section("summary", "Summary", kv_table(rows));
    }
    // -- the points, with resources against capacity
    {
        // shown: keys, the headline values, resources with their % bars, then
        // every column that is not one of the report's own (quality, ranks...)
        std::vector<std::pair<std::string, std::string>> cols = {{"fps", "fps"},
                                                                 {"latency_ms.mean", "latency ms (mean)"},
                                                                 {"power_w.total", "power W"},
                                                                 {"power_w.energy_per_frame_mj", "mJ / frame"}};
        std::vector<std::string> extra;
        for (const auto& c : s.columns)
            if (!(c == "fps" || starts_with(c, "latency_ms.") || starts_with(c, "power_w.") || starts_with(c, "resources.") || c == "index" ||
                  c == "wall_s" || starts_with(c, "energy")))
                extra.push_back(c);
        // (templates/sweep_points.html: the resources' columns are BRAM36, LUT, FF, DSP, in this order)
        mdata d, keys = list(), heads = list(), extras = list(), rows = list();
        for (const auto& k : s.keys) keys.push_back(k);
        for (const auto& [c, name] : cols) {
            mdata h;
            h.set("column", c);
            h.set("name", name);
            heads.push_back(h);
        }
        for (const auto& c : extra) extras.push_back(c);
        for (size_t i = 0; i < s.rows.size(); ++i) {
            const Row& r = s.rows[i];
            const bool front = s.has_front_column ? r.front_marked : fronts[0].count(i) > 0;
            mdata row, point = list(), values = list(), res = list(), extra_values = list();
            row.set("bad", !r.feasible);
            row.set("front", r.feasible && front);  // a point that does not fit is red, whatever its front
            for (const auto& k : s.keys) point.push_back(r.point.count(k) ? r.point.at(k) : std::string());
            for (const auto& [c, name] : cols) values.push_back(cell(rv(r, c)));
            for (const char* c : {"resources.bram36", "resources.lut", "resources.ff", "resources.dsp"}) {
                const double p = pct_of(r, c);
                mdata e;
                e.set("used", cell(rv(r, c), 6));
                e.set("bar", page::pct_bar(p));
                e.set("pct", std::isfinite(p) ? fmt(p, 3) + " %" : std::string());
                res.push_back(e);
            }
            for (const auto& c : extra) {
                auto it = r.values.find(c);
                extra_values.push_back(it == r.values.end() || it->second.is_null() ? std::string()
                                       : it->second.is_number()                     ? fmt(it->second.get<double>())
                                       : it->second.is_string()                     ? it->second.get<std::string>()
                                                                                    : it->second.dump());
            }
            row.set("point", point);
            row.set("values", values);
            row.set("resources", res);
            row.set("extra_values", extra_values);
            row.set("front_marked", r.front_marked);
            row.set("feasible", r.feasible);
            row.set("status", r.status);
            if (!r.reason.empty()) row.set("reason", r.reason);  // (an empty string would be a true section)
            rows.push_back(row);
        }
        d.set("keys", keys);
        d.set("cols", heads);
        d.set("extra", extras);
        d.set("has_front_column", s.has_front_column);
        d.set("rows", rows);
        d.set("source_link", pg.link(s.source));
        pg.section("points", "Points, and their resources against the device's capacity", render("sweep_points.html", d));
    }
    // (templates/sweep_pareto.html)
    {
        mdata d;
        d.set("charts", charts);
        pg.section("pareto", "Pareto fronts", render("sweep_pareto.html", d));
    }
    // -- the folder's plots
    {
        std::string h = pg.plots_html(files);
        if (pg.plots.empty()) h += pg.note("no plots in this folder (the sweep writes them with gnuplot)");
        pg.section("plots", "Plots", h);
    }
    // -- files
    {
        const std::map<std::string, std::string> what = {{"sweep.csv", "the points table (SPEC 12)"},
                                                         {"sweep.json", "summary: definition, columns, rows"},
                                                         {"sweep.jsonl", "the records: every point's configuration and report"},
                                                         {"sweep-plots.gp", "the plots' gnuplot script (data inline)"},
                                                         {"*.png", "plot (PNG)"},
                                                         {"*.svg", "plot (SVG)"},
                                                         {"report.html", "this page"}};
        pg.section("files", "Files", pg.files_table(files, what));
    }
}

}  // namespace

json write_report_page(const PageRequest& req) {
    if (req.dir.empty()) throw Error("report: a folder is required (stereo-vp report DIR)");
    const fs::path dir = req.dir;
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw Error(req.dir + ": no such folder");
    if (!fs::is_directory(dir, ec)) throw Error(req.dir + ": not a folder");
    const bool run = fs::is_regular_file(dir / "report.json", ec);
    const bool sweep_json = fs::is_regular_file(dir / "sweep.json", ec), sweep_csv = fs::is_regular_file(dir / "sweep.csv", ec);
    if (run && (sweep_json || sweep_csv))
        throw Error(req.dir + ": holds both a run's report.json and a sweep's " + (sweep_json ? "sweep.json" : "sweep.csv") +
                    "; which is it?");
    if (!run && !sweep_json && !sweep_csv)
        throw Error(req.dir + ": neither a run folder (report.json) nor a sweep folder (sweep.json, sweep.csv)");
    const fs::path out = req.out.empty() ? dir / "report.html" : fs::path(req.out);
    if (fs::is_directory(out, ec)) throw Error(out.string() + ": is a folder; --out names the page's file");

    Page pg;
    pg.dir = dir;
    pg.page_dir = fs::absolute(out).parent_path();
    if (run) {
        const json r = load_json(dir / "report.json");
        if (!r.contains("fps") || !r.contains("resources"))
            throw Error((dir / "report.json").string() + ": not a run's report (no fps or resources)");
        check_run_figures(r, (dir / "report.json").string());
        run_page(pg, r);
    } else {
        const Sweep s = sweep_json ? read_sweep_json(dir / "sweep.json") : read_sweep_csv(dir / "sweep.csv");
        if (s.rows.empty()) throw Error((dir / s.source).string() + ": has no points");
        const bool explore = fs::exists(dir / "explore.json", ec) || fs::exists(dir / "explore.jsonl", ec);
        sweep_page(pg, s, explore);
    }
    const std::string html = pg.html();
    write_text(out.string(), html);  // atomic: a failure leaves no half page
    json sections = json::array();
    for (const auto& [id, h] : pg.toc) sections.push_back(id);
    return {{"out", out.string()}, {"folder", req.dir},    {"kind", pg.kind},   {"bytes", html.size()}, {"sections", sections},
            {"plots", pg.plots},   {"images", pg.images}, {"charts", pg.charts}, {"links", pg.links},   {"notes", pg.notes}};
}


// ---------------------------------------------------------------- report A --compare B

namespace {

json load_run_report(const std::string& d, const char* which) {
    if (d.empty()) throw Error(std::string("report --compare: the ") + which + " folder is empty");
    std::error_code ec;
    const fs::path dir = d;
    if (!fs::exists(dir, ec)) throw Error(d + ": no such folder");
    if (!fs::is_directory(dir, ec)) throw Error(d + ": not a folder");
    if (!fs::is_regular_file(dir / "report.json", ec))
        throw Error(d + ": not a run folder (no report.json); --compare takes two run folders (stereo-vp run --out DIR)");
    const json r = load_json(dir / "report.json");
    if (!r.contains("fps") || !r.contains("resources")) throw Error((dir / "report.json").string() + ": not a run's report (no fps or resources)");
    check_run_figures(r, (dir / "report.json").string());
    return r;
}

// "+1.234" / "-0.5" / "0": a difference as a person reads it
std::string signed_fmt(double v, int digits = 4) {
    if (!std::isfinite(v)) return "";
    if (v == 0) return "0";
    return (v > 0 ? "+" : "") + fmt(v, digits);
}

}  // namespace

json compare_runs(const PageRequest& req, std::string& text) {
    const json a = load_run_report(req.dir, "first");
    const json b = load_run_report(req.compare, "second");
    const fs::path out = req.out;
    std::error_code ec;
    if (!req.out.empty() && fs::is_directory(out, ec)) throw Error(req.out + ": is a folder; --out names the page's file");

    json rows = json::array();
    auto add = [&](const std::string& group, const std::string& name, const std::string& unit, double va, double vb) {
        json row = {{"group", group}, {"name", name}, {"unit", unit}, {"a", nullptr}, {"b", nullptr}, {"delta", nullptr}, {"delta_pct", nullptr}};
        if (std::isfinite(va)) row["a"] = va;
        if (std::isfinite(vb)) row["b"] = vb;
        if (std::isfinite(va) && std::isfinite(vb)) {
            row["delta"] = vb - va;
            if (va != 0) row["delta_pct"] = 100 * (vb - va) / std::fabs(va);
        }
        rows.push_back(row);
    };
    auto fig = [&](const std::string& group, const std::string& name, const std::string& unit, std::initializer_list<const char*> path) {
        add(group, name, unit, num(a, path), num(b, path));
    };
    fig("throughput", "fps", "fps", {"fps"});
    fig("throughput", "frame period", "ms", {"frame_period_ms"});
    fig("latency", "min", "ms", {"latency_ms", "min"});
    fig("latency", "mean", "ms", {"latency_ms", "mean"});
    fig("latency", "max", "ms", {"latency_ms", "max"});
    fig("power", "total", "W", {"power_w", "total"});
    fig("power", "PL", "W", {"power_w", "pl"});
    fig("power", "PS + camera", "W", {"power_w", "ps"});
    fig("power", "energy per frame", "mJ", {"power_w", "energy_per_frame_mj"});
    fig("resources", "BRAM36", "tiles", {"resources", "bram36"});
    fig("resources", "BRAM", "% of device", {"resources", "bram_pct"});
    fig("resources", "LUT", "LUTs", {"resources", "lut"});
    fig("resources", "FF", "FFs", {"resources", "ff"});
    fig("resources", "DSP", "DSPs", {"resources", "dsp"});
    fig("DDR", "traffic", "MB/s", {"ddr", "mb_s"});
    fig("DDR", "busy", "%", {"ddr", "utilisation_pct"});
    // busy per block and port, matched by name (a block only one run has shows on one side)
    auto named = [&](const char* list, const char* group, const char* field, const std::string& unit) {
        std::vector<std::string> names;
        std::map<std::string, double> va, vb;
        for (const auto& [side, r] : {std::pair<std::map<std::string, double>*, const json*>{&va, &a}, {&vb, &b}})
            if (r->contains(list) && r->at(list).is_array())
                for (const json& e : r->at(list)) {
                    const std::string n = str(e, {"name"});
                    if (n.empty()) continue;
                    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
                    (*side)[n] = num(e, {field});
                }
        for (const std::string& n : names) add(group, n, unit, va.count(n) ? va[n] : NAN, vb.count(n) ? vb[n] : NAN);
    };
    named("blocks", "busy per block", "busy_pct", "%");
    named("ports", "busy per port", "utilisation_pct", "%");
    auto limit = [](const json& r) {
        std::string l = limited_by_text(r);
        return l;
    };
    const json limited = {{"a", limit(a)}, {"b", limit(b)}};

    // the terminal table
    auto cellt = [](const json& v) { return v.is_number() ? fmt(v.get<double>()) : std::string("-"); };
    std::string t = "stereo-vp report: A = " + req.dir + ", B = " + req.compare + "\n";
    char line[512];
    std::snprintf(line, sizeof line, "  %-34s %12s %12s %12s %9s\n", "", "A", "B", "B - A", "%");
    t += line;
    std::string group;
    for (const json& r : rows) {
        if (r["group"] != group) {
            group = r["group"].get<std::string>();
            t += group + "\n";
        }
        const std::string name = r["name"].get<std::string>() + " (" + r["unit"].get<std::string>() + ")";
        std::snprintf(line, sizeof line, "  %-34s %12s %12s %12s %9s\n", name.c_str(), cellt(r["a"]).c_str(), cellt(r["b"]).c_str(),
                      r["delta"].is_number() ? signed_fmt(r["delta"].get<double>()).c_str() : "-",
                      r["delta_pct"].is_number() ? (signed_fmt(r["delta_pct"].get<double>(), 3) + " %").c_str() : "-");
        t += line;
    }
    t += "limited by\n  A: " + limited["a"].get<std::string>() + "\n  B: " + limited["b"].get<std::string>() + "\n";
    text = t;

    json doc = {{"a", req.dir}, {"b", req.compare}, {"rows", rows}, {"limited_by", limited}};
    if (!req.out.empty()) {
        Page pg;
        pg.kind = "compare";
        pg.dir = req.dir;
        pg.page_dir = fs::absolute(out).parent_path();
        pg.title = "stereo-vp report: " + fs::path(req.dir).filename().string() + " vs " + fs::path(req.compare).filename().string();
        pg.subtitle = "A = " + esc(req.dir) + ", B = " + esc(req.compare) + "; B &minus; A and its % of A";
        std::string h = "<table><tr><th></th><th class=\"n\">A</th><th class=\"n\">B</th><th class=\"n\">B &minus; A</th><th class=\"n\">%</th></tr>\n";
        group.clear();
        for (const json& r : rows) {
            if (r["group"] != group) {
                group = r["group"].get<std::string>();
                h += "<tr><th colspan=\"5\">" + esc(group) + "</th></tr>\n";
            }
            h += "<tr><td>" + esc(r["name"].get<std::string>() + " (" + r["unit"].get<std::string>() + ")") + "</td><td class=\"n\">" +
                 esc(cellt(r["a"])) + "</td><td class=\"n\">" + esc(cellt(r["b"])) + "</td><td class=\"n\">" +
                 esc(r["delta"].is_number() ? signed_fmt(r["delta"].get<double>()) : "-") + "</td><td class=\"n\">" +
                 esc(r["delta_pct"].is_number() ? signed_fmt(r["delta_pct"].get<double>(), 3) + " %" : "-") + "</td></tr>\n";
        }
        h += "</table>\n";
        pg.section("compare", "Side by side", h);
        pg.section("limits", "What limits each",
                   kv_table({{"A", esc(limited["a"].get<std::string>())}, {"B", esc(limited["b"].get<std::string>())}}));
        const std::string html = pg.html();
        write_text(out.string(), html);  // atomic: a failure leaves no half page
        doc["out"] = out.string();
        doc["bytes"] = html.size();
    }
    return doc;
}

namespace cli {
void add_report_command(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "report",
        "one self-contained HTML page of a run or sweep folder: summary, resources against capacity, frames, latency, plots, "
        "Pareto fronts");
    cmd->footer(
        "A run folder (stereo-vp run --out DIR; add --vcd DIR/waves.vcd --timeline DIR/timeline.json for the links and the latency\n"
        "histogram): summary (fps, latency, power, resources), resources against the device, input / ground truth / disparity /\n"
        "VGA frames, per-frame latency histogram (from the timeline), blocks and ports, power, files, configuration.\n"
        "A sweep folder (stereo-vp sweep --out DIR; or any folder with the same sweep.json or sweep.csv): the points table with\n"
        "resources against capacity, Pareto fronts (fps vs power, vs BRAM, vs quality.bad5 when present; hover for a point's keys),\n"
        "every plot (SVG inline), files. Images are data: URIs and nothing is loaded from the network.\n"
        "stereo-vp report A --compare B: two run folders side by side, B - A and its % of A (docs/report.md).");
    auto req = std::make_shared<PageRequest>();
    auto json_out = std::make_shared<bool>(false);
    cmd->add_option("DIR", req->dir, "the run or sweep folder")->required();
    cmd->add_option("--out", req->out, "the page to write (default DIR/report.html; with --compare: none)");
    cmd->add_flag("--json", *json_out, "print one JSON document of what was written (file, kind, sections, plots, images, notes)");
    auto* compare = cmd->add_option("--compare", req->compare,
                    "B: a second run folder; prints DIR's and B's figures side by side with B - A (fps, latency, power, "
                    "resources, DDR, busy per block and port, what limits each); writes a page only with --out");
    cmd->callback([=] {
        if (compare->count()) {
            std::string text;
            const json j = compare_runs(*req, text);
            if (*json_out) std::printf("%s\n", j.dump(2).c_str());
            else {
                std::printf("%s", text.c_str());
                if (j.contains("out")) std::printf("report: %s (compare, %zu kB)\n", j.at("out").get<std::string>().c_str(),
                                                   size_t(j.at("bytes").get<size_t>() / 1024));
            }
            return;
        }
        const json j = write_report_page(*req);
        if (*json_out) std::printf("%s\n", j.dump(2).c_str());
        else {
            std::printf("report: %s (%s, %zu kB)\n", j.at("out").get<std::string>().c_str(), j.at("kind").get<std::string>().c_str(),
                        size_t(j.at("bytes").get<size_t>() / 1024));
            for (const auto& n : j.at("notes")) std::printf("  note: %s\n", n.get<std::string>().c_str());
        }
    });
}
}  // namespace cli

}  // namespace svp
