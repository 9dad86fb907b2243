#include "hls_ctrl.h"

namespace svp {

using namespace xhls_hw;

HlsCtrl::HlsCtrl(sc_core::sc_module_name name, const std::vector<std::pair<std::string, uint32_t>>& args)
    : sc_module(name),
      s_axi_control("s_axi_control"),
      interrupt("interrupt"),
      ap_start("ap_start"),
      ap_done("ap_done"),
      ap_idle("ap_idle"),
      ap_ready("ap_ready"),
      bank_(std::string(this->name()), SPAN),
      ctrl_(bank_, "CTRL", ADDR_AP_CTRL, AP_IDLE, Access::RO),
      gier_(bank_, "GIER", ADDR_GIE, 0, Access::RW, 1),
      ier_(bank_, "IP_IER", ADDR_IER, 0, Access::RW, IRQ_DONE | IRQ_READY),
      isr_(bank_, "IP_ISR", ADDR_ISR, 0, Access::TOW, IRQ_DONE | IRQ_READY) {
    bank_.serve(s_axi_control);
    ctrl_.with(Access::W1S, AP_START).with(Access::COR, AP_DONE | AP_READY).with(Access::RW, AUTO_RESTART);
    ctrl_.on_write([this](uint32_t, uint32_t, uint32_t data) {
        if (data & AP_START) {
            ap_start.write(true);
            start_event_.notify(sc_core::SC_ZERO_TIME);
        }
    });
    ctrl_.after_read([this](uint32_t) {  // ap_done and ap_ready cleared by the read
        ap_done.write(false);
        ap_ready.write(false);
    });
    for (Register* r : {&gier_, &ier_, &isr_}) r->on_write([this](uint32_t, uint32_t, uint32_t) { update_irq(); });
    for (const auto& [n, off] : args) {
        args_.push_back(std::make_unique<Register>(bank_, n, off, 0, Access::RW));
        args_.back()->on_write([this](uint32_t, uint32_t, uint32_t) { update_irq(); });
    }
    ap_idle.write(true);
}

uint32_t HlsCtrl::arg(const std::string& n) const {
    for (const auto& r : args_)
        if (r->name() == n) return r->get();
    SC_REPORT_FATAL("svp/hls_ctrl", ("no argument register " + n).c_str());
    return 0;
}

void HlsCtrl::update_irq() { interrupt.write(gier_.bit(0) && (isr_.get() & (IRQ_DONE | IRQ_READY))); }

void HlsCtrl::wait_start() {
    while (!ctrl_.bit(0)) sc_core::wait(start_event_);
    ctrl_.clear_bits(AP_IDLE);
    ap_idle.write(false);
}

void HlsCtrl::finish() {
    ctrl_.set_bits(AP_DONE | AP_READY | AP_IDLE);
    ap_done.write(true);
    ap_ready.write(true);
    ap_idle.write(true);
    if (!(ctrl_.get() & AUTO_RESTART)) {
        ctrl_.clear_bits(AP_START);
        ap_start.write(false);
    }
    isr_.set_bits(ier_.get() & (IRQ_DONE | IRQ_READY));
    update_irq();
}

}  // namespace svp
