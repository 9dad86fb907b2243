#include "camera/camera.h"

#include <algorithm>
#include <cstring>
#include "svp/vp/axi.h"
#include "svp/vp/regs.h"

namespace svp {

using sc_core::sc_time;

Camera::Camera(sc_core::sc_module_name name, std::unique_ptr<FrameSource> source, double fps, Provenance* provenance,
               double usb_mb_s)
    : sc_module(name),
      s_axi("s_axi"),
      m_axi("m_axi"),
      irq("irq"),
      source_(std::move(source)),
      fps_(fps),
      usb_mb_s_(usb_mb_s),
      provenance_(provenance) {
    s_axi.register_b_transport(this, &Camera::b_transport);
    s_axi.register_transport_dbg(this, &Camera::transport_dbg);
    SC_HAS_PROCESS(Camera);
    SC_THREAD(thread);
}

bool Camera::access(tlm::tlm_generic_payload& gp, bool side_effects) {
    return reg_access(gp, [&](uint64_t off, bool wr, uint32_t& v) {
        if (off == 0x00) {
            if (!wr)
                v = ctrl_;
            else if (side_effects) {
                ctrl_ = v & 1;
                if (ctrl_) started_.notify(sc_core::SC_ZERO_TIME);
            }
        } else if (off == 0x04)
            v = seq_;
        else if (off == 0x08)
            v = slot_;
        else if (off == 0x0C) {
            if (!wr)
                v = irq_status_;
            else if (side_effects)
                irq_status_ &= ~v;
        } else if (off == 0x10) {
            if (!wr)
                v = irq_enable_;
            else if (side_effects)
                irq_enable_ = v & 1;
        } else if (off == 0x14) {
            if (!wr)
                v = nslots_;
            else if (side_effects)
                nslots_ = std::min<uint32_t>(v, 4);
        } else if (off == 0x18) {
            if (!wr)
                v = hold_;
            else if (side_effects)
                hold_ = v & 0xF;
        } else if (off == 0x1C) {
            v = dropped_;
        } else if (off >= 0x20 && off < 0x40) {
            uint32_t* reg = ((off - 0x20) % 8 == 0 ? left_ : right_) + (off - 0x20) / 8;
            if (!wr)
                v = *reg;
            else if (side_effects)
                *reg = v;
        } else if (off >= 0x1000) {
            return false;
        }
        if (side_effects) irq.write(irq_status_ & irq_enable_);
        return true;
    });
}

void Camera::b_transport(tlm::tlm_generic_payload& gp, sc_time&) { access(gp, true); }
unsigned Camera::transport_dbg(tlm::tlm_generic_payload& gp) { return access(gp, false) ? 4 : 0; }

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
        axi_transport(m_axi, name(), tlm::TLM_WRITE_COMMAND, left_[slot], l.data, bytes, dl, AxiPattern::burst, 0, 0,
                      transfer);
        axi_transport(m_axi, name(), tlm::TLM_WRITE_COMMAND, right_[slot], r.data, bytes, dr, AxiPattern::burst, 0, 0,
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
            provenance_->tag(left_[slot], bytes, tag);
            provenance_->tag(right_[slot], bytes, tag);
        }
        irq_status_ |= 1;
        irq.write(irq_status_ & irq_enable_);
    }
}

}  // namespace svp
