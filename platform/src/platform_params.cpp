#include "platform_params.h"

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
        param::choice<T, bool>("firmware.buffering", &T::double_buffer, {"single", "double"},
                               [](const std::string& v) { return v == "double"; },
                               [](bool d) { return std::string(d ? "double" : "single"); }, "rectified-image buffering"),
        param::choice<T, bool>("firmware.wait", &T::use_irq, {"irq", "poll"}, [](const std::string& v) { return v == "irq"; },
                               [](bool i) { return std::string(i ? "irq" : "poll"); }, "wait for ap_done by interrupt or polling"),
        param::integer("firmware.poll_us", &T::poll_us, 1, 100000, "polling period"),
        param::address("firmware.buffer_base", &T::buffer_base, 0, 0x1FF00000, "the contiguous buffer in DDR"),
        param::flag("vga.colour", &T::vga_colour, "jet colour map instead of grey"),
        param::integer("vga.gain", &T::vga_gain, 1, 65535, "grey = disparity * gain / 16"),
    }};
    return t;
}

const ParamTable<SgmConfig>& sgm_params() {
    using T = SgmConfig;
    static const ParamTable<T> t{{
        param::integer("image.width", &T::width, 16, 4096, "frame width"),
        param::integer("image.height", &T::height, 8, 4096, "frame height"),
        param::integer("sgm.blocks", &T::blocks, 1, 64, "SGM blocks per pipeline = image sections"),
        param::integer("sgm.disparities", &T::disparities, 1, 256, "D"),
        param::integer("sgm.window", &T::window, 3, 9, "census window w (odd)"),
        param::integer("sgm.p1", &T::p1, 0, 255, "P1"),
        param::integer("sgm.p2", &T::p2, 0, 255, "P2"),
        param::choice<T, SgmConfig::CensusCompare>(
            "sgm.census_compare", &T::census_compare, {"lt", "le"},
            [](const std::string& v) { return v == "le" ? SgmConfig::CensusCompare::Le : SgmConfig::CensusCompare::Lt; },
            [](SgmConfig::CensusCompare c) { return std::string(c == SgmConfig::CensusCompare::Le ? "le" : "lt"); },
            "census bit I(q) < I(p) (SPEC) or <= (the board)"),
        param::integer("sgm.out_col_shift", &T::out_col_shift, -64, 64, "output columns late by this (the board: r)"),
        param::integer("sgm.section_overlap", &T::section_overlap, 0, 4096, "warm-up rows each block aggregates above its section"),
    }};
    return t;
}

}  // namespace svp
