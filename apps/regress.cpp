#include "apps/regress.h"
#include "util/install_paths.h"

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>
#include "svp/golden/config.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"
#include "elab/platform_config.h"
#include "util/process_pool.h"
#include "util/signals.h"


namespace fs = std::filesystem;
using nlohmann::json;

namespace svp {

namespace {

// ---------------------------------------------------------------- scenarios

struct Scenario {
    std::string name;
    fs::path dir;
    std::vector<std::string> args;  // `stereo-vp run` arguments, paths resolved
    std::string skip;               // non-empty: why it cannot run here
    // non-empty: the one line why its scenario or reference files are refused
    // (unreadable, out of range): reported as REFUSED, never run, never compared
    std::string refused;
};

std::string read_file(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// references: through the one atomic writer, fsynced (svp::write_text)
void write_file(const fs::path& p, const std::string& text) { write_text(p.string(), text, true); }

fs::path project_dir() { return svp::source_dir(); }

// `shared:X` -> SHARED/X; relative paths: the scenario folder, then the project.
// X stays inside SHARED: `shared:../x` or `shared:/etc/x` would read a file the
// reference data does not hold (and skip, not fail, when it is absent).
fs::path resolve(const std::string& v, const fs::path& scenario_dir, const fs::path& shared, bool* is_shared,
                 const std::string& what) {
    if (v.rfind("shared:", 0) == 0) {
        if (is_shared) *is_shared = true;
        const fs::path rel = fs::path(v.substr(7)).lexically_normal();
        if (rel.empty() || rel.is_absolute() || rel.has_root_name() || *rel.begin() == "..")
            throw Error(what + " = '" + v + "' leaves the shared folder (shared:PATH is relative, inside it)");
        return shared / rel;
    }
    const fs::path p(v);
    if (p.is_absolute()) return p;
    if (fs::exists(scenario_dir / p)) return scenario_dir / p;
    return project_dir() / p;
}

Scenario load_scenario_file(const fs::path& dir, const fs::path& shared) {
    Scenario s;
    s.dir = dir;
    s.name = dir.filename().string();
    const fs::path file = dir / "scenario.yml";
    const YAML::Node y = load_yaml_file(file.string(), "scenario file");
    if (!y.IsMap()) throw Error(file.string() + ": not a map of run arguments");
    for (const auto& kv : y) {
        if (!kv.first.IsScalar()) throw Error(file.string() + ": a key that is not a name (platform, sets, left, right, calib, frames, description)");
        const std::string k = kv.first.Scalar();
        if (k != "platform" && k != "sets" && k != "left" && k != "right" && k != "calib" && k != "frames" &&
            k != "description")
            throw Error(file.string() + ": unknown key '" + k + "' (platform, sets, left, right, calib, frames, description)");
        if (k != "sets" && !kv.second.IsScalar()) throw Error(file.string() + ": " + k + " must be a single value");
    }
    auto path_arg = [&](const char* key, const char* opt) {
        if (!y[key]) return;
        bool from_shared = false;
        const fs::path p = resolve(y[key].Scalar(), dir, shared, &from_shared, file.string() + ": " + key);
        // only inputs from shared/ may be absent (a machine without the reference
        // data skips those scenarios); the scenario's own files must be there
        if (!fs::exists(p)) {
            if (!from_shared) throw Error(file.string() + ": " + key + " " + p.string() + " does not exist");
            if (s.skip.empty()) s.skip = "shared input missing: " + p.string();
        }
        s.args.push_back(opt);
        s.args.push_back(p.string());
    };
    path_arg("platform", "--platform");
    if (y["sets"]) {
        if (!y["sets"].IsSequence()) throw Error(file.string() + ": sets: expected a list of KEY=VALUE");
        for (const auto& v : y["sets"]) {
            if (!v.IsScalar()) throw Error(file.string() + ": sets: expected a list of KEY=VALUE");
            const std::string kv = v.Scalar();
            const auto eq = kv.find('=');
            if (eq == std::string::npos || eq == 0) throw Error(file.string() + ": sets: '" + kv + "' is not KEY=VALUE");
            const KeySpec* spec = find_key(kv.substr(0, eq));
            if (!spec) throw Error(file.string() + ": sets: unknown key '" + kv.substr(0, eq) + "'" + did_you_mean_key(kv.substr(0, eq)));
            // out of range here, not in the run: a refused scenario, not a failed one
            KeySpec named = *spec;
            named.key = kv.substr(0, eq);
            check_value(named, kv.substr(eq + 1), file.string() + ": sets");
            s.args.push_back("--set");
            s.args.push_back(kv);
        }
    }
    path_arg("left", "--left");
    path_arg("right", "--right");
    path_arg("calib", "--calib");
    if (y["frames"]) {
        const std::string f = y["frames"].Scalar();
        int n = 0;
        try {
            n = parse_int(f, file.string() + ": frames");
        } catch (const Error&) {
            throw Error(file.string() + ": frames = '" + f + "' is not a whole number");
        }
        if (n < 1 || n > 100000) throw Error(file.string() + ": frames = " + f + " is out of range [1, 100000]");
        s.args.push_back("--frames");
        s.args.push_back(std::to_string(n));
    }
    return s;
}

// A scenario whose scenario.yml is refused is kept, marked REFUSED, so that
// the others still run and the table shows it beside them.
Scenario load_scenario(const fs::path& dir, const fs::path& shared) {
    try {
        return load_scenario_file(dir, shared);
    } catch (const Error& e) {
        Scenario s;
        s.dir = dir;
        s.name = dir.filename().string();
        s.refused = e.what();
        return s;
    }
}

std::vector<Scenario> find_scenarios(const fs::path& dir, const fs::path& shared) {
    std::vector<Scenario> out;
    if (!fs::is_directory(dir)) throw Error(dir.string() + ": not a folder");
    if (fs::is_regular_file(dir / "scenario.yml")) {
        out.push_back(load_scenario(dir, shared));
        return out;
    }
    std::vector<fs::path> dirs;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_directory() && fs::is_regular_file(e.path() / "scenario.yml")) dirs.push_back(e.path());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& d : dirs) out.push_back(load_scenario(d, shared));
    if (out.empty()) throw Error(dir.string() + ": no scenario folders (each with scenario.yml)");
    return out;
}

// ---------------------------------------------------------------- one run

struct Frame {
    std::string file, size, type, sha256;
    cv::Mat image;
};

struct RunResult {
    bool ok = false;
    bool refused = false;  // the run exited 2: it refused its input (SPEC 12a)
    std::string error;
    double wall_s = 0;
    std::vector<Frame> frames;
    std::string trace;
    json report;
};

std::string sha256_hex(const void* data, size_t len) {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    if (!EVP_Digest(data, len, md, &n, EVP_sha256(), nullptr)) throw Error("SHA-256 failed (OpenSSL)");
    static const char* hex = "0123456789abcdef";
    std::string s;
    for (unsigned i = 0; i < n; ++i) {
        s += hex[md[i] >> 4];
        s += hex[md[i] & 15];
    }
    return s;
}

// SHA-256 of the pixel data: rows top to bottom, no padding, as decoded.
std::string pixel_sha256(const cv::Mat& m) {
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    return sha256_hex(c.data, c.total() * c.elemSize());
}

std::string type_name(const cv::Mat& m) {
    static const char* depth[] = {"8U", "8S", "16U", "16S", "32S", "32F", "64F", "16F"};
    return std::string(depth[m.depth()]) + "C" + std::to_string(m.channels());
}

// A scenario's `stereo-vp run` in a child of the process pool (util/process_pool.h):
// its stdout and stderr are the pool's log, its outputs go to `work`/out.
ProcessPool::Body run_body(const Scenario& s, const std::string& exe, const fs::path& work) {
    std::vector<std::string> args = {exe, "run"};
    args.insert(args.end(), s.args.begin(), s.args.end());
    args.push_back("--out");
    args.push_back((work / "out").string());
    return [args](int) mutable {
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        std::fprintf(stderr, "cannot run %s\n", argv[0]);
        return 127;
    };
}

fs::path make_work_dir() {
    std::string tmpl = (fs::temp_directory_path() / "svp_regress_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw Error("cannot create a temporary folder");
    return tmpl;
}

RunResult collect_run(const ChildResult& c, const fs::path& work) {
    RunResult r;
    r.wall_s = c.wall_s;
    const fs::path out = work / "out";
    if (!c.exited_ok()) {
        std::string err = c.last_log_line();
        if (WIFEXITED(c.status) && WEXITSTATUS(c.status) == 2) {
            // the child's one line, without its "stereo-vp: error: " (ours is added once)
            r.refused = true;
            const std::string prefix = "stereo-vp: error: ";
            if (err.rfind(prefix, 0) == 0) err.erase(0, prefix.size());
            r.error = err.empty() ? "exited with 2 (bad input)" : err;
            return r;
        }
        r.error = (WIFEXITED(c.status) ? "run exited with " + std::to_string(WEXITSTATUS(c.status))
                                       : "run killed by signal " + std::to_string(WTERMSIG(c.status))) +
                  (err.empty() ? "" : ": " + err);
        return r;
    }
    try {
        r.report = json::parse(read_file(out / "report.json"));
        if (!fs::is_regular_file(out / "register_trace.txt")) throw Error("run wrote no register_trace.txt");
        r.trace = read_file(out / "register_trace.txt");
        std::vector<fs::path> pngs;
        for (const auto& e : fs::directory_iterator(out)) {
            const std::string n = e.path().filename().string();
            // disparity_NNNN.png (not the colour-mapped companions)
            if (n.size() == 18 && n.rfind("disparity_", 0) == 0 && n.compare(14, 4, ".png") == 0 &&
                n.find_first_not_of("0123456789", 10) == 14)
                pngs.push_back(e.path());
        }
        std::sort(pngs.begin(), pngs.end());
        for (const auto& p : pngs) {
            Frame f;
            f.file = p.filename().string();
            f.image = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
            if (f.image.empty()) throw Error(p.string() + ": cannot read");
            f.size = std::to_string(f.image.cols) + "x" + std::to_string(f.image.rows);
            f.type = type_name(f.image);
            f.sha256 = pixel_sha256(f.image);
            r.frames.push_back(std::move(f));
        }
        r.ok = true;
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    return r;
}

// ---------------------------------------------------------------- references

struct Metric {
    std::string key;
    bool null = false;
    double value = 0;
    std::string tolerance;  // "exact", "N%" or an absolute number
};

std::vector<Metric> metrics_of(const json& r) {
    std::vector<Metric> m;
    auto add = [&](const std::string& k, const json& v, const char* tol) {
        Metric x;
        x.key = k;
        x.null = !v.is_number();
        x.value = x.null ? 0 : v.get<double>();
        x.tolerance = tol;
        m.push_back(x);
    };
    add("fps", r.value("fps", json()), "1%");
    const json lat = r.value("latency_ms", json::object());
    for (const char* k : {"min", "mean", "max"}) add(std::string("latency_ms.") + k, lat.value(k, json()), "1%");
    for (const auto& b : r.value("blocks", json::array()))
        add("blocks." + b.value("name", std::string("?")) + ".cycles", b.value("cycles", json()), "0.5%");
    for (const auto& p : r.value("ports", json::array())) {
        const std::string n = p.value("name", std::string("?"));
        add("ports." + n + ".read_bytes", p.value("read_bytes", json()), "exact");
        add("ports." + n + ".write_bytes", p.value("write_bytes", json()), "exact");
    }
    return m;
}

std::string fmt_num(double v) {
    char b[64];
    if (std::fabs(v) < 9e15 && v == std::floor(v)) std::snprintf(b, sizeof b, "%.0f", v);
    else std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

std::string yaml_key(const std::string& k) {
    for (char c : k)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '/')) return "\"" + k + "\"";
    return k;
}

// A tolerance: "exact", "N%" or an absolute number, N finite and >= 0.
// Anything else used to be read by atof as 0 ("abc") or a negative bound
// ("-5%"), so every value came out MOVED: a difference where the reference
// itself is unreadable.
void check_tolerance(const std::string& t, const std::string& what) {
    if (t == "exact") return;
    const std::string n = !t.empty() && t.back() == '%' ? t.substr(0, t.size() - 1) : t;
    double v = NAN;
    try {
        v = parse_double(n, what);
    } catch (const Error&) {
    }
    if (!(v >= 0) || !std::isfinite(v))
        throw Error(what + " = '" + t + "' is not exact, N% or a number >= 0");
}

// The timing reference, checked whole: a file that exists but cannot be read
// as a map of KEY: {value, tolerance} is refused (it names the file and the
// field) rather than compared as if it held no metrics. No file: empty.
std::map<std::string, Metric> load_timing(const fs::path& p, bool update) {
    std::map<std::string, Metric> m;
    if (!fs::is_regular_file(p)) return m;
    const std::string f = p.string();
    const YAML::Node y = load_yaml_file(f, "timing reference");
    // --update rewrites an empty one (it has no hand-edited tolerances to keep)
    if (update && (!y || y.IsNull() || (y.IsMap() && y.size() == 0))) return m;
    if (!y || y.IsNull()) throw Error(f + ": is empty (regenerate it with stereo-vp regress --update)");
    if (!y.IsMap()) throw Error(f + ": not a map of METRIC: {value, tolerance}");
    for (const auto& kv : y) {
        if (!kv.first.IsScalar()) throw Error(f + ": a metric name that is not a name");
        Metric x;
        x.key = kv.first.Scalar();
        const std::string what = f + ": " + x.key;
        if (!kv.second.IsMap()) throw Error(what + ": expected {value: N, tolerance: T}");
        const YAML::Node v = kv.second["value"], t = kv.second["tolerance"];
        if (!v) throw Error(what + ".value: missing");
        if (!v.IsNull() && !v.IsScalar()) throw Error(what + ".value: not a number");
        x.null = v.IsNull() || v.Scalar() == "~";
        if (!x.null) {
            try {
                x.value = parse_double(v.Scalar(), what + ".value");
            } catch (const Error&) {
                throw Error(what + ".value = '" + v.Scalar() + "' is not a number");
            }
            if (!std::isfinite(x.value)) throw Error(what + ".value = '" + v.Scalar() + "' is not a finite number");
        }
        if (t && !t.IsScalar()) throw Error(what + ".tolerance: not exact, N% or a number");
        x.tolerance = t ? t.Scalar() : "exact";
        check_tolerance(x.tolerance, what + ".tolerance");
        m[x.key] = x;
    }
    if (m.empty()) throw Error(f + ": holds no metrics (regenerate it with stereo-vp regress --update)");
    return m;
}

std::string timing_yaml(const std::vector<Metric>& ms) {
    std::string s =
        "# Timing reference, written by `stereo-vp regress --update` (edit tolerances by hand; --update keeps them).\n"
        "# tolerance: exact | N% (relative to value) | a number (absolute)\n";
    size_t w = 0;
    for (const auto& m : ms) w = std::max(w, yaml_key(m.key).size() + 1);
    for (const auto& m : ms) {
        std::string k = yaml_key(m.key) + ":";
        k.resize(w + 1, ' ');
        s += k + "{value: " + (m.null ? std::string("~") : fmt_num(m.value)) + ", tolerance: \"" + m.tolerance + "\"}\n";
    }
    return s;
}

// The frame reference, checked whole like the timing one: an empty file or a
// frame without its file name or SHA-256 is refused, naming the field (yaml-cpp's
// own "invalid node; this may result from using a map iterator ..." was
// passed through before). No file: no frames.
std::vector<Frame> load_expected(const fs::path& p) {
    std::vector<Frame> v;
    if (!fs::is_regular_file(p)) return v;
    const std::string f = p.string();
    const YAML::Node y = load_yaml_file(f, "frame reference");
    if (!y || y.IsNull()) throw Error(f + ": is empty (regenerate it with stereo-vp regress --update)");
    if (!y.IsMap() || !y["frames"]) throw Error(f + ": frames: missing (a list of {file, size, type, sha256})");
    const YAML::Node frames = y["frames"];
    if (frames.IsNull()) return v;  // what --update writes for a run of no frames
    if (!frames.IsSequence()) throw Error(f + ": frames: not a list of {file, size, type, sha256}");
    for (size_t i = 0; i < frames.size(); ++i) {
        const YAML::Node e = frames[i];
        const std::string what = f + ": frames[" + std::to_string(i) + "]";
        if (!e.IsMap()) throw Error(what + ": not a map {file, size, type, sha256}");
        auto field = [&](const char* k, bool required) -> std::string {
            const YAML::Node n = e[k];
            if (!n) {
                if (required) throw Error(what + "." + k + ": missing");
                return "";
            }
            if (!n.IsScalar()) throw Error(what + "." + k + ": not a single value");
            return n.Scalar();
        };
        Frame x;
        x.file = field("file", true);
        x.size = field("size", false);
        x.type = field("type", false);
        x.sha256 = field("sha256", true);
        if (x.sha256.size() != 64 || x.sha256.find_first_not_of("0123456789abcdef") != std::string::npos)
            throw Error(what + ".sha256 = '" + x.sha256 + "' is not a SHA-256 (64 lower-case hex digits)");
        v.push_back(x);
    }
    return v;
}

std::string expected_yaml(const std::vector<Frame>& fs_) {
    std::string s =
        "# Disparity frames of this scenario, written by `stereo-vp regress --update`.\n"
        "# sha256: SHA-256 of the pixel data (rows top to bottom, no padding, as decoded from the PNG).\n"
        "frames:\n";
    for (const auto& f : fs_)
        s += "  - {file: " + f.file + ", size: " + f.size + ", type: " + f.type + ", sha256: " + f.sha256 + "}\n";
    return s;
}

// 8-bit, 160 pixels wide (aspect kept), INTER_AREA: for people, not compared.
cv::Mat thumbnail(const cv::Mat& d) {
    cv::Mat g = d;
    if (g.channels() > 1) cv::cvtColor(g, g, cv::COLOR_BGR2GRAY);
    double lo = 0, hi = 0;
    cv::minMaxLoc(g, &lo, &hi);
    cv::Mat e;
    g.convertTo(e, CV_8U, hi > 0 ? 255.0 / hi : 1.0);
    const int w = 160, h = std::max(1, int(std::lround(160.0 * d.rows / d.cols)));
    cv::Mat t;
    cv::resize(e, t, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    return t;
}

std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> v;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
}

// ---------------------------------------------------------------- comparison

// A scenario's references, read (and checked) before any run: a bad one
// refuses the scenario instead of being compared as a difference.
struct References {
    std::vector<Frame> expected;
    std::map<std::string, Metric> timing;
};

// --update rewrites expected.yml whatever it holds, so only its timing.yml
// (whose tolerances are kept) must be readable then.
References load_references(const Scenario& s, bool update) {
    References r;
    r.timing = load_timing(s.dir / "timing.yml", update);
    try {
        r.expected = load_expected(s.dir / "expected.yml");
    } catch (const Error&) {
        if (!update) throw;
    }
    return r;
}

struct Row {
    std::string scenario, what, expected, got, delta, status;
};

bool within(const Metric& e, const Metric& g, std::string& delta) {
    if (e.null || g.null) {
        delta = "";
        return e.null && g.null;
    }
    const double d = g.value - e.value;
    const std::string& t = e.tolerance;
    if (!t.empty() && t.back() == '%') {
        const double rel = e.value != 0 ? d / std::fabs(e.value) : (d == 0 ? 0 : INFINITY);
        char b[64];
        std::snprintf(b, sizeof b, "%+.3f %% (tol %s)", rel * 100, t.c_str());
        delta = b;
        return std::fabs(rel) * 100 <= std::atof(t.c_str()) * (1 + 1e-12);
    }
    if (t == "exact") {
        delta = d == 0 ? "0" : (d > 0 ? "+" : "") + fmt_num(d) + " (exact)";
        return d == 0;
    }
    delta = (d >= 0 ? "+" : "") + fmt_num(d) + " (tol " + t + ")";
    return std::fabs(d) <= std::atof(t.c_str());
}

struct Outcome {
    std::vector<Row> rows;
    std::vector<std::string> notes;
    bool differs = false;
};

Outcome compare(const Scenario& s, const RunResult& r, const References& refs) {
    Outcome o;
    auto row = [&](std::string what, std::string e, std::string g, std::string d, bool ok) {
        o.rows.push_back({s.name, std::move(what), std::move(e), std::move(g), std::move(d), ok ? "ok" : "MOVED"});
        if (!ok) o.differs = true;
    };
    const auto short_hash = [](const std::string& h) { return h.size() > 16 ? h.substr(0, 16) : h; };

    // disparity frames: SHA-256, exact
    const std::vector<Frame>& exp = refs.expected;
    if (exp.size() != r.frames.size())
        row("frames", exp.empty() && !fs::exists(s.dir / "expected.yml") ? "(no expected.yml)" : std::to_string(exp.size()),
            std::to_string(r.frames.size()), "", false);
    for (size_t i = 0; i < std::max(exp.size(), r.frames.size()); ++i) {
        const Frame* e = i < exp.size() ? &exp[i] : nullptr;
        const Frame* g = i < r.frames.size() ? &r.frames[i] : nullptr;
        const std::string what = (g ? g->file : e->file) + " sha256";
        const bool same = e && g && e->sha256 == g->sha256;
        std::string d;
        if (e && g && !same && !e->size.empty() && e->size != g->size) d = "size " + e->size + " -> " + g->size;
        else if (e && g && !same) d = "pixels differ";
        row(what, e ? short_hash(e->sha256) : "-", g ? short_hash(g->sha256) : "-", d, same);
    }

    // register trace: exact, first differing line
    const fs::path tref = s.dir / "register_trace.txt";
    if (!fs::is_regular_file(tref)) {
        row("register_trace.txt", "(missing)", std::to_string(lines_of(r.trace).size()) + " lines", "", false);
    } else {
        const auto el = lines_of(read_file(tref)), gl = lines_of(r.trace);
        size_t i = 0;
        while (i < el.size() && i < gl.size() && el[i] == gl[i]) ++i;
        const bool same = i == el.size() && i == gl.size();
        row("register_trace.txt", std::to_string(el.size()) + " lines", std::to_string(gl.size()) + " lines",
            same ? "" : "line " + std::to_string(i + 1), same);
        if (!same)
            o.notes.push_back(s.name + ": register_trace.txt differs first at line " + std::to_string(i + 1) +
                              ":\n    expected: " + (i < el.size() ? el[i] : "<end of trace>") +
                              "\n    got:      " + (i < gl.size() ? gl[i] : "<end of trace>"));
    }

    // timing: within tolerances
    const std::map<std::string, Metric>& tref_m = refs.timing;
    const std::vector<Metric> got = metrics_of(r.report);
    if (tref_m.empty()) row("timing.yml", "(missing)", "", "", false);
    std::map<std::string, bool> seen;
    for (const Metric& g : got) {
        seen[g.key] = true;
        const auto it = tref_m.find(g.key);
        const std::string gv = g.null ? "~" : fmt_num(g.value);
        if (it == tref_m.end()) {
            if (!tref_m.empty()) row(g.key, "(not in timing.yml)", gv, "", false);
            continue;
        }
        std::string d;
        const bool ok = within(it->second, g, d);
        row(g.key, it->second.null ? "~" : fmt_num(it->second.value), gv, d, ok);
    }
    for (const auto& [k, e] : tref_m)
        if (!seen.count(k)) row(k, e.null ? "~" : fmt_num(e.value), "(not in report)", "", false);
    return o;
}

void update_references(const Scenario& s, const RunResult& r, const References& refs) {
    // keep hand-edited tolerances
    const std::map<std::string, Metric>& old = refs.timing;
    std::vector<Metric> ms = metrics_of(r.report);
    for (Metric& m : ms)
        if (const auto it = old.find(m.key); it != old.end()) m.tolerance = it->second.tolerance;
    write_file(s.dir / "timing.yml", timing_yaml(ms));
    write_file(s.dir / "expected.yml", expected_yaml(r.frames));
    write_file(s.dir / "register_trace.txt", r.trace);
    for (const auto& e : fs::directory_iterator(s.dir)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("thumb_", 0) == 0 && e.path().extension() == ".png") fs::remove(e.path());
    }
    for (size_t i = 0; i < r.frames.size(); ++i) {
        char n[64];
        std::snprintf(n, sizeof n, "thumb_%04zu.png", i);
        if (!cv::imwrite((s.dir / n).string(), thumbnail(r.frames[i].image)))
            throw Error((s.dir / n).string() + ": cannot write");
    }
}

void print_table(const std::vector<Row>& rows) {
    const char* head[] = {"scenario", "what", "expected", "got", "delta", "status"};
    size_t w[6];
    for (int i = 0; i < 6; ++i) w[i] = std::strlen(head[i]);
    auto cells = [](const Row& r) { return std::vector<const std::string*>{&r.scenario, &r.what, &r.expected, &r.got, &r.delta, &r.status}; };
    for (const Row& r : rows) {
        const auto c = cells(r);
        for (int i = 0; i < 6; ++i) w[i] = std::max(w[i], c[i]->size());
    }
    auto line = [&](const std::vector<std::string>& c) {
        std::string s;
        for (int i = 0; i < 6; ++i) {
            std::string x = c[i];
            if (i < 5) x.resize(w[i], ' ');
            s += x + (i < 5 ? "  " : "");
        }
        while (!s.empty() && s.back() == ' ') s.pop_back();
        std::printf("%s\n", s.c_str());
    };
    line({head[0], head[1], head[2], head[3], head[4], head[5]});
    std::string rule;
    for (int i = 0; i < 6; ++i) rule += std::string(w[i], '-') + (i < 5 ? "  " : "");
    std::printf("%s\n", rule.c_str());
    for (const Row& r : rows) {
        const auto c = cells(r);
        line({*c[0], *c[1], *c[2], *c[3], *c[4], *c[5]});
    }
}

}  // namespace

