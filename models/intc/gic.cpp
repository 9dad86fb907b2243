#include "intc/gic.h"

#include <cstring>
#include <string>

namespace svp {

using namespace xscugic_hw;

Gic::Gic(sc_core::sc_module_name name) : sc_module(name), s_axi("s_axi"), nirq("nirq"), bank_(std::string(this->name()), SPAN) {
    bank_.serve(s_axi);
    // A write to any distributor register re-evaluates nIRQ (a delta later).
    auto changed = [this] { changed_.notify(sc_core::SC_ZERO_TIME); };
    for (int w = 0; w < kIds / 32; ++w) {
        const std::string n = std::to_string(w);
        set_enable_.push_back(std::make_unique<Register>(bank_, "ICDISER" + n, ENABLE_SET_OFFSET + 4 * w, 0, Access::W1S));
        Register& set = *set_enable_.back();
        set.on_write([changed](uint32_t, uint32_t, uint32_t) { changed(); });
        // one set of enable bits, seen through both registers
        clear_enable_.push_back(std::make_unique<Register>(bank_, "ICDICER" + n, DISABLE_OFFSET + 4 * w, 0, Access::W1C));
        clear_enable_.back()->on_read([&set] { return set.get(); }).on_write([&set, changed](uint32_t, uint32_t, uint32_t data) {
            set.clear_bits(data);
            changed();
        });
        pending_reg_.push_back(std::make_unique<Register>(bank_, "ICDISPR" + n, PENDING_SET_OFFSET + 4 * w, 0, Access::RO));
        pending_reg_.back()->on_read([this, w] { return pending_[w]; }).on_write([changed](uint32_t, uint32_t, uint32_t) { changed(); });
    }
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

void Gic::connect(int id, sc_core::sc_in<bool>& port) {
    ports_.push_back({id, &port});
    sc_core::sc_spawn_options opt;
    opt.spawn_method();
    opt.set_sensitivity(&port.value_changed());
    opt.dont_initialize();
    sc_core::sc_spawn([this] { changed_.notify(); }, sc_core::sc_gen_unique_name("irq_edge"), &opt);
}

void Gic::update() {
    std::memset(pending_, 0, sizeof pending_);
    for (auto& [id, line] : lines_)
        if (line->read()) pending_[id / 32] |= 1u << (id % 32);
    for (auto& [id, port] : ports_)
        if (port->read()) pending_[id / 32] |= 1u << (id % 32);
    nirq.write(pending_enabled());
}

bool Gic::pending_enabled() const {
    for (int i = 0; i < kIds / 32; ++i)
        if (pending_[i] & set_enable_[size_t(i)]->get()) return true;
    return false;
}

}  // namespace svp
