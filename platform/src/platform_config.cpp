#include "platform_config.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <yaml-cpp/yaml.h>
#include "svp/golden/config.h"
#include "svp/golden/error.h"
#include "svp/golden/input_limits.h"

namespace svp {

const std::vector<KeySpec>& key_registry() {
    using K = KeySpec;
    static const std::vector<KeySpec> keys = {
        {"platform.name", K::Text, "zedboard", 0, 0, {}, "board name"},
        {"platform.device", K::Text, "xc7z020", 0, 0, {"xc7z020", "xc7z045"}, "Zynq device (capacities in platform/devices/)"},
        {"image.width", K::Int, "640", 16, 4096, {}, "frame width"},
        {"image.height", K::Int, "480", 8, 4096, {}, "frame height"},
        {"ps.cpu_mhz", K::Real, "667", 50, 2000, {}, "ARM clock (Zedboard 667, PYNQ-Z1 650)"},
        {"ps.gp_read_ns", K::Real, "200", 0, 10000, {}, "CPU register read over M_AXI_GP0 (published ~200 ns)"},
        {"ps.gp_write_ns", K::Real, "60", 0, 10000, {}, "CPU posted register write (published ~60 ns)"},
        {"pl.clock_mhz", K::Real, "100", 1, 500, {}, "FCLK0, the PL clock of every accelerator"},
        {"ddr.bus_bits", K::Int, "32", 16, 32, {"16", "32"}, "DDR DQ width: the Zynq-7000 PS DDR controller is 16 or 32 bit (UG585 ch. 10; Zedboard 32, PYNQ-Z1 16)"},
        {"ddr.mt_s", K::Real, "1066", 100, 4000, {}, "DDR transfers per second / 1e6 (DDR3-1066)"},
        {"ddr.read_latency_ns", K::Real, "200", 0, 100000, {}, "idle read latency from an HP port"},
        {"ddr.write_latency_ns", K::Real, "80", 0, 5000, {}, "write response latency"},
        {"ddr.load_latency_ns", K::Real, "0", 0, 5000, {}, "extra read latency from CPU load (up to ~650 => ~85 PL cycles)"},
        {"ddr.burst_efficiency", K::Real, "0.9", 0.05, 1, {}, "bus efficiency of long sequential bursts"},
        {"ddr.single_efficiency", K::Real, "0.75", 0.05, 1, {}, "bus efficiency of scattered single accesses"},
        {"hp0.data_bits", K::Int, "64", 32, 64, {"32", "64"}, "S_AXI_HP0 data width: 32 or 64 bit (UG585 ch. 5)"},
        {"smartconnect.latency_cycles", K::Real, "12", 0, 1000, {}, "SmartConnect request+response pipeline, PL cycles"},
        {"remap.count", K::Int, "2", 0, 2, {}, "remap_hls instances (2, or 0 for a rectified camera)"},
        {"remap.base", K::Int, "0x43C00000", 0x40000000, 0x7FFF0000, {}, "remap_hls_0 base on M_AXI_GP0"},
        {"remap.stride", K::Int, "0x10000", 0x10000, 0x1000000, {}, "address step between instances"},
        {"remap.cycles_per_pixel", K::Real, "8", 1, 1000, {}, "II of the remap pixel loop"},
        {"sgm.blocks", K::Int, "5", 1, 64, {}, "SGM blocks = image sections"},
        {"sgm.base", K::Int, "0x43C20000", 0x40000000, 0x7FFF0000, {}, "SGM_GreyCost_0 base"},
        {"sgm.stride", K::Int, "0x10000", 0x10000, 0x1000000, {}, "address step between blocks"},
        {"sgm.disparities", K::Int, "92", 1, 256, {}, "D"},
        {"sgm.window", K::Int, "7", 3, 9, {}, "census window w (odd)"},
        {"sgm.p1", K::Int, "8", 0, 255, {}, "P1"},
        {"sgm.p2", K::Int, "96", 0, 255, {}, "P2"},
        {"sgm.census_compare", K::Text, "lt", 0, 0, {"lt", "le"}, "census bit I(q) < I(p) (SPEC) or <= (the board)"},
        {"sgm.out_col_shift", K::Int, "0", -64, 64, {}, "output columns late by this (the board: r)"},
        {"sgm.section_overlap", K::Int, "0", 0, 4096, {}, "warm-up rows each block aggregates above its section"},
        {"sgm.pipeline_depth", K::Real, "20", 0, 1000, {}, "depth of the II=1 disparity loop"},
        {"sgm.pixel_overhead", K::Real, "5", 0, 1000, {}, "per-pixel loop overhead cycles (calibrated, see README)"},
        {"vga.base", K::Int, "0", 0, 0x7FFF0000, {}, "VGA scanout base (0 = next free 64 KiB slot after the SGM blocks)"},
        {"vga.colour", K::Flag, "false", 0, 0, {}, "jet colour map instead of grey"},
        {"vga.gain", K::Int, "32", 1, 65535, {}, "grey = disparity * gain / 16"},
        {"vga.trace_lines", K::Flag, "false", 0, 0, {}, "drive hsync per line (for VCD; slower)"},
        {"camera.fps", K::Real, "30", 0.1, 1000, {}, "camera frame rate"},
        {"camera.mode", K::Text, "raw", 0, 0, {"raw", "rectified"}, "raw: remap rectifies; rectified: camera does (RealSense)"},
        {"camera.usb_mb_s", K::Real, "35", 0.1, 10000, {}, "rate frames arrive at (USB 2.0 bulk ~35 MB/s)"},
        {"camera.power_w", K::Real, "0.6", 0, 100, {}, "camera draw, constant (USB 2.0 UVC stereo camera ~0.5-0.75 W at 5 V; power model)"},
        {"camera.base", K::Int, "0xE0002000", 0xE0000000, 0xE0300000, {}, "capture device registers (USB0)"},
        {"firmware.frames", K::Int, "3", 1, 100000, {}, "disparity frames to produce"},
        {"firmware.buffering", K::Text, "double", 0, 0, {"single", "double"}, "rectified-image buffering"},
        {"firmware.wait", K::Text, "irq", 0, 0, {"irq", "poll"}, "wait for ap_done by interrupt or polling"},
        {"firmware.poll_us", K::Int, "50", 1, 100000, {}, "polling period"},
        {"firmware.buffer_base", K::Int, "0x10000000", 0, 0x1FF00000, {}, "the contiguous buffer in DDR"},
        {"sim.quantum_ns", K::Real, "10000", 1, 1e9, {}, "TLM global quantum (temporal decoupling)"},
        {"sim.threads", K::Int, "0", 0, 256, {}, "worker threads for the golden compute (0 = all cores)"},
    };
    return keys;
}

const KeySpec* find_key(const std::string& key) {
    for (const KeySpec& k : key_registry())
        if (k.key == key) return &k;
    return nullptr;
}

double parse_number(const std::string& t, const std::string& what) {
    if (t.empty()) throw Error(what + ": empty value");
    char* end = nullptr;
    double v;
    if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) v = double(std::strtoull(t.c_str(), &end, 16));
    else v = std::strtod(t.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) throw Error(what + ": '" + t + "' is not a number");
    return v;
}

