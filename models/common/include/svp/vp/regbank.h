#pragma once
// Declarative memory-mapped registers, one idiom for every register slave
// (after VCML's reg<> members and QEMU's RegisterAccessInfo tables): each
// register is a member declared with its name, offset, reset value, access
// rule and write mask, plus optional handlers; the bank decodes AXI-Lite
// accesses (single aligned 32-bit words, else SLVERR; an offset beyond the
// slot DECERR) and applies the rule, so a model only says what is special.
//
// Access rules (per register, on the bits of its mask; bits outside the
// mask read as stored and ignore writes):
//   RW   read/write
//   RO   read-only: writes ignored (hardware sets the value)
//   WO   write-only: reads return 0
//   COR  clear on read (the bits read are cleared after the read)
//   W1C  write 1 to clear
//   W1S  write 1 to set (writing 0 leaves the bit: ap_start)
//   TOW  toggle on write (write 1 flips the bit: HLS IP_ISR)
// A register may combine rules on different bits (HLS CTRL: ap_start W1S,
// ap_done/ap_ready COR, ap_idle RO, auto_restart RW) with the .with() call.
// Debug accesses (transport_dbg) read and write without side effects.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>
#include "svp/vp/regs.h"

namespace svp {

enum class Access { RW, RO, WO, COR, W1C, W1S, TOW };

class RegisterBank;

class Register {
  public:
    Register(RegisterBank& bank, std::string name, uint32_t offset, uint32_t reset, Access access, uint32_t mask = ~0u);
    Register(const Register&) = delete;
    Register& operator=(const Register&) = delete;

    // Another rule on some bits (they leave the rule they had).
    Register& with(Access access, uint32_t bits);
    // Computed reads (e.g. a status word assembled from the model's state):
    // the returned value is what the bus sees.
    Register& on_read(std::function<uint32_t()> f) {
        read_fn_ = std::move(f);
        return *this;
    }
    // After a bus write took effect: (value before, value after, data written).
    Register& on_write(std::function<void(uint32_t, uint32_t, uint32_t)> f) {
        write_fn_ = std::move(f);
        return *this;
    }
    // After a bus read with side effects (e.g. COR bits just cleared).
    Register& after_read(std::function<void(uint32_t)> f) {
        after_read_fn_ = std::move(f);
        return *this;
    }

    // Hardware side: the model's own view, no access rule applies.
    uint32_t get() const { return value_; }
    operator uint32_t() const { return value_; }  // (as VCML's reg<>: reads like its value)
    void set(uint32_t v) { value_ = v; }
    void set_bits(uint32_t b) { value_ |= b; }
    void clear_bits(uint32_t b) { value_ &= ~b; }
    bool bit(int n) const { return (value_ >> n) & 1u; }
    void reset() { value_ = reset_; }

    const std::string& name() const { return name_; }
    uint32_t offset() const { return offset_; }
    uint32_t reset_value() const { return reset_; }

    // Bus side.
    uint32_t bus_read(bool side_effects);
    void bus_write(uint32_t data, bool side_effects);

  private:
    uint32_t& mask_of(Access a);
    std::string name_;
    uint32_t offset_, reset_, value_;
    // bits under each rule (RW is what no other rule claims, within the mask)
    uint32_t rw_ = 0, ro_ = 0, wo_ = 0, cor_ = 0, w1c_ = 0, w1s_ = 0, tow_ = 0;
    std::function<uint32_t()> read_fn_;
    std::function<void(uint32_t, uint32_t, uint32_t)> write_fn_;
    std::function<void(uint32_t)> after_read_fn_;
};

class RegisterBank {
  public:
    // span: bytes the slave decodes (its address-map slot); offsets inside it
    // with no register read 0 and ignore writes (as the generated HLS slave
    // and our IPs do), offsets outside get DECERR.
    explicit RegisterBank(std::string owner, uint64_t span) : owner_(std::move(owner)), span_(span) {}
    RegisterBank(const RegisterBank&) = delete;
    RegisterBank& operator=(const RegisterBank&) = delete;

    // A device's AXI-Lite slave port, answered by the bank: serve(socket) in the
    // device's constructor registers b_transport (access with side effects) and
    // transport_dbg (debug), so no device forwards its bus calls by hand (issue 22 item 6).
    using Socket = tlm_utils::simple_target_socket<RegisterBank>;
    void serve(Socket& socket) {
        socket.register_b_transport(this, &RegisterBank::b_transport);
        socket.register_transport_dbg(this, &RegisterBank::transport_dbg);
    }

    // One AXI-Lite transaction (b_transport: side effects; transport_dbg:
    // none), answered as svp/vp/regs.h says (ignore command, bursts,
    // streaming, byte enables); true for an OK response.
    bool access(tlm::tlm_generic_payload& gp, bool side_effects);
    // A debug access (transport_dbg): no side effects; the bytes it moved.
    unsigned debug(tlm::tlm_generic_payload& gp);
    Register* find(uint32_t offset) const;
    const std::vector<Register*>& registers() const { return regs_; }
    void reset();
    uint64_t span() const { return span_; }

  private:
    friend class Register;
    void add(Register* r);
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) { access(gp, true); }
    unsigned transport_dbg(tlm::tlm_generic_payload& gp) { return debug(gp); }
    std::string owner_;
    uint64_t span_;
    std::vector<Register*> regs_;
};

}  // namespace svp
