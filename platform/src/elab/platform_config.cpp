#include "elab/platform_config.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>
#include "svp/golden/config.h"
#include "svp/golden/error.h"
#include "svp/golden/input_limits.h"
#include "elab/ip_kind.h"
#include "elab/platform_params.h"
#include <algorithm>
#include <cctype>
#include <cstring>

namespace svp {

namespace {

// Keys renamed when the SoC's structure became data (issue 8).
const std::map<std::string, std::string>& renamed() {
    static const std::map<std::string, std::string> m = {
        {"hp0.data_bits", "ps7.s_axi_hp0.data_bits (and interconnects.smartconnect.data_bits)"},
        {"smartconnect.latency_cycles", "interconnects.smartconnect.latency_cycles"},
    };
    return m;
}

constexpr const char* kFamily = "interconnects.";

// interconnects.<name>.<field>: the name, or "" when `key` is not of that form
std::string family_name(const std::string& key, std::string* field = nullptr) {
    if (key.rfind(kFamily, 0) != 0) return "";
    const std::string rest = key.substr(std::strlen(kFamily));
    const auto dot = rest.find('.');
    if (dot == std::string::npos || dot == 0) return "";
    const std::string name = rest.substr(0, dot);
    if (!std::isalpha(static_cast<unsigned char>(name[0]))) return "";
    for (char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return "";
    if (field) *field = rest.substr(dot + 1);
    return name;
}

const KeySpec* family_spec(const std::string& field) {
    static const std::vector<KeySpec> specs = InterconnectSpec::params().specs();
    for (const KeySpec& k : specs)
        if (k.key == std::string(kFamily) + "<name>." + field) return &k;
    return nullptr;
}

// The interconnect of today's design, declared in the built-in defaults.
constexpr const char* kDefaultInterconnect = "smartconnect";

// <prefix>.<k>.<key>: instance k's override of its kind's own key <prefix>.<key>
// (sgm.3.window); the kind and k, or nullptr when `key` is not of that form.
const IpKind* instance_key(const std::string& key, int* index = nullptr, std::string* kind_key = nullptr) {
    const auto d1 = key.find('.');
    if (d1 == std::string::npos) return nullptr;
    const auto d2 = key.find('.', d1 + 1);
    if (d2 == std::string::npos || d2 == d1 + 1 || d2 - d1 - 1 > 4) return nullptr;
    const std::string digits = key.substr(d1 + 1, d2 - d1 - 1);
    if (digits.find_first_not_of("0123456789") != std::string::npos || (digits.size() > 1 && digits[0] == '0')) return nullptr;
    const std::string prefix = key.substr(0, d1), base = prefix + key.substr(d2);
    for (const IpKind* k : ip_kinds()) {
        if (k->prefix != prefix || base == count_key(*k)) continue;
        for (const KeySpec& ks : k->keys)
            if (ks.key == base) {
                if (index) *index = std::stoi(digits);
                if (kind_key) *kind_key = base;
                return k;
            }
    }
    return nullptr;
}

}  // namespace

const std::vector<KeySpec>& key_registry() {
    static const std::vector<KeySpec> keys = [] {
        std::vector<KeySpec> all;
        auto add = [&](const std::vector<KeySpec>& v) { all.insert(all.end(), v.begin(), v.end()); };
        add(BoardParams::params().specs());
        add(CpuTiming::params().specs());
        add(DdrTiming::params().specs());
        add(Topology::params().specs());
        add(InterconnectSpec::params().specs());  // the family, as interconnects.<name>.*
        add(CameraParams::params().specs());
        add(firmware_params().specs());
        add(SimParams::params().specs());
        // every IP kind's placement keys and its own table (elab/ip_kind.h)
        for (const IpKind* k : ip_kinds()) {
            add(ip_group_keys(*k));
            add(k->keys);
        }
        return all;
    }();
    return keys;
}

const KeySpec* find_key(const std::string& key) {
    std::string field;
    if (!family_name(key, &field).empty()) return family_spec(field);
    for (const KeySpec& k : key_registry())
        if (k.key == key && k.key.find('<') == std::string::npos) return &k;
    // a per-instance override: the kind's key's spec (type, range, meaning)
    std::string base;
    if (instance_key(key, nullptr, &base))
        for (const KeySpec& k : key_registry())
            if (k.key == base) return &k;
    return nullptr;
}

size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);  // one row at a time
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string did_you_mean_key(const std::string& key) {
    if (key.size() > 200) return "";  // (a pasted paragraph is no typo)
    std::string near;
    size_t best = key.size() >= 12 ? 4 : 3;  // closer than this
    for (const KeySpec& k : key_registry()) {
        if (k.key.find('<') != std::string::npos) continue;  // a family: no one spelling to offer
        const size_t d = edit_distance(key, k.key);
        if (d < best) best = d, near = k.key;
    }
    return near.empty() ? "" : " (did you mean '" + near + "'?)";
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
        if (k.key.find('<') != std::string::npos) continue;  // a family: instances are declared
        c.values_[k.key] = k.fallback;
        c.origin_[k.key] = "default";
    }
    // today's design: one SmartConnect into S_AXI_HP0 for every PL master
    for (const KeySpec& k : InterconnectSpec::params().specs()) {
        std::string key = k.key;
        key.replace(key.find("<name>"), 6, kDefaultInterconnect);
        c.values_[key] = key.size() > 7 && key.compare(key.size() - 7, 7, ".drives") == 0 ? "S_AXI_HP0" : k.fallback;
        c.origin_[key] = "default";
    }
    return c;
}

