#include "ddr.h"

#include <algorithm>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include "svp/golden/error.h"
#include "svp/vp/hazard.h"
#include "svp/vp/timeline.h"
#include "svp/vp/traffic.h"

namespace svp {

// 16-beat pieces, at most 64 per transaction (a long transfer in coarser pieces)
static int pieces(uint32_t beats) { return int(std::min<uint32_t>(64, (beats + SharedLink::kSpreadBeats - 1) / SharedLink::kSpreadBeats)); }

using sc_core::sc_time;
using sc_core::SC_NS;

const ParamTable<DdrTiming>& DdrTiming::params() {
    using T = DdrTiming;
    static const ParamTable<T> t{{
        param::integer("ddr.bus_bits", &T::bus_bits, 16, 32,
                       "DDR DQ width: the Zynq-7000 PS DDR controller is 16 or 32 bit (UG585 ch. 10; Zedboard 32, PYNQ-Z1 16)",
                       {"16", "32"}),
        param::real("ddr.mt_s", &T::mt_per_s, 100, 4000, "DDR transfers per second / 1e6 (DDR3-1066)"),
        param::real("ddr.read_latency_ns", &T::read_latency_ns, 0, 100000, "idle read latency from an HP port"),
        param::real("ddr.write_latency_ns", &T::write_latency_ns, 0, 5000, "write response latency"),
        param::real("ddr.load_latency_ns", &T::load_latency_ns, 0, 5000,
                    "extra read latency from CPU load (up to ~650 => ~85 PL cycles)"),
        param::real("ddr.burst_efficiency", &T::burst_efficiency, 0.05, 1, "bus efficiency of long sequential bursts"),
        param::real("ddr.single_efficiency", &T::single_efficiency, 0.05, 1, "bus efficiency of scattered single accesses"),
        param::real("ddr.port_mhz", &T::port_mhz, 10, 1000,
                    "DDRC AXI port clock (64-bit ports; DDR_2X, 355.6 MHz on the Zedboard: an estimate from UG585's clock plan)"),
    }};
    return t;
}

Ddr::Ddr(sc_core::sc_module_name name, const DdrTiming& timing, const std::vector<std::string>& port_names,
         uint64_t base, std::vector<int> ddrc_ports, const std::string& backing)
    : sc_module(name), timing_(timing), base_(base), ddrc_(std::move(ddrc_ports)), stats_(port_names.size()),
      names_(port_names) {
    if (ddrc_.empty())  // every interface on a port of its own
        for (size_t i = 0; i < port_names.size(); ++i) ddrc_.push_back(int(i % 4));
    int users[4] = {0, 0, 0, 0};
    for (int p : ddrc_) ++users[p & 3];
    for (int p = 0; p < 4; ++p) shared_[p] = users[p] > 1;
    // Anonymous memory: the kernel hands out zero pages lazily, so 512 MiB costs
    // only what is touched; in 2 MiB pages where the kernel has them (madvise
    // mode), so the few MiB a run touches take a handful of page faults, not
    // thousands (each process of a sweep starts with a fresh DDR).
    void* m = MAP_FAILED;
    if (backing.empty()) {
        m = ::mmap(nullptr, kSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (m == MAP_FAILED) SC_REPORT_FATAL("svp/ddr", "cannot allocate 512 MiB of DDR storage");
        ::madvise(m, kSize, MADV_HUGEPAGE);  // a hint: without it, 4 KiB pages
    } else {
        // The client made it, sparse, of exactly the DDR's size: nothing else
        // is taken (a file of another size is not resized, so a wrong path
        // never changes the file it names).
        const int fd = ::open(backing.c_str(), O_RDWR | O_CLOEXEC);
        struct stat st {};
        if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || uint64_t(st.st_size) != kSize) {
            if (fd >= 0) ::close(fd);
            throw Error(backing + ": not a DDR storage file (a regular file of exactly 512 MiB, as the remote-port "
                                  "client creates it)");
        }
        m = ::mmap(nullptr, kSize, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_NORESERVE, fd, 0);
        ::close(fd);  // the mapping stays
        if (m == MAP_FAILED) throw Error(backing + ": cannot map the DDR's 512 MiB shared storage (" + std::strerror(errno) + ")");
    }
    mem_ = static_cast<uint8_t*>(m);
    for (size_t i = 0; i < port_names.size(); ++i) {
        auto s = std::make_unique<tlm_utils::simple_target_socket_tagged<Ddr>>(port_names[i].c_str());
        s->register_b_transport(this, &Ddr::b_transport, int(i));
        s->register_transport_dbg(this, &Ddr::transport_dbg, int(i));
        s->register_get_direct_mem_ptr(this, &Ddr::get_direct_mem_ptr, int(i));
        ports.push_back(std::move(s));
    }
}

Ddr::~Ddr() { ::munmap(mem_, kSize); }

// The base protocol's answers (IEEE 1666-2011 clause 14) before any data
// moves: outside the storage DECERR; an ignore command is only decoded (OK;
// nothing read or written, priced or counted: 14.17); streaming (a
// streaming width below the data length, 14.14: the bytes wrap at the width)
// and byte enables (14.13) are not supported, TLM_BURST_ERROR_RESPONSE and
// TLM_BYTE_ENABLE_ERROR_RESPONSE (no master of the platform issues either:
// the HP ports' DMA bursts are incrementing, whole beats).
bool Ddr::decode(tlm::tlm_generic_payload& gp, uint64_t& offset) const {
    const uint64_t a = gp.get_address(), len = gp.get_data_length();
    if (a < base_ || a - base_ + len > kSize) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return false;
    }
    if (gp.get_command() == tlm::TLM_IGNORE_COMMAND) {
        gp.set_response_status(tlm::TLM_OK_RESPONSE);
        return false;
    }
    if (gp.get_streaming_width() < len) {
        gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
        return false;
    }
    if (gp.get_byte_enable_ptr()) {
        gp.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        return false;
    }
    offset = a - base_;
    return true;
}

