// The register bank against hand-worked expectations, one access rule at a
// time (no SystemC simulation needed: the bank is plain TLM-2.0 payloads).
// Mutations checked to fail while writing these: TOW made W1C (Tow test),
// COR not clearing (Cor test), W1S writing through zeros (W1s test), holes
// returning DECERR (Holes test), debug reads clearing COR bits (Debug test).
#include <gtest/gtest.h>
#include "svp/golden/error.h"
#include "svp/vp/regbank.h"

namespace {

using svp::Access;
using svp::Register;
using svp::RegisterBank;

// A single-word (or `len`-byte) access to `addr`, on `v`, not yet answered.
void fill(tlm::tlm_generic_payload& gp, bool write, uint64_t addr, uint32_t& v, unsigned len = 4) {
    gp.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    gp.set_address(addr);
    gp.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
    gp.set_data_length(len);
    gp.set_streaming_width(len);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
}

tlm::tlm_response_status access(RegisterBank& b, bool write, uint64_t addr, uint32_t& v, bool side_effects = true,
                                unsigned len = 4) {
    tlm::tlm_generic_payload gp;
    fill(gp, write, addr, v, len);
    b.access(gp, side_effects);
    return gp.get_response_status();
}
uint32_t rd(RegisterBank& b, uint64_t a, bool side_effects = true) {
    uint32_t v = 0xDEADBEEF;
    EXPECT_EQ(access(b, false, a, v, side_effects), tlm::TLM_OK_RESPONSE);
    return v;
}
void wr(RegisterBank& b, uint64_t a, uint32_t v) { EXPECT_EQ(access(b, true, a, v), tlm::TLM_OK_RESPONSE); }

TEST(RegisterBank, RwWithMaskAndReset) {
    RegisterBank b("t", 0x100);
    Register r(b, "R", 0x10, 0x5, Access::RW, 0xFF);
    EXPECT_EQ(rd(b, 0x10), 0x5u);  // reset value
    wr(b, 0x10, 0xABCD);
    EXPECT_EQ(rd(b, 0x10), 0xCDu);  // bits outside the mask keep their value (0)
    r.set(0x1234);
    b.reset();
    EXPECT_EQ(r.get(), 0x5u);
}

TEST(RegisterBank, RoIgnoresWritesWoReadsZero) {
    RegisterBank b("t", 0x100);
    Register ro(b, "RO", 0x0, 7, Access::RO);
    Register wo(b, "WO", 0x4, 0, Access::WO);
    wr(b, 0x0, 0xFFFF);
    EXPECT_EQ(rd(b, 0x0), 7u);
    ro.set(9);  // the hardware side sets it
    EXPECT_EQ(rd(b, 0x0), 9u);
    wr(b, 0x4, 0x42);
    EXPECT_EQ(wo.get(), 0x42u);
    EXPECT_EQ(rd(b, 0x4), 0u);
}

TEST(RegisterBank, Cor) {
    RegisterBank b("t", 0x100);
    Register r(b, "R", 0x0, 0, Access::COR, 0x3);
    r.set(0x7);
    EXPECT_EQ(rd(b, 0x0), 0x7u);  // reads what is set...
    EXPECT_EQ(r.get(), 0x4u);      // ...and clears the COR bits it read (bit 2 is not COR)
    EXPECT_EQ(rd(b, 0x0), 0x4u);
}

TEST(RegisterBank, W1c) {
    RegisterBank b("t", 0x100);
    Register r(b, "R", 0x0, 0xF, Access::W1C);
    wr(b, 0x0, 0x5);
    EXPECT_EQ(rd(b, 0x0), 0xAu);
    wr(b, 0x0, 0x0);
    EXPECT_EQ(rd(b, 0x0), 0xAu);
}

TEST(RegisterBank, W1s) {
    RegisterBank b("t", 0x100);
    Register r(b, "R", 0x0, 0x0, Access::W1S);
    wr(b, 0x0, 0x1);
    wr(b, 0x0, 0x2);
    EXPECT_EQ(rd(b, 0x0), 0x3u);  // writing 0 to a bit leaves it set
    r.clear_bits(1);               // (the hardware clears it, ap_start at ap_done)
    EXPECT_EQ(rd(b, 0x0), 0x2u);
}

TEST(RegisterBank, Tow) {
    RegisterBank b("t", 0x100);
    Register r(b, "R", 0x0, 0x1, Access::TOW, 0x3);
    wr(b, 0x0, 0x1);
    EXPECT_EQ(rd(b, 0x0), 0x0u);  // toggled off
    wr(b, 0x0, 0x3);
    EXPECT_EQ(rd(b, 0x0), 0x3u);  // both toggled on
    wr(b, 0x0, 0x4);
    EXPECT_EQ(rd(b, 0x0), 0x3u);  // outside the mask: no effect
}

TEST(RegisterBank, MixedRulesLikeHlsCtrl) {
    RegisterBank b("t", 0x10000);
    Register ctrl(b, "CTRL", 0x0, 0x4, Access::RO);
    ctrl.with(Access::W1S, 0x1).with(Access::COR, 0x2 | 0x8).with(Access::RW, 0x80);
    wr(b, 0x0, 0x81 | 0x4 | 0x2);       // ap_start, auto_restart; idle (RO) and done (COR) ignored
    EXPECT_EQ(rd(b, 0x0), 0x85u);
    ctrl.set_bits(0x2 | 0x8);           // ap_done, ap_ready from the core
    EXPECT_EQ(rd(b, 0x0), 0x8Fu);
    EXPECT_EQ(rd(b, 0x0), 0x85u);       // cleared by the read
    wr(b, 0x0, 0x0);                    // auto_restart off, ap_start stays
    EXPECT_EQ(rd(b, 0x0), 0x05u);
}

TEST(RegisterBank, HandlersAndComputedReads) {
    RegisterBank b("t", 0x100);
    int writes = 0, reads = 0;
    uint32_t before = 0, after = 0, data = 0;
    Register r(b, "R", 0x0, 0x10, Access::RW);
    r.on_write([&](uint32_t o, uint32_t n, uint32_t d) {
        ++writes;
        before = o, after = n, data = d;
    });
    r.after_read([&](uint32_t) { ++reads; });
    Register s(b, "S", 0x4, 0, Access::RO);
    uint32_t status = 77;
    s.on_read([&] { return status; });
    wr(b, 0x0, 0x22);
    EXPECT_EQ(writes, 1);
    EXPECT_EQ(before, 0x10u);
    EXPECT_EQ(after, 0x22u);
    EXPECT_EQ(data, 0x22u);
    rd(b, 0x0);
    EXPECT_EQ(reads, 1);
    EXPECT_EQ(rd(b, 0x4), 77u);
    status = 78;
    EXPECT_EQ(rd(b, 0x4), 78u);
}

TEST(RegisterBank, DebugAccessesHaveNoSideEffects) {
    RegisterBank b("t", 0x100);
    Register r(b, "R", 0x0, 0, Access::COR);
    int writes = 0;
    r.on_write([&](uint32_t, uint32_t, uint32_t) { ++writes; });
    r.set(3);
    EXPECT_EQ(rd(b, 0x0, false), 3u);
    EXPECT_EQ(r.get(), 3u);  // a debug read does not clear
    uint32_t v = 0;
    EXPECT_EQ(access(b, true, 0x0, v, false), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(r.get(), 3u);
    EXPECT_EQ(writes, 0);
}

TEST(RegisterBank, HolesDecerrAndSlverr) {
    RegisterBank b("t", 0x1000);
    Register r(b, "R", 0x8, 0x1, Access::RW);
    uint32_t v = 0x55;
    EXPECT_EQ(access(b, true, 0x20, v), tlm::TLM_OK_RESPONSE);  // a hole: ignored
    EXPECT_EQ(rd(b, 0x20), 0u);                                  // and reads 0
    EXPECT_EQ(access(b, false, 0x1000, v), tlm::TLM_ADDRESS_ERROR_RESPONSE);  // outside the slot: DECERR
    EXPECT_EQ(access(b, false, 0x9, v), tlm::TLM_BURST_ERROR_RESPONSE);       // unaligned: SLVERR
    EXPECT_EQ(access(b, false, 0x8, v, true, 8), tlm::TLM_BURST_ERROR_RESPONSE);  // not one word
    EXPECT_EQ(r.get(), 1u);
}

// The base protocol's answers (svp/vp/regs.h; IEEE 1666-2011 14.13, 14.14,
// 14.17): an ignore command decodes only (a COR bit stays set, no handler
// runs), streaming is a burst error, byte enables are refused, nothing read
// or written; a streaming width of the data length or more is normal.
TEST(RegisterBank, IgnoreStreamingAndByteEnables) {
    RegisterBank b("t", 0x100);
    Register r(b, "CTRL", 0x0, 0x2, Access::COR);  // ap_done
    int reads = 0, writes = 0;
    r.after_read([&](uint32_t) { ++reads; });
    r.on_write([&](uint32_t, uint32_t, uint32_t) { ++writes; });
    const auto status = [&](tlm::tlm_command c, uint64_t a, unsigned sw, unsigned char* be) {
        uint32_t v = 0xFFFFFFFF;
        tlm::tlm_generic_payload gp;
        gp.set_command(c);
        gp.set_address(a);
        gp.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
        gp.set_data_length(4);
        gp.set_streaming_width(sw);
        gp.set_byte_enable_ptr(be);
        gp.set_byte_enable_length(be ? 4 : 0);
        gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        b.access(gp, true);
        EXPECT_EQ(v, 0xFFFFFFFFu);  // (nothing read into the data)
        return gp.get_response_status();
    };
    EXPECT_EQ(status(tlm::TLM_IGNORE_COMMAND, 0x0, 4, nullptr), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(status(tlm::TLM_IGNORE_COMMAND, 0x100, 4, nullptr), tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(status(tlm::TLM_READ_COMMAND, 0x0, 1, nullptr), tlm::TLM_BURST_ERROR_RESPONSE);
    EXPECT_EQ(status(tlm::TLM_WRITE_COMMAND, 0x0, 2, nullptr), tlm::TLM_BURST_ERROR_RESPONSE);
    unsigned char be[4] = {0xFF, 0xFF, 0, 0};
    EXPECT_EQ(status(tlm::TLM_READ_COMMAND, 0x0, 4, be), tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    EXPECT_EQ(status(tlm::TLM_WRITE_COMMAND, 0x0, 4, be), tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    EXPECT_EQ(r.get(), 0x2u);
    EXPECT_EQ(reads + writes, 0);
    uint32_t v = 0;
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_IGNORE_COMMAND);
    gp.set_address(0x0);
    gp.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
    gp.set_data_length(4);
    gp.set_streaming_width(4);
    EXPECT_EQ(b.debug(gp), 0u);  // a debug ignore moves no bytes
    EXPECT_EQ(access(b, false, 0x0, v, true, 4), tlm::TLM_OK_RESPONSE);  // streaming width = length: normal
    EXPECT_EQ(v, 0x2u);
    EXPECT_EQ(r.get(), 0u);  // the read cleared ap_done
}

TEST(RegisterBank, DeclarationErrors) {
    RegisterBank b("t", 0x100);
    Register r(b, "A", 0x0, 0, Access::RW);
    EXPECT_THROW(Register(b, "B", 0x0, 0, Access::RW), svp::Error);   // same offset
    EXPECT_THROW(Register(b, "C", 0x102, 0, Access::RW), svp::Error); // unaligned
    EXPECT_THROW(Register(b, "D", 0x100, 0, Access::RW), svp::Error); // outside the span
}

}  // namespace

// RegisterBank::serve: the device's socket is answered by the bank (b_transport
// with side effects, transport_dbg without), through a real binding and a
// simulation (in a child: SystemC elaborates once per process).
#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>
#include "tests/fork_child.h"

namespace {

struct ServedDevice : sc_core::sc_module {
    RegisterBank bank;
    Register isr;
    RegisterBank::Socket s_axi;
    explicit ServedDevice(sc_core::sc_module_name n)
        : sc_module(n), bank(std::string(name()), 0x100), isr(bank, "ISR", 0x8, 0, Access::COR), s_axi("s_axi") {
        bank.serve(s_axi);
    }
};

struct Master : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Master> m_axi{"m_axi"};
    ServedDevice* dev = nullptr;
    std::string log;
    SC_HAS_PROCESS(Master);
    explicit Master(sc_core::sc_module_name n) : sc_module(n) { SC_THREAD(run); }
    void run() {
        sc_core::sc_time t = sc_core::SC_ZERO_TIME;
        dev->isr.set(0x5);
        uint32_t v = 0;
        tlm::tlm_generic_payload p;
        fill(p, false, 0x8, v);
        const unsigned n = m_axi->transport_dbg(p);  // a debug read: no clearing
        log += "dbg " + std::to_string(n) + " " + std::to_string(v) + " isr " + std::to_string(dev->isr.get()) + ";";
        v = 0;
        fill(p, false, 0x8, v);
        m_axi->b_transport(p, t);  // the bus read: clear on read
        log += std::string(" bus ") + (p.is_response_ok() ? "ok " : "error ") + std::to_string(v) + " isr " +
               std::to_string(dev->isr.get()) + ";";
        fill(p, false, 0x100, v);
        m_axi->b_transport(p, t);  // outside its slot
        log += std::string(" outside ") + (p.get_response_status() == tlm::TLM_ADDRESS_ERROR_RESPONSE ? "DECERR" : "other");
    }
};

}  // namespace

TEST(RegisterBank, ServesTheDeviceSocket) {
    const auto out = svp::test::in_fork([] {
        ServedDevice dev("dev");
        Master m("cpu");
        m.dev = &dev;
        m.m_axi.bind(dev.s_axi);
        sc_core::sc_start();
        return m.log;
    });
    ASSERT_TRUE(out);
    EXPECT_EQ(*out, "dbg 4 5 isr 5; bus ok 5 isr 0; outside DECERR");
}
