#include "elab/hwh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include "elab/ip_kind.h"
#include "svp/golden/error.h"
#include "svp/golden/input_limits.h"
#include "svp/golden/params.h"  // param::hex

namespace fs = std::filesystem;

namespace svp {

namespace {

using Doc = std::unique_ptr<xmlDoc, void (*)(xmlDocPtr)>;

std::string lower(std::string s) {
    for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

bool is(const xmlNode* n, const char* name) {
    return n && n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

std::string attr(const xmlNode* n, const char* name) {
    xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
    if (!v) return "";
    std::string s(reinterpret_cast<const char*>(v));
    xmlFree(v);
    return s;
}

std::vector<const xmlNode*> children(const xmlNode* n, const char* name) {
    std::vector<const xmlNode*> out;
    if (!n) return out;
    for (const xmlNode* c = n->children; c; c = c->next)
        if (is(c, name)) out.push_back(c);
    return out;
}

const xmlNode* child(const xmlNode* n, const char* name) {
    auto v = children(n, name);
    return v.empty() ? nullptr : v.front();
}

// <X><ITEM/>...</X> under n, e.g. grand(module, "PORTS", "PORT")
std::vector<const xmlNode*> grand(const xmlNode* n, const char* group, const char* item) {
    std::vector<const xmlNode*> out;
    for (const xmlNode* g : children(n, group))
        for (const xmlNode* i : children(g, item)) out.push_back(i);
    return out;
}

std::string one_line(std::string s) {
    for (char& ch : s)
        if (ch == '\n' || ch == '\r') ch = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}


// A number in the file ("650.000000", "0x43C00000", "100000000"): the file's
// own value, so a bad one names the file, the element and the attribute.
double number(const std::string& path, const std::string& what, const std::string& text) {
    try {
        return parse_number(text, what);
    } catch (const Error&) {
        throw Error(path + ": " + what + " = '" + text + "' is not a number");
    }
}

// A whole number in [lo, hi] from the file (addresses, data widths). A
// double outside an integer type's range converts with undefined behaviour
// (CI of stop 17: the fuzzer reached uint64_t(BASEVALUE) with such a value), so
// the range is checked before any conversion.
uint64_t whole(const std::string& path, const std::string& what, const std::string& text, uint64_t lo, uint64_t hi) {
    const double v = number(path, what, text);
    if (!(v >= double(lo) && v <= double(hi)) || v != std::floor(v))
        throw Error(path + ": " + what + " = '" + text + "' is not a whole number in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    return uint64_t(v);
}

// Zynq-7000 addresses are 32 bits; an AXI data bus is at most 1024 bits wide.
constexpr uint64_t kMaxAddress = 0xFFFFFFFFull;
constexpr uint64_t kMaxDataBits = 1024;

Doc parse(const std::string& path) {
    const std::string text = read_text_file(path, limits::kHwhFileBytes, "platform file");
    // A Vivado handoff has no DTD. One with entities could expand a few kB
    // into gigabytes (issue 11: one 100 kB entity referenced 20,000 times ran
    // > 150 s at 1 GB), so any DOCTYPE is refused before libxml2 sees it.
    if (text.find("<!DOCTYPE") != std::string::npos || text.find("<!ENTITY") != std::string::npos)
        throw Error(path + ": has a DOCTYPE/ENTITY declaration; a Vivado hardware handoff has none");
    static const bool init = (xmlInitParser(), true);
    (void)init;
    xmlResetLastError();
    // no network, no entity substitution, no DTD loading; libxml2's default
    // depth limit (256) holds because XML_PARSE_HUGE is not given
    xmlDocPtr d = xmlReadMemory(text.data(), int(text.size()), path.c_str(), nullptr,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (!d) {
        const xmlError* e = xmlGetLastError();
        std::string why = e && e->message ? one_line(e->message) : "parse error";
        const int line = e ? e->line : 0;
        throw Error(path + ": not a valid hardware handoff (XML error" + (line > 0 ? " at line " + std::to_string(line) : "") +
                    ": " + why + ")");
    }
    return Doc(d, xmlFreeDoc);
}

// A clock frequency from the file: present means it must be a positive number
// (issue 11: CLKFREQUENCY 0 or -1 was ignored and the default clock used).
double frequency(const std::string& path, const std::string& what, const std::string& text, double scale) {
    const double v = number(path, what, text);
    if (!(v > 0)) throw Error(path + ": " + what + " = '" + text + "' is not a positive frequency");
    return v / scale;
}

// The VLNV's name field ("xilinx.com:hls:remap_hls:1.0" -> "remap_hls").
std::string vlnv_name(const std::string& vlnv) {
    std::vector<std::string> f;
    size_t s = 0;
    for (size_t i = 0; i <= vlnv.size(); ++i)
        if (i == vlnv.size() || vlnv[i] == ':') {
            f.push_back(vlnv.substr(s, i - s));
            s = i + 1;
        }
    return f.size() == 4 ? f[2] : "";
}

bool of_type(const xmlNode* m, const std::string& type) {
    return attr(m, "MODTYPE") == type || vlnv_name(attr(m, "VLNV")) == type;
}

// vendor:library:name of a VLNV (the version apart: an IP repackaged as 1.1 is the same kind)
std::string vln(const std::string& vlnv) {
    const auto last = vlnv.rfind(':');
    return last == std::string::npos ? vlnv : vlnv.substr(0, last);
}

// A cell of a registered kind: its VLNV's vendor:library:name is the kind's
// (a cell without a VLNV: its MODTYPE is the kind's IP name).
bool of_kind(const xmlNode* m, const IpKind& k) {
    const std::string v = attr(m, "VLNV");
    return v.empty() ? attr(m, "MODTYPE") == k.ip_name : vln(v) == vln(k.vlnv);
}

bool irq_connected(const xmlNode* module) {
    for (const xmlNode* p : grand(module, "PORTS", "PORT"))
        if (lower(attr(p, "SIGIS")) == "interrupt" && attr(p, "DIR") == "O")
            return !grand(p, "CONNECTIONS", "CONNECTION").empty();
    return false;
}

// ap_clk frequency in MHz (0 when the file does not say)
double ap_clk_mhz(const std::string& path, const xmlNode* module) {
    for (const xmlNode* p : grand(module, "PORTS", "PORT"))
        if (attr(p, "NAME") == "ap_clk" && !attr(p, "CLKFREQUENCY").empty())
            return frequency(path, attr(module, "INSTANCE") + " ap_clk CLKFREQUENCY", attr(p, "CLKFREQUENCY"), 1e6);
    return 0;
}

// Instances of kind `k`, with their M_AXI_GP0 ranges, sorted by address.
std::vector<HwhIp> find_ips(const std::string& path, const std::vector<const xmlNode*>& modules, const xmlNode* ps7,
                            const IpKind& k) {
    std::vector<HwhIp> out;
    const auto ranges = grand(ps7, "MEMORYMAP", "MEMRANGE");
    for (const xmlNode* m : modules) {
        if (!of_kind(m, k) || attr(m, "IS_ENABLE") == "0") continue;
        HwhIp ip;
        ip.instance = attr(m, "INSTANCE");
        ip.modtype = attr(m, "MODTYPE");
        ip.vlnv = attr(m, "VLNV");
        ip.irq_connected = irq_connected(m);
        bool mapped = false;
        for (const xmlNode* r : ranges) {
            if (attr(r, "INSTANCE") != ip.instance || attr(r, "MASTERBUSINTERFACE") != "M_AXI_GP0") continue;
            const uint64_t b = whole(path, ip.instance + " BASEVALUE", attr(r, "BASEVALUE"), 0, kMaxAddress);
            const uint64_t h = whole(path, ip.instance + " HIGHVALUE", attr(r, "HIGHVALUE"), 0, kMaxAddress);
            if (h < b)
                throw Error(path + ": " + ip.instance + " HIGHVALUE " + param::hex(h, 8) + " is below its BASEVALUE " + param::hex(b, 8));
            if (!mapped || b < ip.base) {
                ip.base = b;
                ip.high = h;
            }
            mapped = true;
        }
        if (!mapped) throw Error(path + ": " + ip.instance + " has no address on the PS7's M_AXI_GP0 (the model maps every accelerator there)");
        out.push_back(ip);
    }
    std::sort(out.begin(), out.end(), [](const HwhIp& a, const HwhIp& b) { return a.base < b.base; });
    return out;
}

// base and stride of evenly spaced instances; refuses anything else
void address_keys(const std::string& path, const std::vector<HwhIp>& ips, const std::string& prefix, const std::string& type,
                  std::vector<std::pair<std::string, std::string>>& keys) {
    if (ips.size() < 2) return;  // one instance: the stride is not in the file
    const uint64_t stride = ips[1].base - ips[0].base;
    bool even = stride > 0;
    for (size_t k = 1; k < ips.size(); ++k) even &= ips[k].base - ips[k - 1].base == stride;
    if (!even) {
        std::string all;
        for (const HwhIp& ip : ips) all += (all.empty() ? "" : ", ") + ip.instance + " " + param::hex(ip.base, 8);
        throw Error(path + ": " + type + " instances are not evenly spaced on M_AXI_GP0 (" + all +
                    "); the model places instance k at base + k*stride");
    }
    keys.push_back({prefix + ".stride", param::hex(stride, 8)});
}

}  // namespace

bool is_hwh_path(const std::string& path) { return lower(fs::path(path).extension().string()) == ".hwh"; }

namespace {

// The PS7 cell's parameters (PCW_*, C_*), by name.
struct Ps7Params {
    std::string path;
    std::map<std::string, std::string> p;

    Ps7Params(const std::string& file, const xmlNode* ps7) : path(file) {
        for (const xmlNode* n : grand(ps7, "PARAMETERS", "PARAMETER")) p[attr(n, "NAME")] = attr(n, "VALUE");
    }
    std::string param(const char* name) const {
        auto it = p.find(name);
        return it == p.end() ? "" : it->second;
    }
    // A parameter the file names but leaves empty (VALUE="") is not an absent
    // one: taking the default for it would model a board the file does not
    // describe (an empty DDR width became 32 bits), so it is refused.
    std::string given(const char* name) const {
        const std::string v = param(name);
        if (p.count(name) && v.find_first_not_of(" \t") == std::string::npos)
            throw Error(path + ": " + name + " = '" + v + "' is empty (the PS7's parameter has no value)");
        return v;
    }
    // The first of `names` the file gives (which one in `which`), "" when none.
    std::string first(std::initializer_list<const char*> names, std::string& which) const {
        for (const char* n : names)
            if (!param(n).empty()) {
                which = n;
                return param(n);
            }
        return "";
    }
};

using Found = std::vector<std::pair<const IpKind*, std::vector<HwhIp>>>;

// Board, device and part from <SYSTEMINFO>; a design that is not a Zynq-7000's is refused.
void read_system_info(const std::string& path, const xmlNode* root, HwhDesign& d) {
    const xmlNode* si = child(root, "SYSTEMINFO");
    if (!si) return;
    const std::string arch = attr(si, "ARCH");
    if (!arch.empty() && arch != "zynq")
        throw Error(path + ": ARCH is '" + arch + "', not a Zynq-7000 design (stereo-vp models the Zynq-7000 PS7)");
    d.board = attr(si, "BOARD");
    std::string dev = lower(attr(si, "DEVICE"));
    if (!dev.empty()) {
        if (dev.rfind("xc", 0) != 0) dev = "xc" + dev;
        d.device = dev;
        d.part = dev + lower(attr(si, "PACKAGE")) + attr(si, "SPEEDGRADE");
        d.keys.push_back({"platform.device", dev});
    }
}

// The CPU clock, the DDR's width and rate, S_AXI_HP0's width.
void read_ps7_keys(const Ps7Params& ps, std::vector<std::pair<std::string, std::string>>& keys) {
    const std::string& path = ps.path;
    // CPU: the frequency Vivado achieved, else the one requested
    std::string which;
    std::string v = ps.first({"PCW_ACT_APU_PERIPHERAL_FREQMHZ", "PCW_APU_PERIPHERAL_FREQMHZ"}, which);
    if (!v.empty()) keys.push_back({"ps.cpu_mhz", num(frequency(path, which, v, 1))});
    // DDR: "16 Bit" -> 16; DDR is double data rate, MT/s = 2 x the clock
    v = ps.given("PCW_UIPARAM_DDR_BUS_WIDTH");
    if (!v.empty()) {
        const std::string bits = v.substr(0, v.find(' '));
        keys.push_back({"ddr.bus_bits", num(number(path, "PCW_UIPARAM_DDR_BUS_WIDTH", bits))});
    }
    v = ps.given("PCW_UIPARAM_DDR_FREQ_MHZ");
    if (!v.empty()) keys.push_back({"ddr.mt_s", num(2 * frequency(path, "PCW_UIPARAM_DDR_FREQ_MHZ", v, 1))});
    if (ps.param("PCW_USE_S_AXI_HP0") == "1" && !ps.param("C_S_AXI_HP0_DATA_WIDTH").empty())
        keys.push_back({"ps7.s_axi_hp0.data_bits", num(number(path, "C_S_AXI_HP0_DATA_WIDTH", ps.param("C_S_AXI_HP0_DATA_WIDTH")))});
}

// Master connections: IP m_axi net -> an interconnect's slave interface; that
// interconnect's master interface net -> the PS7's S_AXI_* port (d.master_path).
void read_master_paths(const std::string& path, const std::vector<const xmlNode*>& modules, const xmlNode* ps7, const Found& found,
                       HwhDesign& d) {
    struct End {
        const xmlNode* module;
        std::string iface, type;
        int width;
    };
    std::map<std::string, std::vector<End>> nets;
    for (const xmlNode* m : modules)
        for (const xmlNode* bi : grand(m, "BUSINTERFACES", "BUSINTERFACE")) {
            if (attr(bi, "VLNV").find(":aximm:") == std::string::npos) continue;
            const std::string w = attr(bi, "DATAWIDTH");
            nets[attr(bi, "BUSNAME")].push_back({m, attr(bi, "NAME"), attr(bi, "TYPE"), w.empty() ? 0 : int(whole(path, "DATAWIDTH", w, 1, kMaxDataBits))});
        }
    auto other_end = [&](const std::string& net, const xmlNode* self, const char* type) -> const End* {
        for (const End& e : nets[net])
            if (e.module != self && e.type == type) return &e;
        return nullptr;
    };
    for (const auto& [kind, list] : found)
        for (const HwhIp& ip : list) {
            const xmlNode* mod = nullptr;
            for (const xmlNode* m : modules)
                if (attr(m, "INSTANCE") == ip.instance) mod = m;
            std::string net;
            for (const xmlNode* bi : grand(mod, "BUSINTERFACES", "BUSINTERFACE"))
                if (attr(bi, "TYPE") == "MASTER" && attr(bi, "VLNV").find(":aximm:") != std::string::npos) net = attr(bi, "BUSNAME");
            if (net.empty()) continue;  // no master in the file: the model's default applies
            const End* ic = other_end(net, mod, "SLAVE");
            if (!ic) throw Error(path + ": " + ip.instance + "'s m_axi (net " + net + ") is not connected");
            HwhDesign::Path pth;
            if (ic->module == ps7) {  // straight into a PS7 port: an interconnect of its own in the model
                pth.interconnect = ip.instance + "_direct";
                pth.ps7_port = ic->iface;
                pth.data_bits = ic->width ? ic->width : 64;
            } else {
                pth.interconnect = attr(ic->module, "INSTANCE");
                for (const xmlNode* bi : grand(ic->module, "BUSINTERFACES", "BUSINTERFACE")) {
                    if (attr(bi, "TYPE") != "MASTER" || attr(bi, "VLNV").find(":aximm:") == std::string::npos) continue;
                    const End* ps = other_end(attr(bi, "BUSNAME"), ic->module, "SLAVE");
                    if (ps && ps->module == ps7) {
                        pth.ps7_port = ps->iface;
                        const std::string w = attr(bi, "DATAWIDTH");
                        pth.data_bits = w.empty() ? 64 : int(whole(path, "DATAWIDTH", w, 1, kMaxDataBits));
                    }
                }
                if (pth.ps7_port.empty())
                    throw Error(path + ": " + ip.instance + " reaches " + pth.interconnect +
                                ", which has no path to a PS7 slave port (S_AXI_HP0..3, S_AXI_ACP)");
            }
            d.master_path[ip.instance] = pth;
        }
}

// The interconnects as the file has them, and each group's master key (instances by address).
void interconnect_keys(const Found& found, HwhDesign& d) {
    auto& keys = d.keys;
    std::map<std::string, HwhDesign::Path> ics;
    for (const auto& [ip, pth] : d.master_path) ics[pth.interconnect] = pth;
    if (!ics.empty()) {
        bool default_kept = false;
        for (const auto& [name, pth] : ics) {
            keys.push_back({"interconnects." + name + ".drives", pth.ps7_port});
            keys.push_back({"interconnects." + name + ".data_bits", std::to_string(pth.data_bits)});
            default_kept |= name == "smartconnect";
        }
        if (!default_kept) keys.push_back({"interconnects.smartconnect.drives", "none"});
        auto group_master = [&](const std::vector<HwhIp>& ips, const char* key) {
            std::vector<std::string> m;
            for (const HwhIp& ip : ips)
                if (d.master_path.count(ip.instance)) m.push_back(d.master_path[ip.instance].interconnect);
            if (m.size() != ips.size() || m.empty()) return;
            bool same = true;
            for (const auto& x : m) same &= x == m[0];
            std::string v = m[0];
            if (!same)
                for (size_t i = 1; i < m.size(); ++i) v += "+" + m[i];  // one per instance, in address order
            keys.push_back({key, v});
        };
        for (const auto& [kind, list] : found) group_master(list, (kind->prefix + ".master").c_str());
        // a one-per-design kind the file lacks (the VGA scanout: the model adds one) goes on the SGM blocks' first interconnect
        for (const IpKind* k : ip_kinds())
            if (k->single && d.ips[k->prefix].empty() && d.master_path.count(d.sgms[0].instance))
                keys.push_back({k->prefix + ".master", d.master_path[d.sgms[0].instance].interconnect});
    }
}

// The PL clock: the accelerators' ap_clk (one clock in the model), else FCLK_CLK0, else the
// PS7's FPGA0 parameter; 0 when the file has none.
double pl_clock_mhz(const std::string& path, const std::vector<const xmlNode*>& modules, const xmlNode* ps7, const Found& found,
                    const Ps7Params& ps) {
    double pl = 0;
    std::string pl_from;
    for (const auto& [kind, list] : found)
        for (const HwhIp& ip : list)
            for (const xmlNode* m : modules)
                if (attr(m, "INSTANCE") == ip.instance) {
                    const double f = ap_clk_mhz(path, m);
                    if (f <= 0) continue;
                    if (pl > 0 && std::abs(f - pl) > 1e-6)
                        throw Error(path + ": " + pl_from + " runs at " + num(pl) + " MHz but " + ip.instance + " at " + num(f) +
                                    " MHz; the model has one PL clock");
                    pl = f;
                    pl_from = ip.instance;
                }
    if (pl <= 0)
        for (const xmlNode* port : grand(ps7, "PORTS", "PORT"))
            if (attr(port, "NAME") == "FCLK_CLK0" && !attr(port, "CLKFREQUENCY").empty())
                pl = frequency(path, "FCLK_CLK0 CLKFREQUENCY", attr(port, "CLKFREQUENCY"), 1e6);
    if (pl <= 0) {
        std::string which;
        const std::string v = ps.first({"PCW_ACT_FPGA0_PERIPHERAL_FREQMHZ", "PCW_FPGA0_PERIPHERAL_FREQMHZ"}, which);
        if (!v.empty()) pl = frequency(path, which, v, 1);
    }
    return pl;

}

// Each kind's count and address slots.
void kind_keys(const std::string& path, HwhDesign& d) {
    auto& keys = d.keys;
    for (const IpKind* k : ip_kinds()) {
        const std::vector<HwhIp>& list = d.ips[k->prefix];
        // (a kind the file lacks keeps its defaults, but a rectifier: none, nothing rectifies raw frames)
        if (!k->single && (!list.empty() || k->role == "rectifier")) keys.push_back({count_key(*k), std::to_string(list.size())});
        if (!list.empty()) {
            keys.push_back({k->prefix + ".base", param::hex(list[0].base, 8)});
            bool has_stride = false;
            for (const KeySpec& g : ip_group_keys(*k)) has_stride |= g.key == k->prefix + ".stride";
            if (has_stride) address_keys(path, list, k->prefix, k->ip_name, keys);
            else if (list.size() > 1)
                throw Error(path + ": " + std::to_string(list.size()) + " " + k->ip_name + " instances; the model places " +
                            std::to_string(k->max_per_pipeline) + " per pipeline");
        }
        if (k->role == "rectifier" && list.empty()) keys.push_back({"camera.mode", "rectified"});  // nothing to rectify raw frames
    }

}

}  // namespace

HwhDesign read_hwh(const std::string& path) {
    Doc doc = parse(path);
    const xmlNode* root = xmlDocGetRootElement(doc.get());
    if (!is(root, "EDKSYSTEM"))
        throw Error(path + ": not a Vivado hardware handoff (root element <" +
                    (root ? std::string(reinterpret_cast<const char*>(root->name)) : std::string("none")) + ">, expected <EDKSYSTEM>)");
    HwhDesign d;
    d.path = path;
    auto& keys = d.keys;

    const std::string stem = fs::path(path).stem().string();
    if (!stem.empty()) keys.push_back({"platform.name", stem});
    read_system_info(path, root, d);

    const std::vector<const xmlNode*> modules = grand(root, "MODULES", "MODULE");
    const xmlNode* ps7 = nullptr;
    for (const xmlNode* m : modules)
        if (of_type(m, "processing_system7")) {
            ps7 = m;
            break;
        }
    if (!ps7) throw Error(path + ": no processing_system7 instance (stereo-vp models a Zynq-7000 PS7 design)");
    d.ps7_instance = attr(ps7, "INSTANCE");
    const Ps7Params ps(path, ps7);
    read_ps7_keys(ps, keys);

    // the cells of every registered kind, by the kind's VLNV
    Found found;
    for (const IpKind* k : ip_kinds()) {
        std::vector<HwhIp> v = find_ips(path, modules, ps7, *k);
        if (!v.empty()) found.push_back({k, v});
        if (k->role == "rectifier") d.remaps = v;
        if (k->role == "matcher") d.sgms = v;
        d.ips[k->prefix] = std::move(v);
    }
    const IpKind* matcher = find_ip_kind_by_role("matcher");
    if (d.sgms.empty()) throw Error(path + ": no " + matcher->ip_name + " instance (the model needs at least one SGM block)");

    read_master_paths(path, modules, ps7, found, d);
    interconnect_keys(found, d);
    const double pl = pl_clock_mhz(path, modules, ps7, found, ps);
    if (pl > 0) keys.push_back({"pl.clock_mhz", num(pl)});
    kind_keys(path, d);

    // Interrupts: the firmware waits for ap_done by interrupt only when every
    // accelerator's interrupt is wired and the PS7 takes fabric interrupts.
    bool all = ps.param("PCW_USE_FABRIC_INTERRUPT") == "1";
    for (const auto& [kind, list] : found)
        if (kind->irq)
            for (const HwhIp& ip : list) all &= ip.irq_connected;
    keys.push_back({"firmware.wait", all ? "irq" : "poll"});
    return d;
}

PlatformConfig load_hwh(const std::string& path, const std::vector<std::string>& sets) {
    const HwhDesign d = read_hwh(path);
    PlatformConfig c = PlatformConfig::defaults();
    for (const auto& [k, v] : d.keys) c.set(k, v, path);
    for (const std::string& s : sets) {
        const auto eq = s.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("--set '" + s + "': expected KEY=VALUE");
        c.set(s.substr(0, eq), s.substr(eq + 1), "--set");
    }
    return c;
}

}  // namespace svp
