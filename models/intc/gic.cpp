#include "intc/gic.h"

#include <cstring>

namespace svp {

Gic::Gic(sc_core::sc_module_name name) : sc_module(name), s_axi("s_axi") {
    s_axi.register_b_transport(this, &Gic::b_transport);
    s_axi.register_transport_dbg(this, &Gic::transport_dbg);
    SC_HAS_PROCESS(Gic);
    SC_METHOD(update);
    sensitive << changed_;
    dont_initialize();
}

void Gic::connect(int id, sc_core::sc_signal_in_if<bool>& line) {
    lines_.push_back({id, &line});
    sc_core::sc_spawn_options opt;
    opt.spawn_method();
    opt.set_sensitivity(&line.value_changed_event());
    opt.dont_initialize();
    sc_core::sc_spawn([this] { changed_.notify(); }, sc_core::sc_gen_unique_name("irq_edge"), &opt);
}

void Gic::update() {
    std::memset(pending_, 0, sizeof pending_);
    for (auto& [id, line] : lines_)
        if (line->read()) pending_[id / 32] |= 1u << (id % 32);
    if (pending_enabled()) irq_event.notify(sc_core::SC_ZERO_TIME);
}

bool Gic::pending_enabled() const {
    for (int i = 0; i < 3; ++i)
        if (pending_[i] & enable_[i]) return true;
    return false;
}

bool Gic::access(tlm::tlm_generic_payload& gp, bool side_effects) {
    const uint64_t off = gp.get_address();
    if (gp.get_data_length() != 4 || (off & 3)) {
        gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
        return false;
    }
    uint32_t v = 0;
    if (gp.is_write()) std::memcpy(&v, gp.get_data_ptr(), 4);
    const int word = int((off & 0x7F) / 4);
    if (off >= 0x100 && off < 0x10C) {
        if (gp.is_read()) v = enable_[word];
        else if (side_effects) enable_[word] |= v;
    } else if (off >= 0x180 && off < 0x18C) {
        if (gp.is_read()) v = enable_[word];
        else if (side_effects) enable_[word] &= ~v;
    } else if (off >= 0x200 && off < 0x20C) {
        if (gp.is_read()) v = pending_[word];
    } else if (off >= 0x1000) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return false;
    }
    if (gp.is_read()) std::memcpy(gp.get_data_ptr(), &v, 4);
    if (side_effects && gp.is_write()) changed_.notify(sc_core::SC_ZERO_TIME);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return true;
}

void Gic::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) { access(gp, true); }
unsigned Gic::transport_dbg(tlm::tlm_generic_payload& gp) { return access(gp, false) ? 4 : 0; }

}  // namespace svp
