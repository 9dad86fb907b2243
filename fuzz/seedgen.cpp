// svp-fuzz-seeds OUT [SHARED]: the seed corpora of the fuzz targets, made
// from the project's own files and outputs (never copied from shared/):
//   OUT/<target>/ok-*   files the project wrote or ships, which the loader must
//                       accept (the replay of the seeds checks it)
//   OUT/<target>/*      other starting points (a neighbouring format...)
//   OUT/<target>.dict   libFuzzer dictionary (keys, element names, syntax)
// SHARED (optional, the shared/ folder): when present, a few seeds are
// derived from the board's files at this time (a crop of a .bin map).
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include "elab/platform_config.h"
#include "apps/regress.h"
#include "apps/run.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"
#include "svp/golden/remap.h"
#include "svp/golden/scene.h"
#include "apps/sweep/sweep.h"
#include "tiny.h"
#include "util/install_paths.h"

namespace fs = std::filesystem;

namespace {

fs::path g_out;
std::map<std::string, int> g_count;

std::string read(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

void put(const std::string& target, const std::string& name, const std::string& bytes) {
    const fs::path d = g_out / target;
    fs::create_directories(d);
    std::ofstream(d / name, std::ios::binary) << bytes;
    ++g_count[target];
}

void copy_in(const std::string& target, const std::string& name, const fs::path& from) { put(target, name, read(from)); }

void dict(const std::string& target, const std::set<std::string>& tokens) {
    std::ofstream f(g_out / (target + ".dict"));
    for (const std::string& t : tokens) {
        std::string q;
        for (unsigned char c : t) {
            if (c == '"' || c == '\\') q += '\\', q += char(c);
            else if (c < 32 || c > 126) {
                char b[8];
                std::snprintf(b, sizeof b, "\\x%02X", c);
                q += b;
            } else q += char(c);
        }
        f << "\"" << q << "\"\n";
    }
}

fs::path project() { return svp::source_dir(); }

// ------------------------------------------------------------- platform YAML, --set

// Every key of the registry at its default, nested as in platform/zedboard.yml.
std::string all_keys_yaml(const svp::PlatformConfig& c) {
    std::string s, section;
    for (const auto& [k, v] : c.values()) {
        const auto dot = k.find('.');
        const std::string sec = k.substr(0, dot), leaf = k.substr(dot + 1);
        if (sec != section) s += sec + ":\n", section = sec;
        s += "  " + leaf + ": " + v + "\n";
    }
    return s;
}

void platform_and_set_seeds() {
    for (const char* f : {"zedboard.yml", "zc706.yml"}) copy_in("platform_yaml", std::string("ok-") + f, project() / "platform" / f);
    const svp::PlatformConfig zed = svp::PlatformConfig::load((project() / "platform/zedboard.yml").string(), {});
    put("platform_yaml", "ok-all-keys.yml", all_keys_yaml(zed));
    put("platform_yaml", "ok-flow-style.yml", "sgm: {blocks: 1, disparities: 64, window: 5}\nfirmware: {wait: poll, frames: 2}\n");
    // other YAML of the project (devices, resource model: a different schema, refused)
    for (const auto& e : fs::directory_iterator(project() / "platform/devices"))
        if (e.path().extension() == ".yml") copy_in("platform_yaml", "devices-" + e.path().filename().string(), e.path());

    // --set: each key at its default, all keys at once, and the traces' scenarios' sets
    std::string all;
    for (const svp::KeySpec& k : svp::key_registry()) {
        // a pattern key (interconnects.<name>.*) on the Zedboard's own interconnect
        std::string key = k.key, value = k.fallback;
        if (const size_t at = key.find("<name>"); at != std::string::npos) {
            key.replace(at, 6, "smartconnect");
            if (key == "interconnects.smartconnect.drives") value = "S_AXI_HP0";
        }
        put("set", "ok-" + key, key + "=" + value + "\n");
        all += key + "=" + value + "\n";
    }
    put("set", "ok-all", all);
    put("set", "ok-tiny", [] {
        std::string s;
        for (const std::string& t : svp::fuzz::tiny_sets()) s += t + "\n";
        return s;
    }());
    put("set", "ok-zc706-like", "platform.device=xc7z045\nsgm.blocks=21\nfirmware.wait=poll\nps.cpu_mhz=800\n");
    put("set", "ok-hex", "remap.base=0x43C00000\nsgm.base=0x43C20000\nvga.base=0x43C70000\n");

    std::set<std::string> toks = {"=", "0x", "true", "false", "1e3", "-1", "nan", "inf", ":", "{", "}", "[", "]", "&a", "*a",
                                  "<<: ", "- ", "---", "...", "!!str", "%YAML 1.2", "\"", "'", "#", "\n  "};
    for (const svp::KeySpec& k : svp::key_registry()) {
        toks.insert(k.key);
        toks.insert(k.key.substr(0, k.key.find('.')));
        toks.insert(k.key.substr(k.key.find('.') + 1));
        for (const std::string& c : k.choices) toks.insert(c);
    }
    dict("platform_yaml", toks);
    dict("set", toks);
}

// ------------------------------------------------------------- .hwh

// A Vivado-style hardware handoff of a platform: the PS7 (clocks, DDR, HP0,
// fabric interrupts), remap_hls and SGM_GreyCost instances at their
// M_AXI_GP0 addresses, interrupts wired to an xlconcat (or not).
std::string hwh_of(const svp::PlatformConfig& c, const std::string& board, bool irqs) {
    auto hex = [](int64_t v) {
        char b[32];
        std::snprintf(b, sizeof b, "0x%08llX", static_cast<unsigned long long>(v));
        return std::string(b);
    };
    const std::string dev = c.text("platform.device");  // xc7z020
    const std::string pl_hz = std::to_string(int64_t(c.real("pl.clock_mhz") * 1e6));
    std::ostringstream s;
    s << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\" ?>\n"
      << "<EDKSYSTEM EDWVERSION=\"1.2\" TIMESTAMP=\"Thu Jan  1 00:00:00 2015\" VIVADOVERSION=\"2015.4\">\n"
      << "  <SYSTEMINFO ARCH=\"zynq\" BOARD=\"" << board << "\" DEVICE=\"" << dev.substr(2) << "\" NAME=\"design_1\" PACKAGE=\"clg484\" SPEEDGRADE=\"-1\"/>\n"
      << "  <MODULES>\n";
    struct Ip {
        std::string inst, type;
        int64_t base;
    };
    std::vector<Ip> ips;
    for (int i = 0; i < c.integer("remap.count"); ++i)
        ips.push_back({"remap_hls_" + std::to_string(i), "remap_hls", c.integer("remap.base") + i * c.integer("remap.stride")});
    for (int k = 0; k < c.integer("sgm.blocks"); ++k)
        ips.push_back({"SGM_GreyCost_" + std::to_string(k), "SGM_GreyCost", c.integer("sgm.base") + k * c.integer("sgm.stride")});
    int irq = 0;
    for (const Ip& ip : ips) {
        s << "    <MODULE FULLNAME=\"/" << ip.inst << "\" INSTANCE=\"" << ip.inst << "\" IPTYPE=\"PERIPHERAL\" IS_ENABLE=\"1\" MODCLASS=\"PERIPHERAL\" MODTYPE=\""
          << ip.type << "\" VLNV=\"xilinx.com:hls:" << ip.type << ":1.0\">\n"
          << "      <PARAMETERS>\n        <PARAMETER NAME=\"C_S_AXI_AXILITES_BASEADDR\" VALUE=\"" << hex(ip.base) << "\"/>\n      </PARAMETERS>\n"
          << "      <PORTS>\n"
          << "        <PORT CLKFREQUENCY=\"" << pl_hz << "\" DIR=\"I\" NAME=\"ap_clk\" SIGIS=\"clk\" SIGNAME=\"processing_system7_0_FCLK_CLK0\"/>\n"
          << "        <PORT DIR=\"O\" NAME=\"interrupt\" SENSITIVITY=\"LEVEL_HIGH\" SIGIS=\"INTERRUPT\" SIGNAME=\"" << ip.inst << "_interrupt\">\n";
        if (irqs)
            s << "          <CONNECTIONS>\n            <CONNECTION INSTANCE=\"xlconcat_0\" PORT=\"In" << irq++ << "\"/>\n          </CONNECTIONS>\n";
        s << "        </PORT>\n      </PORTS>\n    </MODULE>\n";
    }
    const double ddr_mhz = c.real("ddr.mt_s") / 2;
    char ddr[32];
    std::snprintf(ddr, sizeof ddr, "%.6f", ddr_mhz);
    char apu[32];
    std::snprintf(apu, sizeof apu, "%.6f", c.real("ps.cpu_mhz"));
    s << "    <MODULE FULLNAME=\"/processing_system7_0\" INSTANCE=\"processing_system7_0\" IPTYPE=\"PERIPHERAL\" IS_ENABLE=\"1\" MODCLASS=\"PROCESSOR\" MODTYPE=\"processing_system7\" VLNV=\"xilinx.com:ip:processing_system7:5.5\">\n"
      << "      <PARAMETERS>\n"
      << "        <PARAMETER NAME=\"PCW_APU_PERIPHERAL_FREQMHZ\" VALUE=\"" << int(c.real("ps.cpu_mhz")) << "\"/>\n"
      << "        <PARAMETER NAME=\"PCW_ACT_APU_PERIPHERAL_FREQMHZ\" VALUE=\"" << apu << "\"/>\n"
      << "        <PARAMETER NAME=\"PCW_UIPARAM_DDR_BUS_WIDTH\" VALUE=\"" << c.integer("ddr.bus_bits") << " Bit\"/>\n"
      << "        <PARAMETER NAME=\"PCW_UIPARAM_DDR_FREQ_MHZ\" VALUE=\"" << ddr << "\"/>\n"
      << "        <PARAMETER NAME=\"PCW_USE_S_AXI_HP0\" VALUE=\"1\"/>\n"
      << "        <PARAMETER NAME=\"C_S_AXI_HP0_DATA_WIDTH\" VALUE=\"" << c.integer("ps7.s_axi_hp0.data_bits") << "\"/>\n"
      << "        <PARAMETER NAME=\"PCW_USE_FABRIC_INTERRUPT\" VALUE=\"" << (irqs ? 1 : 0) << "\"/>\n"
      << "        <PARAMETER NAME=\"PCW_FPGA0_PERIPHERAL_FREQMHZ\" VALUE=\"" << c.real("pl.clock_mhz") << "\"/>\n"
      << "        <PARAMETER NAME=\"PCW_ACT_FPGA0_PERIPHERAL_FREQMHZ\" VALUE=\"" << c.real("pl.clock_mhz") << ".000000\"/>\n"
      << "      </PARAMETERS>\n"
      << "      <PORTS>\n        <PORT CLKFREQUENCY=\"" << pl_hz << "\" DIR=\"O\" NAME=\"FCLK_CLK0\" SIGIS=\"clk\" SIGNAME=\"processing_system7_0_FCLK_CLK0\"/>\n"
      << "        <PORT DIR=\"I\" LEFT=\"" << std::max(0, irq - 1) << "\" NAME=\"IRQ_F2P\" RIGHT=\"0\" SIGIS=\"INTERRUPT\"/>\n      </PORTS>\n"
      << "      <MEMORYMAP>\n";
    for (const Ip& ip : ips)
        s << "        <MEMRANGE ADDRESSBLOCK=\"Reg\" BASENAME=\"C_BASEADDR\" BASEVALUE=\"" << hex(ip.base) << "\" HIGHNAME=\"C_HIGHADDR\" HIGHVALUE=\""
          << hex(ip.base + 0xFFFF) << "\" INSTANCE=\"" << ip.inst << "\" IS_DATA=\"TRUE\" IS_INSTRUCTION=\"TRUE\" MASTERBUSINTERFACE=\"M_AXI_GP0\" MEMTYPE=\"REGISTER\" SLAVEBUSINTERFACE=\"s_axi_AXILiteS\"/>\n";
    s << "      </MEMORYMAP>\n    </MODULE>\n  </MODULES>\n</EDKSYSTEM>\n";
    return s.str();
}

void hwh_seeds() {
    const svp::PlatformConfig zed = svp::PlatformConfig::load((project() / "platform/zedboard.yml").string(), {});
    put("hwh", "ok-zedboard.hwh", hwh_of(zed, "em.avnet.com:zed:part0:1.3", true));
    put("hwh", "ok-zedboard-poll.hwh", hwh_of(zed, "em.avnet.com:zed:part0:1.3", false));
    const svp::PlatformConfig one = svp::PlatformConfig::load((project() / "platform/zedboard.yml").string(), {"sgm.blocks=1", "remap.count=0", "camera.mode=rectified"});
    put("hwh", "ok-one-block.hwh", hwh_of(one, "em.avnet.com:zed:part0:1.3", true));
    const svp::PlatformConfig zc = svp::PlatformConfig::load((project() / "platform/zc706.yml").string(), {"sgm.blocks=14"});
    put("hwh", "ok-zc706.hwh", hwh_of(zc, "xilinx.com:zc706:part0:1.2", true));
    dict("hwh", {"<?xml version=\"1.0\"?>", "<EDKSYSTEM>", "</EDKSYSTEM>", "<SYSTEMINFO", "ARCH=\"zynq\"", "DEVICE=\"7z020\"",
                 "<MODULES>", "<MODULE", "</MODULE>", "INSTANCE=", "MODTYPE=", "VLNV=", "IS_ENABLE=\"0\"", "<PARAMETERS>",
                 "<PARAMETER", "NAME=", "VALUE=", "<PORTS>", "<PORT", "CLKFREQUENCY=", "SIGIS=\"INTERRUPT\"", "DIR=\"O\"",
                 "<CONNECTIONS>", "<CONNECTION", "<MEMORYMAP>", "<MEMRANGE", "BASEVALUE=", "HIGHVALUE=",
                 "MASTERBUSINTERFACE=\"M_AXI_GP0\"", "processing_system7", "remap_hls", "SGM_GreyCost", "ap_clk", "FCLK_CLK0",
                 "PCW_ACT_APU_PERIPHERAL_FREQMHZ", "PCW_APU_PERIPHERAL_FREQMHZ", "PCW_UIPARAM_DDR_BUS_WIDTH",
                 "PCW_UIPARAM_DDR_FREQ_MHZ", "PCW_USE_S_AXI_HP0", "C_S_AXI_HP0_DATA_WIDTH", "PCW_USE_FABRIC_INTERRUPT",
                 "PCW_FPGA0_PERIPHERAL_FREQMHZ", "PCW_ACT_FPGA0_PERIPHERAL_FREQMHZ", "0x43C00000", "<!DOCTYPE",
                 "<!ENTITY", "&amp;", "<![CDATA[", "-->", "<!--", "xmlns="});
}

// ------------------------------------------------------------- maps, calibration, words, images

void write_fs(const fs::path& p, const std::vector<std::pair<std::string, cv::Mat>>& mats) {
    cv::FileStorage f(p.string(), cv::FileStorage::WRITE);
    for (const auto& [k, m] : mats) f << k << m;
}

void remap_seeds(const fs::path& tmp) {
    svp::SceneOptions so;
    so.width = 80;
    so.height = 64;
    so.max_disparity = 12;
    const svp::Scene scene = svp::make_scene(so);
    const fs::path calib = tmp / "calib.yml";
    svp::make_raw_scene(scene, calib.string());
    copy_in("calibration", "ok-builtin.yml", calib);
    // the same calibration in FileStorage's other formats
    {
        cv::FileStorage in(calib.string(), cv::FileStorage::READ);
        std::vector<std::pair<std::string, cv::Mat>> m;
        for (const char* k : {"M1", "D1", "M2", "D2", "R", "T"}) {
            cv::Mat x;
            in[k] >> x;
            m.push_back({k, x});
        }
        for (const char* ext : {".xml", ".json"}) {
            const fs::path p = tmp / (std::string("calib") + ext);
            {
                cv::FileStorage f(p.string(), cv::FileStorage::WRITE);
                f << "image_width" << so.width << "image_height" << so.height;
                for (const auto& [k, x] : m) f << k << x;
            }
            copy_in("calibration", std::string("ok-builtin") + ext, p);
        }
        // K1/K2 instead of M1/M2
        const fs::path p = tmp / "calib_k.yml";
        {
            cv::FileStorage f(p.string(), cv::FileStorage::WRITE);
            f << "image_width" << so.width << "image_height" << so.height;
            for (const auto& [k, x] : m) f << (k == "M1" ? "K1" : k == "M2" ? "K2" : k) << x;
        }
        copy_in("calibration", "ok-k1k2.yml", p);
    }

    const svp::StereoMaps full = svp::maps_from_calibration(calib.string());
    // the maps' seeds are a 32x16 crop (a seed's size is what every mutation parses again)
    auto crop = [](const svp::FixedMap& m) {
        const cv::Rect r(24, 24, 32, 16);
        return svp::FixedMap{m.map1(r).clone(), m.map2(r).clone()};
    };
    const svp::StereoMaps maps{crop(full.left), crop(full.right)};
    for (const char* ext : {".yml", ".xml", ".json"}) {
        const fs::path p = tmp / (std::string("map") + ext);
        svp::save_map(p.string(), maps.left);
        copy_in("map", std::string("ok-left") + ext, p);
    }
    {  // two integer maps (x, y), as the ELP .yml files
        std::vector<cv::Mat> xy;
        cv::split(maps.right.map1, xy);
        cv::Mat xu, yu;
        xy[0].convertTo(xu, CV_16U);
        xy[1].convertTo(yu, CV_16U);
        write_fs(tmp / "rmap.yml", {{"rmap0", xu}, {"rmap1", yu}});
        copy_in("map", "ok-rmap-integer.yml", tmp / "rmap.yml");
        cv::Mat fx, fy;
        cv::convertMaps(maps.right.map1, maps.right.map2, fx, fy, CV_32FC1);
        write_fs(tmp / "fmap.yml", {{"map1", fx}, {"map2", fy}});
        copy_in("map", "ok-float-pair.yml", tmp / "fmap.yml");
        cv::Mat f2, none;
        cv::convertMaps(maps.right.map1, maps.right.map2, f2, none, CV_32FC2);
        write_fs(tmp / "f2map.yml", {{"map1", f2}});
        copy_in("map", "ok-float2.yml", tmp / "f2map.yml");
        write_fs(tmp / "nofrac.yml", {{"map1", maps.right.map1}});
        copy_in("map", "ok-no-map2.yml", tmp / "nofrac.yml");
    }
    const std::set<std::string> fs_tokens = {"%YAML:1.0", "---", "!!opencv-matrix", "rows:", "cols:", "dt:", "data:", "u", "w",
                                              "s", "f", "d", "2s", "2f", "<?xml version=\"1.0\"?>", "<opencv_storage>",
                                              "</opencv_storage>", "type_id=\"opencv-matrix\"", "<rows>", "<cols>", "<dt>",
                                              "<data>", "{", "}", "[", "]", "\"type_id\": \"opencv-matrix\"", "\"rows\":",
                                              "\"cols\":", "\"dt\":", "\"data\":", "1e300", "nan", ".inf", "-1"};
    std::set<std::string> map_t = fs_tokens, cal_t = fs_tokens;
    for (const char* k : {"map1", "map2", "rmap0", "rmap1"}) map_t.insert(k);
    for (const char* k : {"image_width", "image_height", "M1", "K1", "D1", "M2", "K2", "D2", "R", "T"}) cal_t.insert(k);
    dict("map", map_t);
    dict("calibration", cal_t);

    // the board's DDR words: 1 byte of width, then little-endian words (fuzz/targets/map_words.cpp)
    auto words_seed = [](const svp::FixedMap& m, int w, int h) {
        const std::vector<uint32_t> all = svp::map_to_ddr(m);
        std::string s(1, char(w - 1));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const uint32_t v = all[size_t(y) * m.width() + x];
                for (int b = 0; b < 4; ++b) s += char((v >> (8 * b)) & 0xFF);
            }
        return s;
    };
    put("map_words", "ok-left-64x16", words_seed(full.left, 64, 16));
    put("map_words", "ok-right-40x8", words_seed(full.right, 40, 8));

    // images: what the project writes (PNG/PGM grey, 16-bit ground truth) and other common formats
    cv::Mat small;
    cv::resize(scene.left, small, cv::Size(40, 32), 0, 0, cv::INTER_AREA);
    auto img = [&](const std::string& name, const cv::Mat& m, std::vector<int> params = {}) {
        const fs::path p = tmp / name;
        if (!cv::imwrite(p.string(), m, params)) throw svp::Error(p.string() + ": cannot write");
        copy_in("image", "ok-" + name, p);
    };
    img("grey.png", small);
    img("grey.pgm", small);
    cv::Mat colour;
    cv::cvtColor(small, colour, cv::COLOR_GRAY2BGR);
    img("colour.ppm", colour);
    img("colour.png", colour);
    img("grey.bmp", small);
    img("grey.jpg", small, {cv::IMWRITE_JPEG_QUALITY, 80});
    cv::Mat gt16;
    cv::resize(scene.gt, gt16, cv::Size(40, 32), 0, 0, cv::INTER_NEAREST);
    gt16.convertTo(gt16, CV_16U, 256.0);
    img("gt16.png", gt16);
    dict("image", {"\x89PNG\r\n\x1a\n", "IHDR", "IDAT", "IEND", "PLTE", "tRNS", "P5\n", "P6\n", "P2\n", "65535", "255", "BM",
                   "\xff\xd8\xff", "II*\x00", "MM\x00*", "GIF89a", "RIFF", "WEBP", "#?RADIANCE", "\x76\x2f\x31\x01"});

    // image-sequence patterns, relative to the target's folder of img_0000.png, img_0001.png
    put("sequence", "ok-pattern", "img_%04d.png");
    put("sequence", "ok-two", "img_%04d.png\nimg_%04d.png");
    put("sequence", "width-forms", "img_%04u.png\nimg_%4.4d.png");  // other printf forms (refused: one %d or %0Nd)
    put("sequence", "missing", "left_%d.png");
    dict("sequence", {"%d", "%04d", "%u", "%i", "%x", "%%", "%s", "%n", "%*d", "%.4d", "%ld", "img_", ".png", "/", "../"});
}

// ------------------------------------------------------------- sweep.json, scenarios

void sweep_seeds(const fs::path& tmp) {
    setenv("PATH", "/nonexistent-svp-fuzz", 1);  // no gnuplot plots for seeds
    const fs::path full = tmp / "sweep-full", s1 = tmp / "sweep-1", s2 = tmp / "sweep-2";
    svp::SweepRequest r = svp::fuzz::tiny_sweep(full.string());
    svp::run_sweep(r);
    r.out = s1.string();
    r.shard = "1/2";
    svp::run_sweep(r);
    r.out = s2.string();
    r.shard = "2/2";
    svp::run_sweep(r);
    const std::string jf = read(full / "sweep.jsonl"), j1 = read(s1 / "sweep.jsonl"), j2 = read(s2 / "sweep.jsonl");
    put("sweep_merge", "ok-two-shards", j1 + "--- shard ---\n" + j2);
    put("sweep_merge", "ok-one-full", jf);
    put("sweep_merge", "ok-full-and-shard", jf + "--- shard ---\n" + j1);
    put("sweep_resume", "ok-complete.jsonl", jf);
    put("sweep_resume", "ok-half.jsonl", j1);
    // the header line alone, no records yet: both points run
    put("sweep_resume", "ok-no-records.jsonl", jf.substr(0, jf.find('\n') + 1));
    // a last line torn by a crash: dropped, its point runs again
    put("sweep_resume", "ok-torn-last-line.jsonl", jf.substr(0, jf.size() - 20));
    const std::set<std::string> t = {"\"stereo_vp_sweep_records\"", "\"status\"", "sweep.json\n", "\"sweep\"", "\"rows\"", "\"columns\"", "\"shard\"", "\"index\"", "\"config\"", "\"point\"",
                                     "\"values\"", "\"grid\"", "\"points\"", "\"frames\"", "\"sets\"", "\"platform\"",
                                     "\"key\"", "\"feasible\"", "\"reason\"", "\"error\"", "\"fps\"", "\"wall_s\"", "null",
                                     "true", "false", "1e20", "-1", "[[[[", "{\"\":", "\"1/2\"", "sgm.blocks"};
    dict("sweep_merge", t);
    dict("sweep_resume", t);
}

void scenario_seeds(const fs::path& tmp) {
    auto head = [](const std::string& s, int lines) {
        size_t at = 0;
        for (int i = 0; i < lines && at != std::string::npos; ++i) at = s.find('\n', at + 1);
        return at == std::string::npos ? s : s.substr(0, at + 1);
    };
    // the project's own scenarios (their references belong to real runs: `regress` reports differences)
    for (const auto& e : fs::directory_iterator(project() / "traces")) {
        if (!fs::is_regular_file(e.path() / "scenario.yml")) continue;
        std::string s = read(e.path() / "scenario.yml") + "===\n" + read(e.path() / "expected.yml") + "===\n" +
                        read(e.path() / "timing.yml") + "===\n" + head(read(e.path() / "register_trace.txt"), 40);
        put("scenario", "ok-" + e.path().filename().string(), s);
    }
    // a scenario whose references are the fake run's own: regress reports no difference
    const fs::path fixture = tmp / "fixture", dir = tmp / "traces" / "tiny";
    fs::create_directories(dir);
    if (!svp::fuzz::tiny_run(fixture.string())) throw svp::Error("the tiny design's run failed (fuzz/tiny.h)");
    setenv("SVP_FUZZ_FAKE_RUN_FIXTURE", fixture.c_str(), 1);
    std::ofstream(dir / "scenario.yml") << "# the tiny design of fuzz/tiny.h\nframes: 2\nsets: [sgm.window=3]\n";
    svp::RegressOptions opt;
    opt.dir = dir.string();
    opt.exe = SVP_FUZZ_FAKE_RUN;
    opt.update = true;
    std::fflush(stdout);
    const int saved = dup(1);  // regress prints its table
    std::freopen("/dev/null", "w", stdout);
    svp::run_regress(opt);
    std::fflush(stdout);
    dup2(saved, 1);
    close(saved);
    put("scenario", "ok-matching", read(dir / "scenario.yml") + "===\n" + read(dir / "expected.yml") + "===\n" +
                                       read(dir / "timing.yml") + "===\n" + read(dir / "register_trace.txt"));
    dict("scenario", {"platform:", "sets:", "left:", "right:", "calib:", "frames:", "description:", "shared:", "frames:\n  - ",
                      "{file: ", "size: ", "type: ", "sha256: ", "value: ", "tolerance: ", "\"1%\"", "exact", "~", "===\n",
                      "8UC1", "disparity_0000.png", " R 0x43c00008 0x00000000", " W ", "fps", "latency_ms.min"});
}

void board_seeds(const fs::path& shared) {
    // a 64x16 crop of the board's DDR map words (shared/reference/board), in the map_words layout
    const fs::path bin = shared / "reference/board/elp640_left_rmap.bin";
    if (!fs::is_regular_file(bin)) return;
    const std::string all = read(bin);
    std::string s(1, char(63));
    for (int y = 0; y < 16; ++y) s += all.substr(size_t(y) * 640 * 4 + 200 * 4, 64 * 4);
    put("map_words", "board-elp640-left-crop", s);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: svp-fuzz-seeds OUT [SHARED]\n");
        return 2;
    }
    g_out = argv[1];
    try {
        fs::remove_all(g_out);
        fs::create_directories(g_out);
        const fs::path tmp = g_out / ".work";
        fs::create_directories(tmp);
        setenv("TMPDIR", tmp.c_str(), 1);
        // the forked simulations first: a child forked after OpenCV has started
        // its worker threads cannot start threads under TSan (die_after_fork)
        sweep_seeds(tmp);
        scenario_seeds(tmp);
        platform_and_set_seeds();
        hwh_seeds();
        remap_seeds(tmp);
        if (argc > 2) board_seeds(argv[2]);
        fs::remove_all(tmp);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "svp-fuzz-seeds: %s\n", e.what());
        return 1;
    }
    for (const auto& [t, n] : g_count) std::fprintf(stderr, "svp-fuzz-seeds: %-14s %d seed(s)\n", t.c_str(), n);
    return 0;
}
