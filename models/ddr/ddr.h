#pragma once
// DDR controller and memory (Zynq PS DDRC + DDR3): 512 MiB of storage behind
// the controller's four 64-bit AXI ports (UG585 ch. 10: port 0 the L2 cache
// (CPUs, ACP), port 1 S_AXI_HP0/HP1 through the memory switch, port 2
// HP2/HP3, port 3 the central interconnect), one shared DDR data bus.
// Each interface (a target socket: S_AXI_HP0, the CPU's L2 path, ...) is
// tagged with its DDRC port; a DDRC port that more than one interface uses
// has its own command/data path (64 bit at ddr.port_mhz) that they contend
// for before the DDR bus. Timing = access latency + data time at peak
// bandwidth x efficiency of the access pattern, with contention on the
// shared resources (first come, first served: the DDRC's priority
// arbitration is not modelled).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>
#include "svp/golden/params.h"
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
    double port_mhz = 355.556;       // DDRC AXI port clock (DDR_2X, 2/3 of DDR_3X 533 MHz on the Zedboard), 64-bit ports
    double peak_bytes_per_s() const { return bus_bits / 8.0 * mt_per_s * 1e6; }
    // Bytes one DDR burst moves (BL8): what a single small access costs on the bus.
    double min_access_bytes() const { return bus_bits / 8.0 * 8.0; }
    static const ParamTable<DdrTiming>& params();  // keys ddr.*
};

class Ddr : public sc_core::sc_module {
  public:
    static constexpr uint64_t kSize = 512ull << 20;

    // One target socket per interface (S_AXI_HP0 ..., L2 for the CPU, central for the PS masters).
    std::vector<std::unique_ptr<tlm_utils::simple_target_socket_tagged<Ddr>>> ports;

    // ddrc_ports: the DDRC port (0..3) of each interface (default: each its own, no port contention)
    // backing: a host file the storage is mapped from, shared (the remote
    // CPU port's DDR, which the external program maps too, as PYNQ maps its
    // contiguous buffers from /dev/mem); empty = private anonymous memory.
    Ddr(sc_core::sc_module_name name, const DdrTiming& timing, const std::vector<std::string>& port_names,
        uint64_t base = 0, std::vector<int> ddrc_ports = {}, const std::string& backing = "");
    ~Ddr() override;

    uint8_t* data() { return mem_; }
    uint64_t base() const { return base_; }
    uint64_t size() const { return kSize; }
    const PortStats& port_stats(size_t i) const { return stats_[i]; }
    const std::string& port_name(size_t i) const { return names_[i]; }
    const sc_core::sc_time& bus_busy() const { return bus_.busy(); }
    int ddrc_port(size_t i) const { return ddrc_[i]; }
    // busy time of a DDRC port's path (zero for a port that only one interface uses)
    const sc_core::sc_time& ddrc_port_busy(int p) const { return port_link_[p].busy(); }
    bool ddrc_port_shared(int p) const { return shared_[p]; }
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
    SharedLink port_link_[4];
    bool shared_[4] = {false, false, false, false};
    std::vector<int> ddrc_;
    std::vector<PortStats> stats_;
    std::vector<std::string> names_;
};

}  // namespace svp
