#include "intc/gic.h"

#include <cstring>
#include "svp/vp/regs.h"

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
    return reg_access(gp, [&](uint64_t off, bool write, uint32_t& v) {
        const int word = int((off & 0x7F) / 4);
        if (off >= 0x100 && off < 0x10C) {  // ICDISER
            if (!write)
                v = enable_[word];
            else if (side_effects)
                enable_[word] |= v;
        } else if (off >= 0x180 && off < 0x18C) {  // ICDICER
            if (!write)
                v = enable_[word];
            else if (side_effects)
                enable_[word] &= ~v;
        } else if (off >= 0x200 && off < 0x20C) {  // ICDISPR
            if (!write) v = pending_[word];
        } else if (off >= 0x1000) {
            return false;
        }
        if (side_effects && write) changed_.notify(sc_core::SC_ZERO_TIME);
        return true;
    });
}

void Gic::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) { access(gp, true); }
unsigned Gic::transport_dbg(tlm::tlm_generic_payload& gp) { return access(gp, false) ? 4 : 0; }

}  // namespace svp
