#include "cpu/arm_cpu.h"

#include <cstring>
#include "svp/vp/axi.h"
#include "bsp/bsp.h"

namespace svp {

using sc_core::sc_time;
using sc_core::SC_NS;

const ParamTable<CpuTiming>& CpuTiming::params() {
    using T = CpuTiming;
    static const ParamTable<T> t{{
        param::real("ps.cpu_mhz", &T::cpu_mhz, 50, 2000, "ARM clock (Zedboard 667, PYNQ-Z1 650)"),
        param::real("ps.gp_read_ns", &T::gp_read_ns, 0, 10000, "CPU register read over M_AXI_GP0 (published ~200 ns)"),
        param::real("ps.gp_write_ns", &T::gp_write_ns, 0, 10000, "CPU posted register write (published ~60 ns)"),
    }};
    return t;
}

namespace {
ArmCpu* g_cpu = nullptr;  // the CPU whose thread runs the firmware
}

ArmCpu* ArmCpu::current() { return g_cpu; }

ArmCpu::ArmCpu(sc_core::sc_module_name name, const Clock& clock, const CpuTiming& timing)
    : sc_module(name), m_axi("m_axi"), irq("irq"), clock_(clock), timing_(timing) {
    SC_HAS_PROCESS(ArmCpu);
    SC_THREAD(run);
}

void ArmCpu::run() {
    g_cpu = this;
    exit_code_ = firmware_ ? firmware_() : 0;
    finished_ = true;
    finished_event_.notify(sc_core::SC_ZERO_TIME);
}

void ArmCpu::access(tlm::tlm_command cmd, uint64_t addr, void* data, size_t len, sc_time& delay) {
    axi_transport(m_axi, name(), cmd, addr, data, uint32_t(len), delay);
}

uint32_t ArmCpu::read32(uint64_t addr) {
    uint32_t v = 0;
    sc_time d = sc_core::SC_ZERO_TIME;
    access(tlm::TLM_READ_COMMAND, addr, &v, 4, d);
    d += sc_time(is_gp(addr) ? timing_.gp_read_ns : timing_.ps_reg_ns, SC_NS);
    trace_.push_back({sc_core::sc_time_stamp(), false, addr, v});
    active_ += d;
    wait(d);
    return v;
}

void ArmCpu::write32(uint64_t addr, uint32_t v) {
    sc_time d = sc_core::SC_ZERO_TIME;
    trace_.push_back({sc_core::sc_time_stamp(), true, addr, v});
    access(tlm::TLM_WRITE_COMMAND, addr, &v, 4, d);
    d += sc_time(is_gp(addr) ? timing_.gp_write_ns : timing_.ps_reg_ns, SC_NS);
    active_ += d;
    wait(d);
}

void ArmCpu::mem_write(uint64_t dst, const void* src, size_t len) {
    // in bursts of 64 KiB, as a memcpy streams through the L2 and the DDR port
    const uint8_t* p = static_cast<const uint8_t*>(src);
    sc_time d = sc_core::SC_ZERO_TIME;
    for (size_t off = 0; off < len; off += 65536) {
        const size_t n = std::min<size_t>(65536, len - off);
        access(tlm::TLM_WRITE_COMMAND, dst + off, const_cast<uint8_t*>(p + off), n, d);
    }
    active_ += d;
    wait(d);
}

void ArmCpu::mem_read(void* dst, uint64_t src, size_t len) {
    uint8_t* p = static_cast<uint8_t*>(dst);
    sc_time d = sc_core::SC_ZERO_TIME;
    for (size_t off = 0; off < len; off += 65536) {
        const size_t n = std::min<size_t>(65536, len - off);
        access(tlm::TLM_READ_COMMAND, src + off, p + off, n, d);
    }
    active_ += d;
    wait(d);
}

void ArmCpu::sleep_us(double us) { wait(sc_time(us, sc_core::SC_US)); }

uint64_t ArmCpu::time_us() const { return uint64_t(sc_core::sc_time_stamp().to_seconds() * 1e6); }

void ArmCpu::irq_enable(int id) {
    write32(xscugic_hw::DIST_BASEADDR + xscugic_hw::ENABLE_SET_OFFSET + 4 * (id / 32), 1u << (id % 32));
}

void ArmCpu::wait_for_interrupt() {
    if (!irq.read()) wait(irq.posedge_event());
    wait(sc_time(timing_.wfi_wake_ns, SC_NS));
}

bool ArmCpu::read_file(const std::string& name, std::vector<uint8_t>& data) const {
    auto it = files_.find(name);
    if (it == files_.end()) return false;
    data = it->second;
    return true;
}

}  // namespace svp

// ---- sw/bsp/bsp.h on the virtual platform ----
using svp::ArmCpu;
uint32_t Xil_In32(uintptr_t a) { return ArmCpu::current()->read32(a); }
void Xil_Out32(uintptr_t a, uint32_t v) { ArmCpu::current()->write32(a, v); }
void Xil_MemWrite(uintptr_t dst, const void* src, size_t len) { ArmCpu::current()->mem_write(dst, src, len); }
void Xil_MemRead(void* dst, uintptr_t src, size_t len) { ArmCpu::current()->mem_read(dst, src, len); }
void Xil_DCacheFlushRange(uintptr_t, size_t) {}  // the model has no CPU cache
int bsp_usleep(unsigned long us) {
    ArmCpu::current()->sleep_us(double(us));
    return 0;
}
uint64_t bsp_time_us() { return ArmCpu::current()->time_us(); }
void bsp_irq_enable(int id) { ArmCpu::current()->irq_enable(id); }
void bsp_wait_for_interrupt() { ArmCpu::current()->wait_for_interrupt(); }
bool bsp_read_file(const std::string& name, std::vector<uint8_t>& data) {
    return ArmCpu::current()->read_file(name, data);
}
