#pragma once
// VGA scanout (project-defined IP, the paper's Zedboard build): reads the
// 8-bit disparity framebuffer over AXI one line ahead of the beam and drives
// 640x480@60 (25.175 MHz, 800x525 total; 16/96/48 h, 10/2/33 v, SPEC 11) as
// 12-bit RGB444. Registers (AXI-Lite, 64 KiB slot; offsets in
// sw/drivers/vga_scanout_hw.h, shared with the driver):
//   0x00 CTRL      bit0 enable, bit1 colour map (0 grey, 1 jet)
//   0x04 FB_BASE   framebuffer address; latched at the start of each frame
//   0x08 STATUS    bit0 in vertical blank; [31:16] frames shown (mod 65536)
//   0x0C UNDERFLOW lines whose fetch finished after their first pixel (RO)
//   0x10 GAIN      grey level = min(255, disparity * GAIN / 16); reset 32
#include <cstdint>
#include <vector>
#include <opencv2/core.hpp>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>
#include "drivers/vga_scanout_hw.h"
#include "svp/golden/params.h"
#include "svp/vp/bram.h"
#include "svp/vp/regbank.h"
#include "svp/vp/provenance.h"

namespace svp {

struct VgaTiming {
    double pixel_mhz = 25.175;
    int h_active = 640, h_front = 16, h_sync = 96, h_back = 48;
    int v_active = 480, v_front = 10, v_sync = 2, v_back = 33;
    bool trace_lines = false;  // drive hsync per line (for a VCD; slower)
    int h_total() const { return h_active + h_front + h_sync + h_back; }
    int v_total() const { return v_active + v_front + v_sync + v_back; }
    static const ParamTable<VgaTiming>& params();  // key vga.trace_lines (vga_scanout.cpp)
};

struct ScanoutEvent {
    sc_core::sc_time time;  // first active line of the frame
    uint64_t fb = 0;
    FrameTag tag;           // the camera frame it shows
};

inline std::vector<OnChipMemory> vga_memories(int width) {
    return {{"line_fifo", uint64_t(2 * width), 8, 1, "two lines ahead of the beam"},
            {"m_axi_read_fifo", 512, 64, 1, "burst read buffer"}};
}

class VgaScanout : public sc_core::sc_module {
  public:
    RegisterBank::Socket s_axi_control;  // answered by bank_ (RegisterBank::serve)
    tlm_utils::simple_initiator_socket<VgaScanout> m_axi;
    sc_core::sc_signal<bool> hsync, vsync;

    VgaScanout(sc_core::sc_module_name name, const VgaTiming& timing, Provenance* provenance, bool trace_lines);

    std::vector<OnChipMemory> memories() const { return vga_memories(timing_.h_active); }
    const VgaTiming& timing() const { return timing_; }
    uint64_t underflows() const { return underflow_; }
    uint64_t frames_shown() const { return frames_; }
    const std::vector<ScanoutEvent>& scanouts() const { return scanouts_; }
    // What the monitor showed in the last frame that had a framebuffer, RGB444
    // expanded to 8 bits per channel (BGR for cv::imwrite).
    cv::Mat screen() const;

  private:
    void thread();
    static cv::Vec3b colour_of(uint8_t v, uint32_t gain, bool jet);

    VgaTiming timing_;
    Provenance* provenance_;
    bool trace_lines_;
    bool vblank_ = true;
    uint64_t underflow_ = 0, frames_ = 0;
    RegisterBank bank_;
    Register ctrl_, fb_base_, status_, underflow_reg_, gain_;
    std::vector<ScanoutEvent> scanouts_;
    // The last value fetched for every screen line, and GAIN << 2 | CTRL's jet bit
    // when it was fetched (NOT_SHOWN: never scanned with a framebuffer, black)
    static constexpr uint32_t NOT_SHOWN = ~0u;
    cv::Mat raw_;
    std::vector<uint32_t> line_key_;
    // The line just fetched (part of line_fifo): module state, not a local of
    // thread(), because SystemC never unwinds a thread still waiting when the
    // simulation ends, so a local's heap buffer would never be freed.
    std::vector<uint8_t> line_;
    tlm_utils::tlm_quantumkeeper qk_;
};

}  // namespace svp
