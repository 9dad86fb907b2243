#include "hls_ctrl.h"

#include <cstring>
#include "svp/vp/regs.h"

namespace svp {

HlsCtrl::HlsCtrl(sc_core::sc_module_name name, const std::vector<std::pair<std::string, uint32_t>>& args)
    : sc_module(name),
      s_axi_control("s_axi_control"),
      interrupt("interrupt"),
      ap_start("ap_start"),
      ap_done("ap_done"),
      ap_idle("ap_idle"),
      ap_ready("ap_ready") {
    s_axi_control.register_b_transport(this, &HlsCtrl::b_transport);
    s_axi_control.register_transport_dbg(this, &HlsCtrl::transport_dbg);
    for (const auto& [n, off] : args) args_.push_back({n, off, 0, 0});
    ap_idle.write(true);
}

Reg32* HlsCtrl::find(uint32_t offset) {
    for (Reg32* r : {&gier_, &ier_, &isr_})
        if (r->offset == offset) return r;
    for (Reg32& r : args_)
        if (r.offset == offset || r.offset + 4 == offset) return &r;  // +4: reserved upper word
    return nullptr;
}

uint32_t HlsCtrl::arg(const std::string& n) const {
    for (const Reg32& r : args_)
        if (r.name == n) return r.value;
    SC_REPORT_FATAL("svp/hls_ctrl", ("no argument register " + n).c_str());
    return 0;
}

uint32_t HlsCtrl::read_ctrl(bool side_effects) {
    const uint32_t v = uint32_t(start_) | uint32_t(done_) << 1 | uint32_t(idle_) << 2 | uint32_t(ready_) << 3 |
                       uint32_t(auto_restart_) << 7;
    if (side_effects) {  // ap_done and ap_ready clear on read
        done_ = ready_ = false;
        ap_done.write(false);
        ap_ready.write(false);
    }
    return v;
}

void HlsCtrl::write_ctrl(uint32_t v) {
    auto_restart_ = v & 0x80;
    if (v & 1) {
        start_ = true;
        ap_start.write(true);
        start_event_.notify(sc_core::SC_ZERO_TIME);
    }
}

void HlsCtrl::write_isr(uint32_t v) {
    isr_.value ^= (v & 3);
    update_irq();
}

void HlsCtrl::update_irq() { interrupt.write((gier_.value & 1) && (isr_.value & 3)); }

bool HlsCtrl::access(tlm::tlm_generic_payload& gp, bool side_effects) {
    return reg_access(gp, [&](uint64_t off, bool write, uint32_t& v) {
        if (off == CTRL) {
            if (!write)
                v = read_ctrl(side_effects);
            else if (side_effects)
                write_ctrl(v);
        } else if (Reg32* r = find(uint32_t(off))) {
            const bool upper = r->offset + 4 == off && r->offset >= 0x10;
            if (!write)
                v = upper ? 0 : r->value;
            else if (!upper && side_effects) {
                if (r == &isr_)
                    write_isr(v);
                else {
                    r->value = (r == &gier_) ? (v & 1) : (r == &ier_) ? (v & 3) : v;
                    update_irq();
                }
            }
        } else if (off < kSpan) {
            if (!write) v = 0;  // unused offsets read as 0, as in the generated slave
        } else {
            return false;
        }
        return true;
    });
}

void HlsCtrl::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) { access(gp, true); }

unsigned HlsCtrl::transport_dbg(tlm::tlm_generic_payload& gp) { return access(gp, false) ? 4 : 0; }

void HlsCtrl::wait_start() {
    while (!start_) sc_core::wait(start_event_);
    idle_ = false;
    ap_idle.write(false);
}

void HlsCtrl::finish() {
    done_ = ready_ = idle_ = true;
    ap_done.write(true);
    ap_ready.write(true);
    ap_idle.write(true);
    if (!auto_restart_) {
        start_ = false;
        ap_start.write(false);
    }
    if (ier_.value & 1) isr_.value |= 1;
    if (ier_.value & 2) isr_.value |= 2;
    update_irq();
}

}  // namespace svp
