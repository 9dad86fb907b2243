#pragma once
// One AXI-Lite access to a block of 32-bit registers: single aligned words
// only (else SLVERR), and `handler(offset, write, value)` returns false where
// no register decodes (DECERR). For reads the handler fills `value`.
#include <cstdint>
#include <cstring>
#include <tlm>

namespace svp {

template <typename Handler>
bool reg_access(tlm::tlm_generic_payload& gp, Handler&& handler) {
    const uint64_t off = gp.get_address();
    if (gp.get_data_length() != 4 || (off & 3)) {
        gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
        return false;
    }
    uint32_t v = 0;
    const bool write = gp.is_write();
    if (write) std::memcpy(&v, gp.get_data_ptr(), 4);
    if (!handler(off, write, v)) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return false;
    }
    if (!write) std::memcpy(gp.get_data_ptr(), &v, 4);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return true;
}

}  // namespace svp
