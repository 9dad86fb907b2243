#pragma once
// DDR controller and memory (Zynq PS DDRC + DDR3): 512 MiB of storage behind
// several AXI ports (HP0 from the PL, the CPU/PS port), one shared data bus.
// Timing = access latency + data time at peak bandwidth x efficiency of the
// access pattern, with contention between ports on the shared bus.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>
#include "svp/vp/axi.h"
#include "svp/vp/link.h"

namespace svp {

struct DdrTiming {
    double bus_bits = 32;            // DQ width (Zedboard: 32; PYNQ-Z1: 16)
    double mt_per_s = 1066;          // transfers per second / 1e6 (DDR3-1066)
    double burst_efficiency = 0.90;  // long sequential bursts (published 75-97 % by pattern)
    double single_efficiency = 0.75; // scattered single accesses, row misses
    double read_latency_ns = 200;    // idle read, HP port to data (SPEC 8 published figures)
    double write_latency_ns = 80;    // write response
    double load_latency_ns = 0;      // extra read latency from other PS traffic (CPU load): 0 idle, up to ~650
    double peak_bytes_per_s() const { return bus_bits / 8.0 * mt_per_s * 1e6; }
    // Bytes one DDR burst moves (BL8): what a single small access costs on the bus.
    double min_access_bytes() const { return bus_bits / 8.0 * 8.0; }
};

class Ddr : public sc_core::sc_module {
  public:
    static constexpr uint64_t kSize = 512ull << 20;

    // One target socket per PS DDR port (S_AXI_HP0 for the PL, the PS port for the CPU and camera).
    std::vector<std::unique_ptr<tlm_utils::simple_target_socket_tagged<Ddr>>> ports;

    Ddr(sc_core::sc_module_name name, const DdrTiming& timing, const std::vector<std::string>& port_names,
        uint64_t base = 0);
    ~Ddr() override;

    uint8_t* data() { return mem_; }
    uint64_t base() const { return base_; }
    uint64_t size() const { return kSize; }
    const PortStats& port_stats(size_t i) const { return stats_[i]; }
    const std::string& port_name(size_t i) const { return names_[i]; }
    const sc_core::sc_time& bus_busy() const { return bus_.busy(); }
    const DdrTiming& timing() const { return timing_; }

  private:
    void b_transport(int port, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(int port, tlm::tlm_generic_payload& gp);
    bool get_direct_mem_ptr(int port, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    bool decode(tlm::tlm_generic_payload& gp, uint64_t& offset) const;

    DdrTiming timing_;
    uint64_t base_;
    uint8_t* mem_ = nullptr;
    SharedLink bus_;
    std::vector<PortStats> stats_;
    std::vector<std::string> names_;
};

}  // namespace svp
