#include "interconnect.h"

#include <cmath>
#include "svp/golden/error.h"
#include "svp/vp/timeline.h"
#include "svp/vp/traffic.h"

namespace svp {

// 16-beat pieces, at most 64 per transaction (a long transfer in coarser pieces)
static int pieces(uint32_t beats) { return int(std::min<uint32_t>(64, (beats + SharedLink::kSpreadBeats - 1) / SharedLink::kSpreadBeats)); }

using sc_core::sc_time;

Interconnect::Interconnect(sc_core::sc_module_name name, const Clock& clock, const InterconnectTiming& timing)
    : sc_module(name), s_axi("s_axi"), m_axi("m_axi"), clock_(clock), timing_(timing) {
    s_axi.register_b_transport(this, &Interconnect::b_transport);
    s_axi.register_transport_dbg(this, &Interconnect::transport_dbg);
}

void Interconnect::map(const AddressRange& r) {
    for (const AddressRange& o : map_)
        if (r.base < o.base + o.size && o.base < r.base + r.size) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "%s: %s [0x%08llx, +0x%llx) overlaps %s [0x%08llx, +0x%llx)", name(),
                          r.name.c_str(), (unsigned long long)r.base, (unsigned long long)r.size, o.name.c_str(),
                          (unsigned long long)o.base, (unsigned long long)o.size);
            throw Error(buf);
        }
    map_.push_back(r);
}

void Interconnect::grow(int id) {
    if (id >= int(stats_.size())) {
        stats_.resize(id + 1);
        master_names_.resize(id + 1);
    }
}

void Interconnect::name_master(int index, const std::string& n) {
    grow(index);
    master_names_[index] = n;
}

const AddressRange* Interconnect::decode(uint64_t addr, uint64_t len) const {
    for (const AddressRange& r : map_)
        if (r.contains(addr, len)) return &r;
    return nullptr;
}

void Interconnect::b_transport(int id, tlm::tlm_generic_payload& gp, sc_time& delay) {
    grow(id);
    const AddressRange* r = decode(gp.get_address(), gp.get_data_length());
    if (!r) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);  // DECERR
        return;
    }
    if (gp.get_command() == tlm::TLM_IGNORE_COMMAND) {
        // Moves no data (IEEE 1666-2011 14.17): decoded and passed on for
        // the target's answer, but not priced, counted or drawn.
        const uint64_t addr = gp.get_address();
        if (r->translate) gp.set_address(addr - r->base);
        fw_b_transport(m_axi, r->port, gp, delay);
        gp.set_address(addr);
        return;
    }
    AxiExt* ext = gp.get_extension<AxiExt>();
    const AxiPattern pattern = ext ? ext->pattern : AxiPattern::burst;
    if (ext) ext->master = id;
    const uint32_t len = gp.get_data_length();
    const double bus = timing_.data_bytes;
    uint32_t beats;
    if (pattern == AxiPattern::burst) beats = uint32_t(std::ceil(len / bus));
    else beats = ext && ext->beats ? ext->beats : std::max<uint32_t>(1, uint32_t(std::ceil(len / bus)));
    const sc_time occupy = clock_.cycles(beats);
    const sc_time now = sc_core::sc_time_stamp() + delay;
    const sc_time lat = clock_.cycles(timing_.latency_cycles);
    // the data time: added once, as the slowest pipelined stage (see AxiExt)
    sc_time data = sc_core::SC_ZERO_TIME;
    if (pattern == AxiPattern::burst) {
        delay += link_.book_spread(now, occupy, sc_core::SC_ZERO_TIME, pieces(beats), true) + lat;
        data = occupy;
    } else if (pattern == AxiPattern::dependent) {
        // one beat per round trip; the interconnect latency is paid per beat
        const sc_time span = lat * double(beats) + (ext ? ext->spread : sc_core::SC_ZERO_TIME);
        delay += link_.book_spread(now, occupy, span, pieces(beats)) + lat * double(beats);
    } else {
        const sc_time wait = link_.book_spread(now, occupy, ext ? ext->spread : sc_core::SC_ZERO_TIME, pieces(beats), true);
        if (pattern == AxiPattern::posted) delay += wait;  // only back-pressure
        else {
            delay += wait + lat;
            data = occupy;
        }
    }
    if (ext) ext->data_time = std::max(ext->data_time, data);
    else delay += data;
    stats_[id].count(gp, occupy);
    const uint64_t addr = gp.get_address();
    if (r->translate) gp.set_address(addr - r->base);
    fw_b_transport(m_axi, r->port, gp, delay);
    gp.set_address(addr);
    if (ext && ext->data_time != sc_core::SC_ZERO_TIME) {  // the slave did not account for it
        delay += ext->data_time;
        ext->data_time = sc_core::SC_ZERO_TIME;
    }
    if (auto* p = TrafficProbe::get()) p->moved(this, id, now, sc_core::sc_time_stamp() + delay - now, len);
    if (auto* t = Timeline::get(); t && t->want())  // the master's view: issue to response, downstream included
        t->span(basename(), master_names_[id].empty() ? "master " + std::to_string(id) : master_names_[id],
                gp.is_read() ? "read" : "write", now, sc_core::sc_time_stamp() + delay - now, addr, len);
}

unsigned Interconnect::transport_dbg(int, tlm::tlm_generic_payload& gp) {
    const AddressRange* r = decode(gp.get_address(), gp.get_data_length());
    if (!r) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return 0;
    }
    const uint64_t addr = gp.get_address();
    if (r->translate) gp.set_address(addr - r->base);
    const unsigned n = fw_transport_dbg(m_axi, r->port, gp);
    gp.set_address(addr);
    return n;
}

}  // namespace svp
