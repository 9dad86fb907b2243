#pragma once
// AXI view of a TLM-2.0 generic payload: how the bytes of one transaction
// move on the bus. Interconnect and DDR read it to price the transaction;
// without it a transaction is one sequential burst.
#include <cstdint>
#include <cstdio>
#include <string>
#include <systemc>
#include <tlm>
#include "svp/vp/tlm_check.h"

namespace svp {

// An address as every bus message, the report's hazards and the remote port
// print it: 0x%08llx, lower case (key values are param::hex's, upper case).
inline std::string addr_hex(uint64_t a) {
    char b[24];
    std::snprintf(b, sizeof b, "0x%08llx", (unsigned long long)a);
    return b;
}

enum class AxiPattern {
    burst,      // INCR bursts of consecutive beats (DMA, line fetch)
    dependent,  // single beats, each issued after the previous returned (HLS scalar reads in a loop)
    posted,     // single-beat writes the master does not wait for
    random,     // independent single beats, pipelined (outstanding), scattered addresses
};

struct AxiExt : tlm::tlm_extension<AxiExt> {
    AxiPattern pattern = AxiPattern::burst;
    uint32_t beats = 0;       // single-beat patterns: number of beats (0 = length / beat_bytes)
    uint32_t beat_bytes = 0;  // bytes per beat used (0 = bus width)
    int master = -1;          // set by the interconnect: index of the requesting master
    const char* initiator = nullptr;  // the master's name (axi_transport), for the hazard tracker
    // random/posted: time the beats are spread over; dependent: compute time the
    // master spends between its beats (on top of the round trips)
    sc_core::sc_time spread = sc_core::SC_ZERO_TIME;
    // Data time of the slowest stage passed so far (interconnect data path).
    // Stages pipeline the beats, so the target adds max(its own, this) once
    // and clears it; an interconnect adds what its target did not consume.
    sc_core::sc_time data_time = sc_core::SC_ZERO_TIME;
    tlm::tlm_extension_base* clone() const override { return new AxiExt(*this); }
    void copy_from(const tlm::tlm_extension_base& e) override { *this = static_cast<const AxiExt&>(e); }
};

// Statistics of one AXI port (bytes and busy time), for the report.
struct PortStats {
    uint64_t read_bytes = 0, write_bytes = 0, transactions = 0;
    sc_core::sc_time busy = sc_core::SC_ZERO_TIME;
    void count(const tlm::tlm_generic_payload& gp, const sc_core::sc_time& occupied) {
        (gp.is_read() ? read_bytes : write_bytes) += gp.get_data_length();
        ++transactions;
        busy += occupied;
    }
};

// Text of a TLM response for error messages.
inline const char* response_name(tlm::tlm_response_status s) {
    switch (s) {
        case tlm::TLM_OK_RESPONSE: return "OKAY";
        case tlm::TLM_ADDRESS_ERROR_RESPONSE: return "DECERR (no slave at this address)";
        case tlm::TLM_GENERIC_ERROR_RESPONSE: return "SLVERR";
        case tlm::TLM_COMMAND_ERROR_RESPONSE: return "SLVERR (command not supported)";
        case tlm::TLM_BURST_ERROR_RESPONSE: return "SLVERR (burst)";
        case tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE: return "SLVERR (byte enable)";
        default: return "incomplete";
    }
}

// Sets an extension on a payload for one scope and clears it on every way
// out, a return or an exception from b_transport. The extension lives on the
// caller's stack and the payload has no memory manager: an extension still
// set when the payload is destroyed would be freed by it (the generic
// payload's memory management: ~tlm_generic_payload calls free(), i.e.
// delete, on each extension), a delete of a stack object ("double free or
// corruption").
template <typename Ext>
class ScopedExtension {
  public:
    ScopedExtension(tlm::tlm_generic_payload& gp, Ext& ext) : gp_(gp), ext_(ext) { gp_.set_extension(&ext_); }
    ~ScopedExtension() { gp_.clear_extension(&ext_); }
    ScopedExtension(const ScopedExtension&) = delete;
    ScopedExtension& operator=(const ScopedExtension&) = delete;

  private:
    tlm::tlm_generic_payload& gp_;
    Ext& ext_;
};

// One blocking AXI transaction from `initiator` through `socket`; an error
// response is reported with SC_REPORT_ERROR naming the initiator and the
// address, which stops the run (no AXI error passes silently). An exception
// from the target propagates to the caller, the payload left clean.
template <typename Socket>
void axi_transport(Socket& socket, const std::string& initiator, tlm::tlm_command cmd, uint64_t addr,
                   void* data, uint32_t len, sc_core::sc_time& delay, AxiPattern pattern = AxiPattern::burst,
                   uint32_t beats = 0, uint32_t beat_bytes = 0,
                   const sc_core::sc_time& spread = sc_core::SC_ZERO_TIME) {
    tlm::tlm_generic_payload gp;
    AxiExt ext;
    ext.pattern = pattern;
    ext.beats = beats;
    ext.beat_bytes = beat_bytes;
    ext.spread = spread;
    ext.initiator = initiator.c_str();
    gp.set_command(cmd);
    gp.set_address(addr);
    gp.set_data_ptr(static_cast<unsigned char*>(data));
    gp.set_data_length(len);
    gp.set_streaming_width(len);
    gp.set_byte_enable_ptr(nullptr);
    gp.set_dmi_allowed(false);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    {
        const ScopedExtension<AxiExt> scoped(gp, ext);  // (declared after gp and ext: gone before them)
        fw_b_transport(socket, gp, delay);
    }
    if (gp.get_response_status() != tlm::TLM_OK_RESPONSE) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s: %s of %u bytes at 0x%08llx got %s", initiator.c_str(),
                      cmd == tlm::TLM_READ_COMMAND ? "read" : "write", len, (unsigned long long)addr,
                      response_name(gp.get_response_status()));
        SC_REPORT_ERROR("svp/axi", buf);
    }
}

}  // namespace svp
