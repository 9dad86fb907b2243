#pragma once
// AXI interconnect: address decoding from a map, per-transaction latency in
// its clock's cycles, and one shared data path of `data_bytes` per cycle
// that the masters contend for (bursts served first-come first-served, so
// masters that are active together share it burst by burst). Used as the
// SmartConnect in front of S_AXI_HP0 (PL masters -> DDR) and as the
// M_AXI_GP0 AXI-Lite decoder (CPU -> IP registers). An address that no slave
// decodes gets DECERR (TLM_ADDRESS_ERROR_RESPONSE).
#include <cstdint>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include "svp/vp/axi.h"
#include "svp/vp/clock.h"
#include "svp/vp/link.h"

namespace svp {

struct AddressRange {
    std::string name;
    uint64_t base = 0, size = 0;
    int port = 0;          // initiator-socket index it is routed to
    bool translate = true; // forward addr - base (slave sees offsets), else the address as is
    bool contains(uint64_t a, uint64_t len) const { return a >= base && a - base + len <= size; }
};

struct InterconnectTiming {
    double latency_cycles = 12;  // request + response pipeline through the interconnect
    double data_bytes = 8;       // data path width per cycle (HP0: 64 bit)
};

class Interconnect : public sc_core::sc_module {
  public:
    tlm_utils::multi_passthrough_target_socket<Interconnect> s_axi;    // from masters
    tlm_utils::multi_passthrough_initiator_socket<Interconnect> m_axi; // to slaves

    Interconnect(sc_core::sc_module_name name, const Clock& clock, const InterconnectTiming& timing);

    // VCML's bus.bind(socket, range): a slave is reached by its address
    // range, never by the order of binding. Throws svp::Error when the range
    // overlaps one already mapped.
    template <typename Target>
    void bind(Target& target, AddressRange range) {
        range.port = targets_;
        map(range);
        m_axi.bind(target);
        ++targets_;
    }
    // A master on the slave side; returns its index in the statistics.
    template <typename Initiator>
    int attach(Initiator& master, const std::string& name) {
        master.bind(s_axi);
        name_master(masters_, name);
        return masters_++;
    }
    // (low level: a range for an already bound initiator-socket index)
    void map(const AddressRange& range);
    const std::vector<AddressRange>& address_map() const { return map_; }
    void name_master(int index, const std::string& name);
    const PortStats& master_stats(int i) const { return stats_.at(i); }
    const std::string& master_name(int i) const { return master_names_.at(i); }
    size_t masters() const { return stats_.size(); }
    const sc_core::sc_time& link_busy() const { return link_.busy(); }
    double data_bytes() const { return timing_.data_bytes; }

  private:
    void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
    const AddressRange* decode(uint64_t addr, uint64_t len) const;
    void grow(int id);

    const Clock& clock_;
    InterconnectTiming timing_;
    std::vector<AddressRange> map_;
    SharedLink link_;
    std::vector<PortStats> stats_;
    std::vector<std::string> master_names_;
    int targets_ = 0, masters_ = 0;
};

}  // namespace svp
