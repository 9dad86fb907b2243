#include "camera/camera.h"

#include <algorithm>
#include <cstring>
#include "svp/vp/axi.h"

namespace svp {

using sc_core::sc_time;

const ParamTable<CameraParams>& CameraParams::params() {
    using T = CameraParams;
    static const ParamTable<T> t{{
        param::real("camera.fps", &T::fps, 0.1, 1000, "camera frame rate"),
        param::choice<T, bool>("camera.mode", &T::raw, {"raw", "rectified"}, [](const std::string& v) { return v == "raw"; },
                               [](bool r) { return std::string(r ? "raw" : "rectified"); },
                               "raw: remap rectifies; rectified: camera does (RealSense)"),
        param::real("camera.usb_mb_s", &T::usb_mb_s, 0.1, 10000, "rate frames arrive at (USB 2.0 bulk ~35 MB/s)"),
        param::real("camera.power_w", &T::power_w, 0, 100,
                    "camera draw, constant (USB 2.0 UVC stereo camera ~0.5-0.75 W at 5 V; power model)"),
        param::address("camera.base", &T::base, 0xE0000000, 0xE0300000, "capture device registers (USB0)"),
    }};
    return t;
}

Camera::Camera(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source, double fps, Provenance* provenance,
               double usb_mb_s)
    : sc_module(name),
      s_axi("s_axi"),
      m_axi("m_axi"),
      irq("irq"),
      source_(std::move(source)),
      fps_(fps),
      usb_mb_s_(usb_mb_s),
      provenance_(provenance),
      bank_(std::string(this->name()), camera_hw::SPAN),
      ctrl_(bank_, "CTRL", camera_hw::CTRL, 0, Access::RW, 1),
      seq_reg_(bank_, "SEQ", camera_hw::SEQ, 0, Access::RO),
      slot_reg_(bank_, "SLOT", camera_hw::SLOT, 0, Access::RO),
      irq_status_(bank_, "IRQ_STATUS", camera_hw::IRQ_STATUS, 0, Access::W1C, 1),
      irq_enable_(bank_, "IRQ_ENABLE", camera_hw::IRQ_ENABLE, 0, Access::RW, 1),
      nslots_(bank_, "NSLOTS", camera_hw::NSLOTS, 0, Access::RW),
      hold_(bank_, "HOLD", camera_hw::HOLD, 0, Access::RW, (1u << camera_hw::MAX_SLOTS) - 1),
      dropped_reg_(bank_, "DROPPED", camera_hw::DROPPED, 0, Access::RO) {
    seq_reg_.on_read([this] { return seq_; });
    slot_reg_.on_read([this] { return slot_; });
    dropped_reg_.on_read([this] { return dropped_; });
    ctrl_.on_write([this](uint32_t, uint32_t now, uint32_t) {
        if (now & 1) started_.notify(sc_core::SC_ZERO_TIME);
    });
    nslots_.on_write([this](uint32_t, uint32_t now, uint32_t) {
        if (now > uint32_t(camera_hw::MAX_SLOTS)) nslots_.set(camera_hw::MAX_SLOTS);
    });
    for (Register* r : {&irq_status_, &irq_enable_})
        r->on_write([this](uint32_t, uint32_t, uint32_t) { irq.write(irq_status_ & irq_enable_); });
    for (int i = 0; i < camera_hw::MAX_SLOTS; ++i) {
        left_.push_back(std::make_unique<Register>(bank_, "SLOT_LEFT" + std::to_string(i),
                                                   camera_hw::SLOT_LEFT + 8 * i, 0, Access::RW));
        right_.push_back(std::make_unique<Register>(bank_, "SLOT_RIGHT" + std::to_string(i),
                                                    camera_hw::SLOT_RIGHT + 8 * i, 0, Access::RW));
    }
    bank_.serve(s_axi);
    SC_HAS_PROCESS(Camera);
    SC_THREAD(thread);
}

void Camera::thread() {
    while (!ctrl_) wait(started_);
    const sc_time period(1.0 / fps_, sc_core::SC_SEC);
    const cv::Size size = source_->size();
    const uint32_t bytes = uint32_t(size.area());
    const sc_time t0 = sc_core::sc_time_stamp();
    for (int i = 0;; ++i) {
        // the sensor finishes frame i at the end of its period, then it streams
        // over USB; a transfer longer than the period delays the next frame
        const sc_time due = t0 + period * double(i + 1);
        if (sc_core::sc_time_stamp() < due) wait(due - sc_core::sc_time_stamp());
        if (!ctrl_ || nslots_ == 0) continue;
        auto [l, r] = source_->frame(i);
        // the next slot the CPU does not hold (v4l2: a queued buffer); none: drop the frame
        uint32_t slot = nslots_;
        for (uint32_t k = 1; k <= nslots_; ++k) {
            const uint32_t c = (next_ + k - 1) % nslots_;
            if (!(hold_ & (1u << c))) {
                slot = c;
                break;
            }
        }
        if (slot == nslots_) {
            ++dropped_;
            continue;
        }
        next_ = slot + 1;
        // the frame arrives over USB at usb_mb_s and is written as it comes
        const sc_time transfer(bytes / (usb_mb_s_ * 1e6), sc_core::SC_SEC);
        sc_time dl = sc_core::SC_ZERO_TIME, dr = dl;
        const uint32_t left_at = *left_[slot], right_at = *right_[slot];
        axi_transport(m_axi, name(), tlm::TLM_WRITE_COMMAND, left_at, l.data, bytes, dl, AxiPattern::burst, 0, 0,
                      transfer);
        axi_transport(m_axi, name(), tlm::TLM_WRITE_COMMAND, right_at, r.data, bytes, dr, AxiPattern::burst, 0, 0,
                      transfer);
        // The DDR holds the frame now (b_transport copies); drop our references
        // before waiting: SystemC never unwinds a thread still waiting when the
        // simulation ends, so images held across this wait were never freed.
        l.release();
        r.release();
        const sc_time d = std::max(dl, dr);
        wait(d);
        ++seq_;
        slot_ = slot;
        captured_.push_back(sc_core::sc_time_stamp());
        if (provenance_) {
            const FrameTag tag{int64_t(seq_), sc_core::sc_time_stamp()};
            provenance_->tag(left_at, bytes, tag);
            provenance_->tag(right_at, bytes, tag);
        }
        irq_status_.set_bits(1);
        irq.write(irq_status_ & irq_enable_);
    }
}

}  // namespace svp