void Ddr::b_transport(int port, tlm::tlm_generic_payload& gp, sc_time& delay) {
    uint64_t off;
    if (!decode(gp, off)) return;
    const uint32_t len = gp.get_data_length();
    if (gp.is_read()) std::memcpy(gp.get_data_ptr(), mem_ + off, len);
    else std::memcpy(mem_ + off, gp.get_data_ptr(), len);

    // Price the transaction on the shared DDR data bus.
    AxiExt* ext = gp.get_extension<AxiExt>();
    if (auto* hz = HazardTracker::get(); hz && ext && ext->initiator)
        hz->access(ext->initiator, gp.is_read(), gp.get_address(), len, sc_core::sc_time_stamp() + delay);
    const AxiPattern pattern = ext ? ext->pattern : AxiPattern::burst;
    // data time of the interconnect in front: pipelined with ours, so the max counts
    sc_time upstream = ext ? ext->data_time : sc_core::SC_ZERO_TIME;
    if (ext) ext->data_time = sc_core::SC_ZERO_TIME;
    const double peak = timing_.peak_bytes_per_s();
    const sc_time latency(gp.is_read() ? timing_.read_latency_ns + timing_.load_latency_ns
                                       : timing_.write_latency_ns, SC_NS);
    sc_time now = sc_core::sc_time_stamp() + delay;
    // A DDRC port shared by two interfaces (HP0 + HP1 through the memory
    // switch): its 64-bit path is booked first, and the DDR bus from there.
    sc_time port_wait = sc_core::SC_ZERO_TIME;
    const int dp = ddrc_[size_t(port)] & 3;
    if (shared_[dp]) {
        const uint32_t port_beats = std::max<uint32_t>(1, (len + 7) / 8);
        const sc_time port_occupy(double(port_beats) / (timing_.port_mhz * 1e6), sc_core::SC_SEC);
        const sc_time spread = ext ? ext->spread : sc_core::SC_ZERO_TIME;
        port_wait = port_link_[dp].book_spread(now, port_occupy, spread, pieces(port_beats), true);
        now += port_wait;
        upstream = std::max(upstream, port_occupy);  // one more pipelined stage
    }
    sc_time occupy, extra;
    if (pattern == AxiPattern::burst) {
        occupy = sc_time(len / (peak * timing_.burst_efficiency), sc_core::SC_SEC);
        // a burst stream fed at a lower rate (camera over USB) is spread over its span
        const sc_time spread = ext ? ext->spread : sc_core::SC_ZERO_TIME;
        const sc_time wait = bus_.book_spread(now, occupy, spread, pieces(len / 8), true);
        extra = wait + latency + std::max({occupy, spread, upstream});
    } else {
        const uint32_t beats = ext && ext->beats ? ext->beats : std::max<uint32_t>(1, len / 8);
        // every single access costs at least one DDR burst on the bus
        const sc_time one(timing_.min_access_bytes() / (peak * timing_.single_efficiency), sc_core::SC_SEC);
        occupy = one * double(beats);
        if (pattern == AxiPattern::dependent) {
            // one beat per round trip: the bus is used in short pieces over the whole span
            // spread over the chain of round trips plus the compute the master does between
            // beats (ext->spread: an HLS loop reading one pixel per iteration)
            const sc_time span = (latency + one) * double(beats) + (ext ? ext->spread : sc_core::SC_ZERO_TIME);
            const sc_time wait = bus_.book_spread(now, occupy, span, pieces(beats));
            extra = wait + (latency + one) * double(beats);
        } else {
            const sc_time spread = ext ? ext->spread : sc_core::SC_ZERO_TIME;
            const sc_time wait = bus_.book_spread(now, occupy, spread, pieces(beats), true);
            if (pattern == AxiPattern::posted) extra = wait;  // the master does not wait for posted writes
            else extra = wait + latency + std::max(occupy, upstream);  // random: pipelined, latency paid once
        }
    }
    delay += port_wait + extra;
    if (auto* t = Timeline::get(); t && t->want())
        t->span(basename(), names_[port], gp.is_read() ? "read" : "write", now, extra, gp.get_address(), len);
    stats_[port].count(gp, occupy);
    if (auto* p = TrafficProbe::get()) p->moved(this, port, now, extra, len);
    // (DMI allowed stays false: see get_direct_mem_ptr)
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned Ddr::transport_dbg(int, tlm::tlm_generic_payload& gp) {
    uint64_t off;
    if (!decode(gp, off)) return 0;
    if (gp.is_read()) std::memcpy(gp.get_data_ptr(), mem_ + off, gp.get_data_length());
    else std::memcpy(mem_ + off, gp.get_data_ptr(), gp.get_data_length());
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return gp.get_data_length();
}

// DMI: granted to an initiator bound to the DDR directly, for the whole
// storage, when the requested address lies in it; outside it, refused with
// the region below or above the storage as the range DMI does not cover
// (the DMI interface: the range says where the answer holds). The DDR does not hint DMI
// (dmi_allowed stays false on every response): no path of the platform
// forwards get_direct_mem_ptr (the interconnect and the PS would have to
// translate the range), and a DMI access would bypass the pricing, the port
// statistics and the hazard tracker, so no model uses it.
bool Ddr::get_direct_mem_ptr(int, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    const uint64_t a = gp.get_address(), end = base_ + kSize - 1;
    if (a < base_ || a > end) {
        dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
        dmi.set_start_address(a < base_ ? 0 : end + 1);
        dmi.set_end_address(a < base_ ? base_ - 1 : ~uint64_t(0));
        return false;
    }
    dmi.allow_read_write();
    dmi.set_dmi_ptr(mem_);
    dmi.set_start_address(base_);
    dmi.set_end_address(end);
    dmi.set_read_latency(sc_time(timing_.read_latency_ns, SC_NS));
    dmi.set_write_latency(sc_time(timing_.write_latency_ns, SC_NS));
    return true;
}

}  // namespace svp