namespace {

// Every base address (and the step between instances) is the start of the
// register slot its device decodes: an unaligned one would be accepted here
// and then decode registers at offsets the firmware does not expect. One rule
// for every such key, each with its device's slot: 64 KiB on M_AXI_GP
// (place_instances' address map), 4 KiB for the PS peripherals (UG585
// appendix B: USB0 at 0xE0002000, the camera's default).
void check_alignment(const std::string& key, const std::string& v, const std::string& origin) {
    static const std::map<std::string, uint64_t> slot = [] {
        std::map<std::string, uint64_t> m{{"camera.base", 0x1000}};
        for (const IpKind* k : ip_kinds())  // every kind's base and stride
            for (const KeySpec& g : ip_group_keys(*k))
                if (g.key == k->prefix + ".base" || g.key == k->prefix + ".stride") m[g.key] = 0x10000;
        return m;
    }();
    const auto it = slot.find(key);
    if (it == slot.end()) return;
    const uint64_t a = uint64_t(param::to_number(v));
    if (a % it->second)
        throw Error(origin + ": " + key + " = " + v + " is not aligned to its " + (it->second == 0x10000 ? "64" : "4") +
                    " KiB register slot (a multiple of " + param::hex(it->second) + ")");
}

}  // namespace

void PlatformConfig::set(const std::string& key, const std::string& value, const std::string& origin) {
    const KeySpec* k = find_key(key);
    if (!k) {
        const auto r = renamed().find(key);
        if (r != renamed().end()) throw Error(origin + ": key '" + key + "' is now " + r->second);
        throw Error(origin + ": unknown key '" + key + "'" + did_you_mean_key(key));
    }
    KeySpec spec = *k;
    spec.key = key;
    const std::string v = check_value(spec, value, origin);
    check_alignment(key, v, origin);
    // Text values end up in reports, titles and the terminal: a newline or an
    // ESC in a board name would print as a second line or a colour change.
    if (spec.kind == KeySpec::Text)
        for (unsigned char c : v)
            if (c < 0x20 || c == 0x7f)
                throw Error(origin + ": " + key + " = '" + v + "' holds a control character (names are printable text)");
    std::string field;
    const std::string name = family_name(key, &field);
    if (!name.empty()) {  // a new interconnect starts from the family's defaults
        for (const KeySpec& f : InterconnectSpec::params().specs()) {
            std::string fk = f.key;
            fk.replace(fk.find("<name>"), 6, name);
            if (!values_.count(fk)) {
                values_[fk] = f.fallback;
                origin_[fk] = "default";
            }
        }
    }
    values_[key] = v;
    origin_[key] = origin;
}

namespace {
std::atomic<uint64_t> g_platforms{0};
}  // namespace

uint64_t PlatformConfig::platforms_made() { return g_platforms.load(); }

