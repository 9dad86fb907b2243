// The camera writes each frame into its DDR slot over the frame's USB
// transfer time, and holds no reference to the frame while it waits for the
// transfer to end: SystemC never unwinds a thread still waiting when the
// simulation ends, so an image held across that wait was never freed
// (LeakSanitizer: up to 2 x 307 kB per run, the frames of make_raw_scene).
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <opencv2/core.hpp>
#include "camera/camera.h"
#include "camera/frame_source.h"
#include "ddr/ddr.h"
#include "svp/vp/axi.h"
#include "tests/sim_harness.h"

namespace {

cv::Mat g_left, g_right;

struct Bench : sc_core::sc_module {
    svp::Ddr ddr;
    svp::Camera camera;
    tlm_utils::simple_initiator_socket<Bench> cpu{"cpu"};  // the camera's registers
    tlm_utils::simple_initiator_socket<Bench> mem{"mem"};  // reads DDR back
    Bench(sc_core::sc_module_name n)
        : sc_module(n),
          ddr("ddr", svp::DdrTiming{}, {"cam", "tb"}),
          camera("camera", svp::make_memory_source({{g_left, g_right}}, "test frames"), 30.0, nullptr, 35.0) {
        camera.m_axi.bind(*ddr.ports[0]);
        mem.bind(*ddr.ports[1]);
        cpu.bind(camera.s_axi);
    }
};
Bench* bench = nullptr;

void reg_write(uint64_t off, uint32_t v) {
    sc_core::sc_time d = sc_core::SC_ZERO_TIME;
    svp::axi_transport(bench->cpu, "tb", tlm::TLM_WRITE_COMMAND, off, &v, 4, d);
}

}  // namespace

TEST(Camera, HoldsNoFrameWhileTheTransferRuns) {
    g_left.create(64, 64, CV_8UC1);
    g_right.create(64, 64, CV_8UC1);
    for (int i = 0; i < 64 * 64; ++i) g_left.data[i] = uint8_t(i), g_right.data[i] = uint8_t(255 - i);
    const std::string f = svp::test::in_sim(
        [] {
            auto b = std::make_shared<Bench>("bench");
            bench = b.get();
            return b;
        },
        [](svp::test::Checks& c) {
            reg_write(camera_hw::SLOT_LEFT, 0x100000);  // slot 0
            reg_write(camera_hw::SLOT_RIGHT, 0x200000);
            reg_write(camera_hw::NSLOTS, 1);
            reg_write(camera_hw::CTRL, 1);
            // frame 0 is due at 1/30 s; 2 x 4096 bytes at 35 MB/s take 117 us: look in the middle
            sc_core::wait(sc_core::sc_time(1.0 / 30 * 1e6 + 50, sc_core::SC_US));
            c.check(bench->camera.frames() == 0, "the transfer of frame 0 is still running");
            // ours and the frame source's; a third is a reference the waiting camera holds
            c.check(g_left.u->refcount == 2, "left frame references during the transfer: " + std::to_string(g_left.u->refcount));
            c.check(g_right.u->refcount == 2, "right frame references during the transfer: " + std::to_string(g_right.u->refcount));
            // what lets the camera drop them: the DDR already has the bytes
            std::vector<uint8_t> back(64 * 64);
            sc_core::sc_time d = sc_core::SC_ZERO_TIME;
            svp::axi_transport(bench->mem, "tb", tlm::TLM_READ_COMMAND, 0x100000, back.data(), back.size(), d);
            c.check(std::equal(back.begin(), back.end(), g_left.data), "left frame in DDR");
            sc_core::wait(sc_core::sc_time(200, sc_core::SC_US));
            c.check(bench->camera.frames() == 1, "frame 0 captured after its transfer");
        });
    EXPECT_EQ(f, "");
}
