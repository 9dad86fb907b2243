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
#include "elab/platform_params.h"
#include "ps7/zynq_ps.h"
#include "elab/topology.h"
#include "elab/platform_config.h"
#include "elab/resources.h"
#include "hls_ctrl/ip_kind.h"
#include "sgm/sgm_block.h"
#include "svp/golden/remap.h"
#include "svp/vp/hazard.h"
#include "svp/vp/provenance.h"
#include "vga/vga_scanout.h"
#include "app/stereo_app.h"

namespace svp {

// What feeds the camera and how the maps were made.
struct RunInputs {
    std::unique_ptr<FrameSource> source;
    bool have_maps = false;
    FixedMap left_map, right_map;  // used when camera.mode = raw
    // A host file the DDR's storage is mapped from, shared with a program
    // outside the simulator (the remote CPU port, stereo_vp.pynq); empty = private memory.
    std::string ddr_backing;
};

// A completed disparity frame: when the last block wrote its section, and
// which camera frame it shows. The pixels go to Soc::on_frame (streamed, not
// kept: memory stays flat over long runs, issue 11).
struct DisparityFrame {
    sc_core::sc_time done;
    FrameTag tag;
    bool complete = false;  // every SGM block wrote its section (the frame counts for fps)
};

// The placed design, computed once per run from the platform description
// (issue 22 item 3) and shared by the checks, the resource estimate, the SoC,
// power and the report: the typed parameters, the device, every instance
// placed and checked, and the resource estimate of those instances.
struct Design {
    PlatformConfig cfg;
    Platform platform;
    Device device;
    std::vector<IpInstance> instances;
    Resources resources;
    std::string error;  // elaborate_unchecked: what the checks refused ("" = none)
};
// Checks (as check_platform, but the capacity: see resources.feasible) and
// places; throws svp::Error in one line naming the element. What run, sweep
// points, explore and the estimate all elaborate a description with.
Design elaborate(const PlatformConfig& cfg);
// The same without throwing what the checks refused (Design::error, the first
// refusal); the estimate then comes from the placement without the interrupt
// check. Throws only when the design cannot be placed at all.
Design elaborate_unchecked(const PlatformConfig& cfg);

// The SoC: the Zynq PS (ZynqPs, with the PS7's ports) and the PL built from
// the platform's topology: the register interconnects on M_AXI_GP0/1, the
// PL interconnects into the PS7's slave ports, and the IP instances, each
// bound by address range and attached to its interconnect and IRQ_F2P line.
class Soc : public sc_core::sc_module {
  public:
    Soc(sc_core::sc_module_name name, const PlatformConfig& cfg, RunInputs inputs);
    Soc(sc_core::sc_module_name name, const Design& design, RunInputs inputs);
    ~Soc() override;

    // Simulates until the firmware returns (or `limit` of simulated time).
    void simulate(const sc_core::sc_time& limit);

    const PlatformConfig& config() const { return cfg_; }
    const Platform& platform() const { return p_; }
    SgmConfig sgm_config() const { return p_.sgm; }
    Clock pl_clock;
    Provenance provenance;
    // Read-after-write hazards between the masters (installed while the Soc lives;
    // its buffers named after the firmware's layout, frames after the pipelines).
    HazardTracker hazards;

    std::unique_ptr<ZynqPs> ps;
    // (the PS's parts, by their usual names)
    Ddr* ddr = nullptr;
    Gic* gic = nullptr;
    ArmCpu* cpu = nullptr;
    Camera* camera = nullptr;
    std::unique_ptr<Interconnect> gp_periph[2];             // AXI-Lite decoders on M_AXI_GP0/1
    std::vector<std::unique_ptr<Interconnect>> interconnects;  // PL masters -> PS7 slave ports
    // The IP instances, each built by its kind's factory (elab/ip_kind.h) and
    // owned by the SoC. Every ap_ctrl_hs HLS instance of any kind, in
    // placement order, with its placement (and so its kind: ip->registered):
    // the report, the waveforms and the remote port's stall rule see them
    // through HlsIp alone (issue 22: nothing outside a kind's folder names it).
    struct HlsBlock {
        const IpInstance* ip;
        HlsIp* hls;
    };
    std::vector<HlsBlock> hls_blocks;
    VgaScanout* vga = nullptr;  // the display (role "display"): its screen and scanouts
    const std::vector<IpInstance>& instances() const { return instances_; }
    const Interconnect* interconnect(const std::string& name) const;

    const std::vector<DisparityFrame>& frames() const { return frames_; }
    // frames every SGM block has finished (frames() also holds ones only some blocks wrote)
    size_t completed_frames() const { return completed_; }
    // Called with each disparity frame as it left DDR, in order, once every
    // block has written its section (and, for frames still open when the
    // simulation ends, by flush_frames()).
    std::function<void(size_t index, const cv::Mat& image)> on_frame;
    uint64_t vga_base() const { return vga_base_; }
    XParameters xparameters() const { return xpar_; }
    AppConfig app_config() const { return app_; }

  private:
    std::vector<std::unique_ptr<sc_core::sc_module>> models_;  // every IP instance, in placement order
    PlatformConfig cfg_;
    Platform p_;
    std::vector<IpInstance> instances_;
    XParameters xpar_;
    AppConfig app_;
    uint64_t vga_base_ = 0;
    sc_core::sc_signal<bool> irq_tie_low_;  // IRQ_F2P lines no IP drives
    std::vector<DisparityFrame> frames_;
    size_t completed_ = 0;
    HlsIp* filter_ = nullptr;  // a disparity filter: frames complete when it has written them
    uint64_t filter_runs_ = 0;
    struct Pending {
        cv::Mat image;
        int blocks_done = 0;
    };
    std::map<uint64_t, Pending> pending_;  // frames some blocks have not finished yet
    void complete(uint64_t run);
    void flush_frames();
    void warn_hazards() const;  // one SC_REPORT_WARNING per block with hazards
};

// The IP instances of a platform, checked (interconnects, ports, interrupt
// lines, address map); throws svp::Error in one line naming the element.
std::vector<IpInstance> instances_of(const Platform& p);

// Checks that need no simulation (address map, device capacity); throws svp::Error.
void check_platform(const PlatformConfig& cfg);
void check_capacity(const Design& d);  // the last of those checks, on a design already elaborated

}  // namespace svp
