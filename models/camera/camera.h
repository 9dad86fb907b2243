#pragma once
// Camera capture path (USB camera -> v4l2 -> DDR on the board), as one
// device: every 1/fps it writes a left and a right frame into the next of
// the slots the firmware gave it, through the PS DDR port, then publishes the
// frame. Registers (PS peripheral, at USB0's address; offsets in
// sw/drivers/camera_hw.h, shared with the driver):
//   0x00 CTRL bit0 streaming; 0x04 SEQ frames completed (RO); 0x08 SLOT slot
//   of the last one (RO); 0x0C IRQ_STATUS bit0 frame (W1C); 0x10 IRQ_ENABLE;
//   0x14 NSLOTS; 0x18 HOLD slots the CPU holds (never written, as a dequeued
//   v4l2 buffer); 0x1C DROPPED frames (all slots held);
//   0x20 + 8i SLOT_LEFT[i], 0x24 + 8i SLOT_RIGHT[i] (i < 16).
#include <cstdint>
#include <memory>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include "camera/frame_source.h"
#include "drivers/camera_hw.h"
#include "svp/vp/regbank.h"
#include "svp/golden/params.h"
#include "svp/vp/provenance.h"

namespace svp {

// The capture path's parameters (the camera and its USB link).
struct CameraParams {
    double fps = 30;          // sensor frame rate
    bool raw = true;          // camera.mode: raw frames (the remaps rectify) or rectified (RealSense)
    double usb_mb_s = 35;     // rate frames arrive at (USB 2.0 bulk ~35 MB/s in practice)
    double power_w = 0.6;     // constant draw, for the power model
    uint64_t base = 0xE0002000;  // registers, at USB0's address in the PS
    static const ParamTable<CameraParams>& params();  // keys camera.* (camera.cpp)
};

class Camera : public sc_core::sc_module {
  public:
    RegisterBank::Socket s_axi;  // answered by bank_ (RegisterBank::serve)
    tlm_utils::simple_initiator_socket<Camera> m_axi;
    sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> irq;

    // usb_mb_s: rate the frames arrive at (USB 2.0 bulk, ~35 MB/s in practice)
    Camera(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source, double fps, Provenance* provenance,
           double usb_mb_s = 35);
    uint64_t frames() const { return seq_; }
    uint64_t dropped() const { return dropped_; }
    const std::vector<sc_core::sc_time>& capture_times() const { return captured_; }
    double fps() const { return fps_; }

  private:
    void thread();

    std::unique_ptr<FrameSource> source_;
    double fps_;
    double usb_mb_s_;
    Provenance* provenance_;
    uint32_t seq_ = 0, slot_ = 0, dropped_ = 0, next_ = 0;
    RegisterBank bank_;
    Register ctrl_, seq_reg_, slot_reg_, irq_status_, irq_enable_, nslots_, hold_, dropped_reg_;
    std::vector<std::unique_ptr<Register>> left_, right_;  // SLOT_LEFT[i], SLOT_RIGHT[i]
    sc_core::sc_event started_;
    std::vector<sc_core::sc_time> captured_;
};

}  // namespace svp
