#pragma once
// The SoC built from a PlatformConfig: PS (CPU, GIC, DDR, capture), the
// M_AXI_GP0 register decoder, the PL accelerators and the SmartConnect into
// S_AXI_HP0. Nothing here is board-specific: counts, addresses, clocks and
// timing all come from the description.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <opencv2/core.hpp>
#include <systemc>
#include "camera/camera.h"
#include "cpu/arm_cpu.h"
#include "ddr/ddr.h"
#include "intc/gic.h"
#include "interconnect/interconnect.h"
#include "platform_config.h"
#include "remap/remap_hls.h"
#include "sgm/sgm_block.h"
#include "svp/golden/remap.h"
#include "svp/vp/provenance.h"
#include "vga/vga_scanout.h"
#include "app/stereo_app.h"

namespace svp {

// What feeds the camera and how the maps were made.
struct RunInputs {
    std::unique_ptr<FrameSource> source;
    bool have_maps = false;
    FixedMap left_map, right_map;  // used when camera.mode = raw
};

// A completed disparity frame: when the last block wrote its section, and
// which camera frame it shows. The pixels go to Soc::on_frame (streamed, not
// kept: memory stays flat over long runs, issue 11).
struct DisparityFrame {
    sc_core::sc_time done;
    FrameTag tag;
};

class Soc : public sc_core::sc_module {
  public:
    Soc(sc_core::sc_module_name name, const PlatformConfig& cfg, RunInputs inputs);
    ~Soc() override;

    // Simulates until the firmware returns (or `limit` of simulated time).
    void simulate(const sc_core::sc_time& limit);

    const PlatformConfig& config() const { return cfg_; }
    SgmConfig sgm_config() const { return sgm_cfg_; }
    Clock pl_clock, ps_clock;
    Provenance provenance;

    std::unique_ptr<Ddr> ddr;
    std::unique_ptr<Interconnect> smartconnect, gp0, ps_bus;
    std::unique_ptr<Gic> gic;
    std::unique_ptr<ArmCpu> cpu;
    std::unique_ptr<Camera> camera;
    std::vector<std::unique_ptr<RemapHls>> remaps;
    std::vector<std::unique_ptr<SgmBlock>> sgms;
    std::unique_ptr<VgaScanout> vga;

    const std::vector<DisparityFrame>& frames() const { return frames_; }
    // Called with each disparity frame as it left DDR, in order, once every
    // block has written its section (and, for frames still open when the
    // simulation ends, by flush_frames()).
    std::function<void(size_t index, const cv::Mat& image)> on_frame;
    uint64_t vga_base() const { return vga_base_; }
    XParameters xparameters() const { return xpar_; }
    AppConfig app_config() const { return app_; }

  private:
    PlatformConfig cfg_;
    SgmConfig sgm_cfg_;
    XParameters xpar_;
    AppConfig app_;
    uint64_t vga_base_ = 0;
    std::vector<DisparityFrame> frames_;
    struct Pending {
        cv::Mat image;
        int blocks_done = 0;
    };
    std::map<uint64_t, Pending> pending_;  // frames some blocks have not finished yet
    void complete(uint64_t run);
    void flush_frames();
};

// Checks that need no simulation (address map, device capacity); throws svp::Error.
void check_platform(const PlatformConfig& cfg);

}  // namespace svp