Platform PlatformConfig::platform() const {
    g_platforms.fetch_add(1);
    Platform p;
    auto value_of = [this](const std::string& k) -> const std::string& { return text(k); };
    BoardParams::params().apply(p.board, value_of);
    sgm_params().apply(p.sgm, value_of);
    CpuTiming::params().apply(p.cpu, value_of);
    DdrTiming::params().apply(p.ddr, value_of);
    Topology::params().apply(p.topo, value_of);
    CameraParams::params().apply(p.camera, value_of);
    firmware_params().apply(p.firmware, value_of);
    SimParams::params().apply(p.sim, value_of);
    for (const IpKind* k : ip_kinds()) {
        KindGroup kg;
        kg.kind = k;
        auto has = [this](const std::string& key) { return values_.count(key) > 0; };
        const std::string ck = count_key(*k), pre = k->prefix + ".";
        kg.group.count = ck.empty() ? 1 : int(integer(ck));
        kg.group.base = uint64_t(integer(pre + "base"));
        if (has(pre + "stride")) kg.group.stride = uint64_t(integer(pre + "stride"));
        kg.group.master = text(pre + "master");
        if (has(pre + "spread")) kg.group.spread = text(pre + "spread");
        kg.group.irq = has(pre + "irq") ? text(pre + "irq") : "none";
        for (const KeySpec& ks : k->keys) kg.values[ks.key] = text(ks.key);
        // per-instance overrides (sgm.3.window=5); an instance the design lacks is refused when it is placed
        for (auto it = values_.lower_bound(pre); it != values_.end() && it->first.compare(0, pre.size(), pre) == 0; ++it) {
            int index = 0;
            std::string base;
            if (instance_key(it->first, &index, &base) == k) kg.instance_values[index][base] = it->second;
        }
        p.topo.kinds.push_back(std::move(kg));
    }
    p.firmware.rectify = p.camera.raw;
    // the declared interconnects, by name
    std::vector<std::string> names;
    for (const auto& [k, v] : values_) {
        const std::string n = family_name(k);
        if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    }
    for (const std::string& n : names) {
        InterconnectSpec ic;
        ic.name = n;
        InterconnectSpec::params().apply(ic, [&](const std::string& k) -> const std::string& {
            std::string fk = k;
            fk.replace(fk.find("<name>"), 6, n);
            return text(fk);
        });
        p.topo.interconnects.push_back(ic);
    }
    return p;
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
    // Documents are counted with yaml-cpp's event parser, at most two: on some
    // malformed text (",a({b: c}" from `make fuzz`) its parser reports new
    // documents forever without consuming input, and YAML::LoadAll then filled
    // memory until std::bad_alloc (fuzz/regressions/platform_yaml/
    // loadall-endless-documents.yml).
    YAML::Node root;
    try {
        struct Count : YAML::EventHandler {
            int docs = 0;
            void OnDocumentStart(const YAML::Mark&) override { ++docs; }
            void OnDocumentEnd() override {}
            void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
            void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
            void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
            void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
            void OnSequenceEnd() override {}
            void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
            void OnMapEnd() override {}
        } count;
        std::istringstream in(text);
        YAML::Parser parser(in);
        while (count.docs < 2 && parser.HandleNextDocument(count)) {
        }
        if (count.docs > 1) throw Error(path + ": holds more than one YAML document (or text yaml-cpp reads as several); a " + what + " is one document");
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw Error(path + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
    }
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
int64_t PlatformConfig::integer(const std::string& key) const {
    const double v = parse_number(text(key), key);
    // a double outside int64_t converts with undefined behaviour: refused, never wrapped
    // (-2^63 is an int64_t, 2^63 is not); a fraction is refused, not truncated
    if (!(v >= -0x1p63 && v < 0x1p63)) throw Error(key + ": '" + text(key) + "' is out of range for an integer");
    if (v != std::floor(v)) throw Error(key + ": '" + text(key) + "' is not a whole number");
    return int64_t(v);
}
SgmConfig sgm_config_of(const PlatformConfig& c) { return c.platform().sgm; }

bool PlatformConfig::flag(const std::string& key) const { return text(key) == "true"; }

std::vector<std::string> PlatformConfig::defaulted() const {
    std::vector<std::string> out;
    for (const auto& [k, o] : origin_)
        if (o == "default") out.push_back(k);
    return out;
}

}  // namespace svp
