#include "elab/platform_params.h"

namespace svp {

const ParamTable<BoardParams>& BoardParams::params() {
    using T = BoardParams;
    static const ParamTable<T> t{{
        param::text("platform.name", &T::name, {}, "board name"),
        param::text("platform.device", &T::device, {"xc7z020", "xc7z045"}, "Zynq device (capacities in platform/devices/)"),
        param::real("pl.clock_mhz", &T::pl_clock_mhz, 1, 500, "FCLK0, the PL clock of every accelerator"),
    }};
    return t;
}

const ParamTable<SimParams>& SimParams::params() {
    using T = SimParams;
    static const ParamTable<T> t{{
        param::real("sim.quantum_ns", &T::quantum_ns, 1, 1e9, "TLM global quantum (temporal decoupling)"),
        param::integer("sim.threads", &T::threads, 0, 256,
                       "SGM blocks whose golden compute runs at once on worker threads (0 = all cores)"),
    }};
    return t;
}

const ParamTable<AppConfig>& firmware_params() {
    using T = AppConfig;
    static const ParamTable<T> t{{
        param::integer("firmware.frames", &T::frames, 1, 100000, "disparity frames to produce"),
        // (two fields: a choice of three values)
        {{"firmware.buffering", KeySpec::Text, "double", 0, 0, {"single", "double", "shared"},
          "rectified-image buffering (shared: single, with the SGM blocks started together with the remaps on "
          "the buffer they write, a buffer race)", {}},
         [](T& s, const std::string& v) {
             s.double_buffer = v == "double";
             s.shared_buffer = v == "shared";
         }},
        param::choice<T, bool>("firmware.wait", &T::use_irq, {"irq", "poll"}, [](const std::string& v) { return v == "irq"; },
                               [](bool i) { return std::string(i ? "irq" : "poll"); }, "wait for ap_done by interrupt or polling"),
        param::integer("firmware.poll_us", &T::poll_us, 1, 100000, "polling period"),
        param::address("firmware.buffer_base", &T::buffer_base, 0, 0x1FF00000, "the contiguous buffer in DDR"),
        param::flag("vga.colour", &T::vga_colour, "jet colour map instead of grey"),
        param::integer("vga.gain", &T::vga_gain, 1, 65535, "grey = disparity * gain / 16"),
    }};
    return t;
}

const ParamTable<SgmConfig>& sgm_params() { return SgmConfig::params(); }

}  // namespace svp