PlatformConfig PlatformConfig::defaults() {
    PlatformConfig c;
    for (const KeySpec& k : key_registry()) {
        c.values_[k.key] = k.fallback;
        c.origin_[k.key] = "default";
    }
    return c;
}

void PlatformConfig::set(const std::string& key, const std::string& value, const std::string& origin) {
    const KeySpec* k = find_key(key);
    if (!k) throw Error(origin + ": unknown key '" + key + "'");
    const std::string what = origin + ": " + key;
    std::string v = value;
    switch (k->kind) {
        case KeySpec::Int: {
            const double n = parse_number(value, what);
            if (n != std::floor(n)) throw Error(what + " = " + value + " must be a whole number");
            if (n < k->min || n > k->max)
                throw Error(what + " = " + value + " is out of range [" + std::to_string(int64_t(k->min)) + ", " +
                            std::to_string(int64_t(k->max)) + "]");
            if (!k->choices.empty()) {
                bool ok = false;
                std::string all;
                for (const auto& c : k->choices) {
                    ok |= std::stod(c) == n;
                    all += (all.empty() ? "" : ", ") + c;
                }
                if (!ok) throw Error(what + " = " + value + " is not one of " + all);
            }
            break;
        }
        case KeySpec::Real: {
            const double n = parse_number(value, what);
            if (n < k->min || n > k->max) {
                char b[64];
                std::snprintf(b, sizeof b, " is out of range [%g, %g]", k->min, k->max);
                throw Error(what + " = " + value + b);
            }
            break;
        }
        case KeySpec::Flag:
            if (value == "true" || value == "1" || value == "yes" || value == "on") v = "true";
            else if (value == "false" || value == "0" || value == "no" || value == "off") v = "false";
            else throw Error(what + " = " + value + " must be true or false");
            break;
        case KeySpec::Text:
            if (!k->choices.empty()) {
                bool ok = false;
                std::string all;
                for (const auto& c : k->choices) {
                    ok |= c == value;
                    all += (all.empty() ? "" : ", ") + c;
                }
                if (!ok) throw Error(what + " = '" + value + "' is not one of " + all);
            }
            break;
    }
    values_[key] = v;
    origin_[key] = origin;
}