int run_regress(const RegressOptions& opt) {
    const fs::path shared = opt.shared.empty() ? fs::path(default_shared_dir()) : fs::path(opt.shared);
    const std::string exe = opt.exe.empty() ? fs::read_symlink("/proc/self/exe").string() : opt.exe;
    std::vector<Scenario> scenarios = find_scenarios(opt.dir, shared);
    std::vector<References> refs(scenarios.size());
    for (size_t i = 0; i < scenarios.size(); ++i)
        if (scenarios[i].refused.empty()) try {
                refs[i] = load_references(scenarios[i], opt.update);
            } catch (const Error& e) {
                scenarios[i].refused = e.what();
            }
    const auto t0 = std::chrono::steady_clock::now();

    // run the scenarios in child processes (SystemC elaborates once per process)
    std::vector<RunResult> results(scenarios.size());
    std::map<size_t, fs::path> work;  // scenario -> its temporary folder
    const size_t jobs = size_t(std::max(1, opt.jobs));
    ProcessPool pool{int(jobs)};
    // SIGINT/SIGTERM: stop the children (each removes its own staging), wait
    // for them, remove their work folders, and leave the references untouched.
    auto remove_work = [&] {
        std::error_code ec;
        for (auto& [i, w] : work) fs::remove_all(w, ec);
        work.clear();
    };
    auto stop_all = [&] {
        pool.stop_all(SIGTERM);
        remove_work();
        throw_if_stopped();
    };
    pool.set_on_eintr([&] {
        if (stop_signal()) stop_all();
    });
    size_t ended = 0, to_run = 0;  // progress
    for (const Scenario& sc : scenarios) to_run += sc.skip.empty() && sc.refused.empty();
    auto wait_one = [&] {
        const std::optional<ChildResult> c = pool.wait_one();
        if (stop_signal()) stop_all();
        if (!c) return;
        const size_t i = c->tag;
        results[i] = collect_run(*c, work.at(i));
        std::error_code ec;
        fs::remove_all(work.at(i), ec);
        work.erase(i);
        ++ended;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        char eta[64] = "";
        if (ended < to_run) std::snprintf(eta, sizeof eta, ", ETA %.0f s", el / double(ended) * double(to_run - ended));
        std::fprintf(opt.json ? stderr : stdout, "regress: %-12s %s in %.1f s [%zu/%zu, %.0f s%s]\n", scenarios[i].name.c_str(),
                     results[i].ok ? "ran" : results[i].refused ? "REFUSED" : "FAILED", results[i].wall_s, ended, to_run, el, eta);
        std::fflush(nullptr);
    };
    try {
        for (size_t next = 0; next < scenarios.size(); ++next) {
            if (!scenarios[next].refused.empty()) continue;  // reported below, never run
            if (!scenarios[next].skip.empty()) {
                std::fprintf(opt.json ? stderr : stdout, "regress: %-12s SKIPPED (%s)\n", scenarios[next].name.c_str(),
                             scenarios[next].skip.c_str());
                continue;
            }
            while (pool.full()) wait_one();
            if (stop_signal()) stop_all();
            work[next] = make_work_dir();
            pool.start(next, run_body(scenarios[next], exe, work[next]));
        }
        while (pool.running() > 0) wait_one();
    } catch (...) {
        pool.stop_all(SIGTERM);
        remove_work();
        throw;
    }

    std::vector<Row> rows;
    std::vector<std::string> notes;
    int differ = 0, failed = 0, skipped = 0, updated = 0;
    std::vector<std::string> refusals;  // one stderr line each
    // Nothing is rewritten when any scenario is refused: --update would
    // otherwise leave a set of references that was never one regress's.
    bool any_refused = false;
    for (size_t i = 0; i < scenarios.size(); ++i) any_refused |= !scenarios[i].refused.empty() || results[i].refused;
    const bool update = opt.update && !any_refused;
    for (size_t i = 0; i < scenarios.size(); ++i) {
        const Scenario& s = scenarios[i];
        if (!s.refused.empty()) {
            rows.push_back({s.name, "(all)", "", "", s.refused, "REFUSED"});
            refusals.push_back(s.refused);
            continue;
        }
        if (results[i].refused) {
            // the run refused its input (exit 2): the scenario is wrong, not the platform
            rows.push_back({s.name, "run", "", "", results[i].error, "REFUSED"});
            refusals.push_back((s.dir / "scenario.yml").string() + ": its run refuses the input: " + results[i].error);
            continue;
        }
        if (!s.skip.empty()) {
            rows.push_back({s.name, "(all)", "", "", s.skip, "SKIPPED"});
            ++skipped;
            continue;
        }
        const RunResult& r = results[i];
        if (!r.ok) {
            rows.push_back({s.name, "run", "", "", r.error, "FAILED"});
            notes.push_back(s.name + ": " + r.error);
            ++failed;
            continue;
        }
        Outcome o = compare(s, r, refs[i]);
        rows.insert(rows.end(), o.rows.begin(), o.rows.end());
        notes.insert(notes.end(), o.notes.begin(), o.notes.end());
        if (o.differs) ++differ;
        if (update) {
            update_references(s, r, refs[i]);
            ++updated;
        }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (opt.json) {
        json j;
        j["rows"] = json::array();
        for (const Row& r : rows)
            j["rows"].push_back({{"scenario", r.scenario}, {"what", r.what}, {"expected", r.expected}, {"got", r.got},
                                 {"delta", r.delta}, {"status", r.status}});
        j["notes"] = notes;
        j["scenarios"] = scenarios.size();
        j["differ"] = differ;
        j["failed"] = failed;
        j["refused"] = refusals.size();
        j["skipped"] = skipped;
        j["updated"] = updated;
        j["wall_s"] = wall;
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        print_table(rows);
        for (const auto& n : notes) std::printf("%s\n", n.c_str());
        // "N refused" only when there are: a normal run's summary stays as it was
        std::printf("regress: %zu scenarios, %d differ, %d failed, ", scenarios.size(), differ, failed);
        if (!refusals.empty()) std::printf("%zu refused, ", refusals.size());
        std::printf("%d skipped, %.1f s", skipped, wall);
        if (update) std::printf("; references of %d rewritten in %s", updated, opt.dir.c_str());
        else if (opt.update) std::printf("; no references rewritten (a scenario is refused)");
        std::printf("\n");
    }
    // a refusal (exit 2, SPEC 12a) outranks a difference (exit 1): the
    // references or the scenario are unreadable, nothing was compared there
    std::fflush(stdout);
    for (const auto& m : refusals) std::fprintf(stderr, "stereo-vp: error: %s\n", one_line(m).c_str());
    if (!refusals.empty()) return 2;
    if (failed) return 1;
    return (differ && !opt.update) ? 1 : 0;
}

namespace cli {

void add_regress_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("regress", "rerun the reference scenarios and compare with the stored traces");
    auto opt = std::make_shared<RegressOptions>();
    cmd->add_option("dir", opt->dir, "folder of scenario folders (default traces)");
    cmd->add_flag("--update", opt->update, "rewrite the references from the new runs");
    cmd->add_option("--shared", opt->shared, std::string("the shared/ folder for shared: inputs (") + kSharedDefaultHelp + ")");
    cmd->add_option("--jobs", opt->jobs, "scenarios simulated at once, 1..256 (default 1)")->check(CLI::Range(1, 256).description(""));
    cmd->add_flag("--json", opt->json, "print one JSON document (every row, the counts) instead of the table");
    cmd->callback([opt] {
        const int rc = run_regress(*opt);
        std::fflush(stdout);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace cli

}  // namespace svp
