#pragma once
// The ARM Cortex-A9 as a TLM initiator running the firmware in an SC_THREAD.
// It implements sw/bsp/bsp.h: register accesses over M_AXI_GP0 cost the
// published figures (read ~200 ns round trip, posted write ~60 ns), memory
// copies go to DDR through the PS port and are priced by the DDR model, WFI
// waits for its interrupt line (nIRQ from the GIC). The firmware cannot tell
// it is simulated.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include "drivers/xscugic_hw.h"
#include "svp/golden/params.h"
#include "svp/vp/clock.h"
#include "ps7/ps7_facts.h"

namespace svp {

struct CpuTiming {
    double cpu_mhz = 667;      // Cortex-A9 clock (Zedboard 667, PYNQ-Z1 650, ZC706 800)
    double gp_read_ns = 200;   // CPU register read over GP0 (published)
    double gp_write_ns = 60;   // posted write (published)
    double ps_reg_ns = 100;    // PS peripheral register access (estimate)
    double wfi_wake_ns = 500;  // interrupt entry to the code after WFI (estimate)
    uint64_t gp_base = ps7::kGpBase[0], gp_size = 2 * ps7::kGpSize;  // M_AXI_GP0 and GP1 (ps7/ps7_facts.h)
    static const ParamTable<CpuTiming>& params();  // keys ps.* (arm_cpu.cpp)
};

// One register access the firmware made, for the regression traces.
struct RegAccess {
    sc_core::sc_time time;
    bool write;
    uint64_t addr;
    uint32_t value;
};

class ArmCpu : public sc_core::sc_module {
  public:
    tlm_utils::simple_initiator_socket<ArmCpu> m_axi;
    sc_core::sc_in<bool> irq;  // nIRQ (level, from the GIC)

    ArmCpu(sc_core::sc_module_name name, const Clock& clock, const CpuTiming& timing);

    void set_firmware(std::function<int()> entry) { firmware_ = std::move(entry); }
    void add_file(const std::string& name, std::vector<uint8_t> data) { files_[name] = std::move(data); }
    int exit_code() const { return exit_code_; }
    bool finished() const { return finished_; }
    const sc_core::sc_event& finished_event() const { return finished_event_; }
    const std::vector<RegAccess>& register_trace() const { return trace_; }
    sc_core::sc_time active_time() const { return active_; }  // not in WFI/sleep

    // bsp.h implementation
    uint32_t read32(uint64_t addr);
    void write32(uint64_t addr, uint32_t v);
    void mem_write(uint64_t dst, const void* src, size_t len);
    void mem_read(void* dst, uint64_t src, size_t len);
    void sleep_us(double us);
    uint64_t time_us() const;
    void irq_enable(int id);
    void wait_for_interrupt();
    bool read_file(const std::string& name, std::vector<uint8_t>& data) const;

    static ArmCpu* current();

  private:
    void run();
    void access(tlm::tlm_command cmd, uint64_t addr, void* data, size_t len, sc_core::sc_time& delay);
    bool is_gp(uint64_t a) const { return a >= timing_.gp_base && a - timing_.gp_base < timing_.gp_size; }

    const Clock& clock_;
    CpuTiming timing_;
    std::function<int()> firmware_;
    std::map<std::string, std::vector<uint8_t>> files_;
    std::vector<RegAccess> trace_;
    int exit_code_ = 0;
    bool finished_ = false;
    sc_core::sc_event finished_event_;
    sc_core::sc_time active_;
};

}  // namespace svp