namespace {

// Walks the parsed tree once: bounded depth (an alias that refers to its own
// node makes yaml-cpp's graph cyclic) and bounded node count (aliases share
// nodes, so a few hundred bytes can stand for billions: "billion laughs"),
// and no key twice in one map (yaml-cpp keeps both; the last would win).
void check_tree(const YAML::Node& n, const std::string& path, const std::string& where, int depth, size_t& nodes) {
    if (depth > limits::kNestingDepth)
        throw Error(path + ": " + (where.empty() ? "the document" : "'" + where + "'") + " is nested deeper than " +
                    std::to_string(limits::kNestingDepth) + " levels (an alias that refers to itself?)");
    if (++nodes > 16 * limits::kYamlKeys)
        throw Error(path + ": more than " + std::to_string(16 * limits::kYamlKeys) +
                    " values (aliases expanding without bound?)");
    if (n.IsMap()) {
        std::vector<std::string> seen;
        for (const auto& kv : n) {
            const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "?";
            if (!kv.first.IsScalar()) throw Error(path + ": a key under '" + where + "' is not a plain name");
            const std::string full = where.empty() ? k : where + "." + k;
            for (const std::string& o : seen)
                if (o == k) throw Error(path + ": duplicate key '" + full + "'");
            seen.push_back(k);
            check_tree(kv.second, path, full, depth + 1, nodes);
        }
    } else if (n.IsSequence()) {
        for (const auto& v : n) check_tree(v, path, where, depth + 1, nodes);
    }
}

void flatten(const YAML::Node& n, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out,
             const std::string& file) {
    if (n.IsMap()) {
        for (const auto& kv : n) flatten(kv.second, prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar(), out, file);
    } else if (n.IsScalar()) {
        out.push_back({prefix, n.Scalar()});
    } else if (n.IsNull()) {
        return;
    } else {
        throw Error(file + ": key '" + prefix + "' must be a single value");
    }
}

}  // namespace

YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
    const std::string text = read_text_file(path, limits::kPlatformFileBytes, what);
    check_nesting(text, path);
    std::vector<YAML::Node> docs;
    try {
        docs = YAML::LoadAll(text);
    } catch (const YAML::Exception& e) {
        throw Error(path + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
    }
    if (docs.size() > 1)
        throw Error(path + ": holds " + std::to_string(docs.size()) + " YAML documents; a " + what + " is one document");
    YAML::Node root = docs.empty() ? YAML::Node() : docs[0];
    size_t nodes = 0;
    check_tree(root, path, "", 0, nodes);
    return root;
}

PlatformConfig PlatformConfig::load(const std::string& path, const std::vector<std::string>& sets) {
    PlatformConfig c = defaults();
    if (!path.empty()) {
        const YAML::Node root = load_yaml_file(path, "platform file");
        if (!root.IsMap() && !root.IsNull()) throw Error(path + ": a platform file is a map of keys (see stereo-vp keys)");
        std::vector<std::pair<std::string, std::string>> kv;
        flatten(root, "", kv, path);
        if (kv.size() > limits::kYamlKeys) throw Error(path + ": more than " + std::to_string(limits::kYamlKeys) + " keys");
        for (const auto& [k, v] : kv) c.set(k, v, path);
        c.source_ = path;
    }
    for (const std::string& s : sets) {
        const auto eq = s.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("--set '" + s + "': expected KEY=VALUE");
        c.set(s.substr(0, eq), s.substr(eq + 1), "--set");
    }
    return c;
}

const std::string& PlatformConfig::text(const std::string& key) const {
    auto it = values_.find(key);
    if (it == values_.end()) throw Error("internal: no key " + key);
    return it->second;
}
double PlatformConfig::real(const std::string& key) const { return parse_number(text(key), key); }
int64_t PlatformConfig::integer(const std::string& key) const { return int64_t(parse_number(text(key), key)); }
SgmConfig sgm_config_of(const PlatformConfig& c) {
    SgmConfig s;
    s.width = int(c.integer("image.width"));
    s.height = int(c.integer("image.height"));
    s.disparities = int(c.integer("sgm.disparities"));
    s.window = int(c.integer("sgm.window"));
    s.p1 = int(c.integer("sgm.p1"));
    s.p2 = int(c.integer("sgm.p2"));
    s.blocks = int(c.integer("sgm.blocks"));
    // the golden model's hardware-matching options (SPEC defaults in the registry)
    for (const char* k : {"sgm.census_compare", "sgm.out_col_shift", "sgm.section_overlap"}) s.set(k, c.text(k));
    return s;
}

bool PlatformConfig::flag(const std::string& key) const { return text(key) == "true"; }

std::vector<std::string> PlatformConfig::defaulted() const {
    std::vector<std::string> out;
    for (const auto& [k, o] : origin_)
        if (o == "default") out.push_back(k);
    return out;
}

}  // namespace svp
