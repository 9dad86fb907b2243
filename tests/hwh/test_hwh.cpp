// --platform design.hwh: the Vivado hardware handoff importer (issue 4 item 6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "elab/hwh.h"
#include "elab/soc.h"
#include "apps/run.h"
#include "svp/golden/error.h"

namespace fs = std::filesystem;
using svp::PlatformConfig;

namespace {

const std::string kPynq = std::string(SVP_SHARED_DIR) + "/reference/board/pynq-z1-5sections.hwh";

#define NEED_PYNQ()                                                                               \
    if (!fs::is_regular_file(kPynq)) GTEST_SKIP() << kPynq << " is absent (the shared/ folder)"

std::string tmp(const std::string& name) {
    return std::string(SVP_TEST_TMP) + "/" + std::to_string(getpid()) + "_" + name;
}

std::string write(const std::string& name, const std::string& text) {
    const std::string p = tmp(name);
    std::ofstream(p) << text;
    return p;
}

// A hand-written handoff: a PS7 and SGM_GreyCost blocks at `bases` on M_AXI_GP0.
std::string tiny_hwh(const std::vector<std::string>& bases, bool irqs = false) {
    std::ostringstream s;
    s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<EDKSYSTEM>\n"
      << "<SYSTEMINFO ARCH=\"zynq\" DEVICE=\"7z020\" PACKAGE=\"clg484\" SPEEDGRADE=\"-1\"/>\n<MODULES>\n";
    for (size_t k = 0; k < bases.size(); ++k)
        s << "<MODULE INSTANCE=\"SGM_GreyCost_" << k << "\" MODTYPE=\"SGM_GreyCost\" VLNV=\"xilinx.com:hls:SGM_GreyCost:1.0\">"
          << "<PORTS><PORT DIR=\"O\" NAME=\"interrupt\" SIGIS=\"INTERRUPT\">"
          << (irqs ? "<CONNECTIONS><CONNECTION INSTANCE=\"xlconcat_0\" PORT=\"In0\"/></CONNECTIONS>" : "")
          << "</PORT></PORTS></MODULE>\n";
    s << "<MODULE INSTANCE=\"processing_system7_0\" MODTYPE=\"processing_system7\" VLNV=\"xilinx.com:ip:processing_system7:5.5\">\n"
      << "<PARAMETERS><PARAMETER NAME=\"PCW_UIPARAM_DDR_BUS_WIDTH\" VALUE=\"32 Bit\"/>"
      << "<PARAMETER NAME=\"PCW_USE_FABRIC_INTERRUPT\" VALUE=\"" << (irqs ? 1 : 0) << "\"/></PARAMETERS>\n<MEMORYMAP>\n";
    for (size_t k = 0; k < bases.size(); ++k)
        s << "<MEMRANGE BASEVALUE=\"" << bases[k] << "\" HIGHVALUE=\"0x7FFFFFFF\" INSTANCE=\"SGM_GreyCost_" << k
          << "\" MASTERBUSINTERFACE=\"M_AXI_GP0\" MEMTYPE=\"REGISTER\"/>\n";
    s << "</MEMORYMAP></MODULE>\n</MODULES>\n</EDKSYSTEM>\n";
    return s.str();
}

// SGM blocks whose m_axi nets reach two SmartConnects, one into S_AXI_HP0 and
// one into S_AXI_HP2 (bus interfaces as Vivado writes them).
std::string two_port_hwh() {
    std::ostringstream s;
    auto bi = [&](const std::string& net, const char* name, const char* type, int width) {
        s << "<BUSINTERFACE BUSNAME=\"" << net << "\" DATAWIDTH=\"" << width << "\" NAME=\"" << name << "\" TYPE=\"" << type
          << "\" VLNV=\"xilinx.com:interface:aximm:1.0\"/>";
    };
    s << "<?xml version=\"1.0\"?>\n<EDKSYSTEM><SYSTEMINFO ARCH=\"zynq\" DEVICE=\"7z020\"/><MODULES>\n";
    for (int k = 0; k < 4; ++k) {
        s << "<MODULE INSTANCE=\"SGM_GreyCost_" << k << "\" MODTYPE=\"SGM_GreyCost\"><BUSINTERFACES>";
        bi("SGM_GreyCost_" + std::to_string(k) + "_m_axi_gmem", "m_axi_gmem", "MASTER", 32);
        s << "</BUSINTERFACES></MODULE>\n";
    }
    for (int c = 0; c < 2; ++c) {
        s << "<MODULE INSTANCE=\"smc_" << c << "\" MODTYPE=\"smartconnect\"><BUSINTERFACES>";
        for (int k = c; k < 4; k += 2) bi("SGM_GreyCost_" + std::to_string(k) + "_m_axi_gmem", "S00_AXI", "SLAVE", 32);
        bi("smc_" + std::to_string(c) + "_M00_AXI", "M00_AXI", "MASTER", 64);
        s << "</BUSINTERFACES></MODULE>\n";
    }
    s << "<MODULE INSTANCE=\"processing_system7_0\" MODTYPE=\"processing_system7\"><BUSINTERFACES>";
    bi("smc_0_M00_AXI", "S_AXI_HP0", "SLAVE", 64);
    bi("smc_1_M00_AXI", "S_AXI_HP2", "SLAVE", 64);
    s << "</BUSINTERFACES><MEMORYMAP>\n";
    for (int k = 0; k < 4; ++k)
        s << "<MEMRANGE BASEVALUE=\"0x43C" << (2 + k) << "0000\" HIGHVALUE=\"0x43C" << (2 + k)
          << "FFFF\" INSTANCE=\"SGM_GreyCost_" << k << "\" MASTERBUSINTERFACE=\"M_AXI_GP0\" MEMTYPE=\"REGISTER\"/>\n";
    s << "</MEMORYMAP></MODULE>\n</MODULES></EDKSYSTEM>\n";
    return s.str();
}

// The one-line svp::Error load_platform throws for `path`.
std::string refusal(const std::string& path) {
    try {
        svp::load_platform(path, {});
    } catch (const svp::Error& e) {
        return e.what();
    }
    return "";
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

TEST(Hwh, PynqZ1GivesTheBoardsKeys) {
    NEED_PYNQ();
    const PlatformConfig c = svp::load_platform(kPynq, {});
    EXPECT_EQ(c.text("platform.name"), "pynq-z1-5sections");
    EXPECT_EQ(c.text("platform.device"), "xc7z020");
    EXPECT_DOUBLE_EQ(c.real("ps.cpu_mhz"), 650);
    EXPECT_DOUBLE_EQ(c.real("pl.clock_mhz"), 100);
    EXPECT_EQ(c.integer("ddr.bus_bits"), 16);
    EXPECT_DOUBLE_EQ(c.real("ddr.mt_s"), 1050);
    EXPECT_EQ(c.integer("ps7.s_axi_hp0.data_bits"), 64);
    EXPECT_EQ(c.integer("remap.count"), 2);
    EXPECT_EQ(c.integer("remap.base"), 0x43C00000);
    EXPECT_EQ(c.integer("remap.stride"), 0x10000);
    EXPECT_EQ(c.integer("sgm.blocks"), 5);
    EXPECT_EQ(c.integer("sgm.base"), 0x43C20000);
    EXPECT_EQ(c.integer("sgm.stride"), 0x10000);
    // the HLS blocks' interrupt outputs are not wired and PCW_USE_FABRIC_INTERRUPT = 0
    EXPECT_EQ(c.text("firmware.wait"), "poll");

    const auto d = c.defaulted();
    for (const char* k : {"image.width", "sgm.disparities", "ddr.read_latency_ns", "vga.base", "camera.mode"})
        EXPECT_TRUE(has(d, k)) << k << " should be a default";
    for (const char* k : {"ddr.bus_bits", "ddr.mt_s", "sgm.base", "platform.name", "firmware.wait"})
        EXPECT_FALSE(has(d, k)) << k << " comes from the file";

    const svp::HwhDesign h = svp::read_hwh(kPynq);
    EXPECT_EQ(h.part, "xc7z020clg400-1");
    EXPECT_EQ(h.board, "tul.com.tw:pynq-z2:part0:1.0");  // (what Vivado wrote, despite the file name)
    ASSERT_EQ(h.sgms.size(), 5u);
    for (size_t k = 0; k < 5; ++k) {
        EXPECT_EQ(h.sgms[k].instance, "SGM_GreyCost_" + std::to_string(k));
        EXPECT_EQ(h.sgms[k].base, 0x43C20000u + k * 0x10000u);
    }
}

TEST(Hwh, SetOverridesTheFile) {
    NEED_PYNQ();
    const PlatformConfig c = svp::load_platform(kPynq, {"ddr.bus_bits=32", "image.width=320"});
    EXPECT_EQ(c.integer("ddr.bus_bits"), 32);
    EXPECT_EQ(c.integer("image.width"), 320);
    EXPECT_FALSE(has(c.defaulted(), "image.width"));
    EXPECT_THROW(svp::load_platform(kPynq, {"no.such.key=1"}), svp::Error);
}

TEST(Hwh, HandWrittenFileAndInterrupts) {
    const std::string p = write("ok.hwh", tiny_hwh({"0x43C40000", "0x43C00000", "0x43C20000"}, true));
    const PlatformConfig c = svp::load_platform(p, {});
    EXPECT_EQ(c.integer("sgm.blocks"), 3);
    EXPECT_EQ(c.integer("sgm.base"), 0x43C00000);  // sorted by address
    EXPECT_EQ(c.integer("sgm.stride"), 0x20000);
    EXPECT_EQ(c.integer("remap.count"), 0);
    EXPECT_EQ(c.text("camera.mode"), "rectified");
    EXPECT_EQ(c.text("firmware.wait"), "irq");
    EXPECT_EQ(c.integer("ddr.bus_bits"), 32);
    EXPECT_TRUE(has(c.defaulted(), "ps.cpu_mhz"));
    fs::remove(p);
}

// Cells are matched to IP kinds by the registry's VLNV (vendor:library:name,
// any version), not by instance or module name: a median_filter cell is the
// median kind (count and base from the file), a cell named like an SGM block
// from another vendor is no SGM block, and an SGM_GreyCost 1.1 still is one.
TEST(Hwh, CellsAreMatchedToKindsByVlnv) {
    std::ostringstream s;
    s << "<?xml version=\"1.0\"?>\n<EDKSYSTEM><SYSTEMINFO ARCH=\"zynq\" DEVICE=\"7z020\"/><MODULES>\n";
    const char* cells[][3] = {{"matcher_a", "blk", "xilinx.com:hls:SGM_GreyCost:1.0"},
                              {"matcher_b", "blk", "xilinx.com:hls:SGM_GreyCost:1.1"},
                              {"SGM_GreyCost_9", "SGM_GreyCost", "other.com:user:SGM_GreyCost:1.0"},
                              {"filter", "flt", "xilinx.com:hls:median_filter:1.0"}};
    for (const auto& c : cells) s << "<MODULE INSTANCE=\"" << c[0] << "\" MODTYPE=\"" << c[1] << "\" VLNV=\"" << c[2] << "\"/>\n";
    s << "<MODULE INSTANCE=\"processing_system7_0\" MODTYPE=\"processing_system7\" VLNV=\"xilinx.com:ip:processing_system7:5.5\">"
      << "<MEMORYMAP>\n";
    const char* ranges[][2] = {{"matcher_a", "0x43C20000"}, {"matcher_b", "0x43C30000"}, {"SGM_GreyCost_9", "0x43C90000"},
                               {"filter", "0x43CA0000"}};
    for (const auto& r : ranges)
        s << "<MEMRANGE BASEVALUE=\"" << r[1] << "\" HIGHVALUE=\"0x43CFFFFF\" INSTANCE=\"" << r[0]
          << "\" MASTERBUSINTERFACE=\"M_AXI_GP0\" MEMTYPE=\"REGISTER\"/>\n";
    s << "</MEMORYMAP></MODULE>\n</MODULES></EDKSYSTEM>\n";
    const std::string p = write("vlnv.hwh", s.str());
    const svp::HwhDesign h = svp::read_hwh(p);
    ASSERT_EQ(h.sgms.size(), 2u);
    EXPECT_EQ(h.sgms[0].instance, "matcher_a");
    EXPECT_EQ(h.sgms[1].instance, "matcher_b");
    ASSERT_EQ(h.ips.at("median").size(), 1u);
    EXPECT_EQ(h.ips.at("median")[0].instance, "filter");
    const PlatformConfig c = svp::load_platform(p, {});
    EXPECT_EQ(c.integer("sgm.blocks"), 2);
    EXPECT_EQ(c.integer("sgm.base"), 0x43C20000);
    EXPECT_EQ(c.integer("median.count"), 1);
    EXPECT_EQ(c.integer("median.base"), 0x43CA0000);
    EXPECT_FALSE(has(c.defaulted(), "median.count"));
    fs::remove(p);
}

TEST(Hwh, MasterConnectionsFromTheFile) {
    const std::string p = write("twoport.hwh", two_port_hwh());
    const PlatformConfig c = svp::load_platform(p, {});
    EXPECT_EQ(c.text("interconnects.smc_0.drives"), "S_AXI_HP0");
    EXPECT_EQ(c.text("interconnects.smc_1.drives"), "S_AXI_HP2");
    EXPECT_EQ(c.text("interconnects.smartconnect.drives"), "none");  // the default one is not in this design
    EXPECT_EQ(c.text("sgm.master"), "smc_0+smc_1+smc_0+smc_1");     // one per instance, by address
    EXPECT_EQ(c.text("vga.master"), "smc_0");
    const svp::Platform pl = c.platform();
    const auto ips = svp::instances_of(pl);
    for (const auto& ip : ips)
        if (ip.kind == "SGM_GreyCost") {
            EXPECT_EQ(ip.master, ip.index % 2 ? "smc_1" : "smc_0") << ip.name;
        }
    // a master net that ends nowhere is refused
    std::string broken = two_port_hwh();
    broken.replace(broken.find("smc_1_M00_AXI\" DATAWIDTH=\"64\" NAME=\"S_AXI_HP2"), 13, "dangling_net0");
    const std::string q = write("dangling.hwh", broken);
    EXPECT_NE(refusal(q).find("has no path to a PS7 slave port"), std::string::npos) << refusal(q);
    fs::remove(p);
    fs::remove(q);
}

TEST(Hwh, MalformedFilesAreRefusedInOneLine) {
    struct Case {
        std::string name, text, expect;
    };
    const std::vector<Case> cases = {
        {"truncated.hwh", "<?xml version=\"1.0\"?>\n<EDKSYSTEM>\n<MODULES>\n<MODULE INSTANCE=\"x\">\n", "XML error"},
        {"notxml.hwh", "this is not XML\n", "XML error"},
        {"other.hwh", "<?xml version=\"1.0\"?>\n<html><body/></html>\n", "expected <EDKSYSTEM>"},
        {"nops7.hwh", "<EDKSYSTEM><MODULES/></EDKSYSTEM>\n", "no processing_system7"},
        {"uneven.hwh", tiny_hwh({"0x43C20000", "0x43C30000", "0x43C50000"}), "not evenly spaced"},
        {"badaddr.hwh", tiny_hwh({"0x43C2zz00"}), "is not a number"},
        // a double outside uint64_t used to convert with undefined behaviour (fuzz finding, CI of stop 17)
        {"hugeaddr.hwh", tiny_hwh({"1e30"}), "BASEVALUE = '1e30' is not a whole number in [0, 4294967295]"},
        {"negaddr.hwh", tiny_hwh({"-1"}), "is not a whole number"},
        {"fracaddr.hwh", tiny_hwh({"1.5"}), "is not a whole number"},
        {"highbelow.hwh", tiny_hwh({"0x80000000"}), "HIGHVALUE 0x7FFFFFFF is below its BASEVALUE 0x80000000"},
        // an empty DDR width used to fall back to the default 32 bits (issue 21)
        {"emptyddr.hwh", [] {
             std::string t = tiny_hwh({"0x43C20000"});
             t.replace(t.find("VALUE=\"32 Bit\""), 14, "VALUE=\"\"");
             return t;
         }(), "PCW_UIPARAM_DDR_BUS_WIDTH = '' is empty"},
        {"hugewidth.hwh", [] {
             std::string t = two_port_hwh();
             t.replace(t.find("DATAWIDTH=\"64\""), 14, "DATAWIDTH=\"1e30\"");
             return t;
         }(), "DATAWIDTH = '1e30' is not a whole number in [1, 1024]"},
    };
    for (const Case& k : cases) {
        const std::string p = write(k.name, k.text);
        const std::string e = refusal(p);
        EXPECT_NE(e.find(k.expect), std::string::npos) << k.name << ": " << e;
        EXPECT_NE(e.find(p), std::string::npos) << k.name << " names the file: " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << k.name << " is one line: " << e;
        fs::remove(p);
    }
    EXPECT_NE(refusal(tmp("absent.hwh")).find("no such platform file"), std::string::npos);
}

// stereo-vp run --platform pynq.hwh --frames 2 in a child process
TEST(Hwh, CliRunsThePynqZ1Design) {
    NEED_PYNQ();
    const std::string out = tmp("pynq_run"), log = tmp("pynq_run.log");
    fs::remove_all(out);
    const std::string cmd = std::string("'") + SVP_STEREO_VP + "' run --platform '" + kPynq + "' --frames 2 --out '" + out +
                            "' > '" + log + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream lf(log);
    const std::string text((std::istreambuf_iterator<char>(lf)), std::istreambuf_iterator<char>());
    ASSERT_EQ(rc, 0) << text;
    std::ifstream f(out + "/report.json");
    ASSERT_TRUE(f.good()) << text;
    const nlohmann::json r = nlohmann::json::parse(f);
    EXPECT_EQ(r["config"]["ddr.bus_bits"], "16");
    EXPECT_EQ(r["config"]["sgm.blocks"], "5");
    EXPECT_EQ(r["config_source"], kPynq);
    ASSERT_TRUE(r["defaults_used"].is_array());
    EXPECT_FALSE(r["defaults_used"].empty());
    const auto used = r["defaults_used"].get<std::vector<std::string>>();
    EXPECT_TRUE(has(used, "sgm.disparities"));
    EXPECT_FALSE(has(used, "ddr.bus_bits"));
    EXPECT_EQ(r["frames"], 2);
    EXPECT_GT(r["fps"].get<double>(), 0);
    std::printf("PYNQ-Z1 hwh: fps %.3f, latency mean %s ms\n", r["fps"].get<double>(), r["latency_ms"]["mean"].dump().c_str());
    fs::remove_all(out);
    fs::remove(log);
}

TEST(Hwh, CliRefusesAMalformedFile) {
    const std::string p = write("cli_bad.hwh", "<EDKSYSTEM><MODULES>"), log = tmp("cli_bad.log");
    const int rc = std::system((std::string("'") + SVP_STEREO_VP + "' run --platform '" + p + "' 2> '" + log + "' > /dev/null").c_str());
    EXPECT_NE(rc, 0);
    std::ifstream lf(log);
    std::string l1, l2;
    std::getline(lf, l1);
    EXPECT_NE(l1.find(p), std::string::npos) << l1;
    EXPECT_FALSE(std::getline(lf, l2)) << "a second line: " << l2;
    fs::remove(p);
    fs::remove(log);
}
