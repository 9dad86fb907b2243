#include "stereo_app.h"

#include <cstdio>
#include <functional>
#include "bsp/bsp.h"
#include "drivers/vga_scanout.h"
#include "drivers/xremap_hls.h"
#include "drivers/xsgm_greycost.h"

BufferLayout buffer_layout(const XParameters& hw, const AppConfig& cfg) {
    const uint32_t frame = uint32_t(hw.width * hw.height);
    auto align = [](uint32_t a) { return (a + 4095u) & ~4095u; };
    BufferLayout b{};
    uint32_t p = cfg.buffer_base;
    auto take = [&](uint32_t n) {
        const uint32_t a = p;
        p = align(p + n);
        return a;
    };
    for (int i = 0; i < cfg.camera_slots; ++i) {
        b.raw_left[i] = take(frame);
        b.raw_right[i] = take(frame);
    }
    b.map_left = take(4 * frame);
    b.map_right = take(4 * frame);
    for (int i = 0; i < 2; ++i) {
        b.rect_left[i] = take(frame);
        b.rect_right[i] = take(frame);
        b.disparity[i] = take(frame);
    }
    b.end = p;
    return b;
}

namespace {

struct Devices {
    XRemap_hls remap[2];
    std::vector<XSgm_greycost> sgm;
};

// One started IP to wait for: its ISR read/clear and its CTRL ap_done poll.
struct Pending {
    std::function<uint32_t()> status;
    std::function<void()> clear;
    std::function<bool()> done;
};

// Waits until every listed IP has signalled ap_done, by interrupt or polling.
void wait_all(std::vector<Pending> ips, bool use_irq, unsigned poll_us) {
    while (!ips.empty()) {
        for (size_t i = 0; i < ips.size();) {
            bool d;
            if (use_irq) {
                d = ips[i].status() & 1;
                if (d) ips[i].clear();
            } else {
                d = ips[i].done();
            }
            if (d) ips.erase(ips.begin() + long(i));
            else ++i;
        }
        if (ips.empty()) break;
        if (use_irq) bsp_wait_for_interrupt();
        else bsp_usleep(poll_us);
    }
}

}  // namespace

int stereo_app(const XParameters& hw, const AppConfig& cfg) {
    const uint32_t frame = uint32_t(hw.width * hw.height);
    const BufferLayout buf = buffer_layout(hw, cfg);
    const int nblocks = int(hw.sgm_base.size());
    if (hw.remap_base.size() < 2 && cfg.rectify) {
        std::fprintf(stderr, "stereo_app: rectification needs two remap_hls instances\n");
        return -1;
    }

    // Rectification maps from the boot medium into DDR (4 bytes per pixel).
    if (cfg.rectify) {
        std::vector<uint8_t> data;
        const std::string files[2] = {cfg.left_map_file, cfg.right_map_file};
        const uint32_t dst[2] = {buf.map_left, buf.map_right};
        for (int i = 0; i < 2; ++i) {
            if (!bsp_read_file(files[i], data) || data.size() != size_t(4) * frame) {
                std::fprintf(stderr, "stereo_app: %s missing or not %u bytes\n", files[i].c_str(), 4 * frame);
                return -2;
            }
            Xil_MemWrite(dst[i], data.data(), data.size());
        }
        Xil_DCacheFlushRange(buf.map_left, 8 * size_t(frame));
    }

    Devices dev;
    dev.sgm.resize(nblocks);
    std::vector<XRemap_hls*> remaps;
    std::vector<XSgm_greycost*> sgms;
    for (int i = 0; i < 2 && cfg.rectify; ++i) {
        XRemap_hls_Initialize(&dev.remap[i], hw.remap_base[i]);
        remaps.push_back(&dev.remap[i]);
    }
    for (int k = 0; k < nblocks; ++k) {
        XSgm_greycost_Initialize(&dev.sgm[k], hw.sgm_base[k]);
        sgms.push_back(&dev.sgm[k]);
    }
    if (cfg.use_irq) {
        for (auto* r : remaps) {
            XRemap_hls_InterruptEnable(r, 1);
            XRemap_hls_InterruptGlobalEnable(r);
        }
        for (auto* s : sgms) {
            XSgm_greycost_InterruptEnable(s, 1);
            XSgm_greycost_InterruptGlobalEnable(s);
        }
        for (int id : hw.remap_irq) bsp_irq_enable(id);
        for (int id : hw.sgm_irq) bsp_irq_enable(id);
    }

    camera::start(hw.camera_base, buf.raw_left, buf.raw_right, cfg.camera_slots);
    vga::enable(hw.vga_base, cfg.vga_colour, cfg.vga_gain);

    auto start_remap = [&](int slot, int rb) {
        XRemap_hls_Set_map_data(&dev.remap[0], buf.map_left);
        XRemap_hls_Set_pin(&dev.remap[0], buf.raw_left[slot]);
        XRemap_hls_Set_pout(&dev.remap[0], buf.rect_left[rb]);
        XRemap_hls_Set_map_data(&dev.remap[1], buf.map_right);
        XRemap_hls_Set_pin(&dev.remap[1], buf.raw_right[slot]);
        XRemap_hls_Set_pout(&dev.remap[1], buf.rect_right[rb]);
        XRemap_hls_Start(&dev.remap[0]);
        XRemap_hls_Start(&dev.remap[1]);
    };
    // Block k's pointers are at its section's first output row (SPEC 6), or
    // k * ADDRESS_OFFSET as in the authors' driver (mgm_overlay_test_image.py).
    auto start_sgm = [&](uint32_t left, uint32_t right, uint32_t out) {
        for (int k = 0; k < nblocks; ++k) {
            const uint32_t row = (cfg.sgm_section_rows > 0 ? uint32_t(k * cfg.sgm_section_rows)
                                                            : uint32_t((int64_t(k) * hw.height) / nblocks)) *
                                 uint32_t(hw.width);
            XSgm_greycost_Set_inL(sgms[k], left + row);
            XSgm_greycost_Set_inR(sgms[k], right + row);
            XSgm_greycost_Set_outD(sgms[k], out + row);
        }
        for (auto* s : sgms) XSgm_greycost_Start(s);
    };
    auto add_remaps = [&](std::vector<Pending>& w) {
        for (auto* r : remaps)
            w.push_back({[r] { return XRemap_hls_InterruptGetStatus(r); }, [r] { XRemap_hls_InterruptClear(r, 1); },
                         [r] { return XRemap_hls_IsDone(r) != 0; }});
    };
    auto add_sgms = [&](std::vector<Pending>& w) {
        for (auto* s : sgms)
            w.push_back({[s] { return XSgm_greycost_InterruptGetStatus(s); }, [s] { XSgm_greycost_InterruptClear(s, 1); },
                         [s] { return XSgm_greycost_IsDone(s) != 0; }});
    };
    auto wait_remaps = [&] {
        std::vector<Pending> w;
        add_remaps(w);
        wait_all(w, cfg.use_irq, cfg.poll_us);
    };
    auto wait_sgms = [&] {
        std::vector<Pending> w;
        add_sgms(w);
        wait_all(w, cfg.use_irq, cfg.poll_us);
    };

    uint32_t seq = 0;
    int slot = 0;
    // Rectified inputs of the SGM stage (camera slot in rectified mode).
    auto sgm_inputs = [&](int i, uint32_t& l, uint32_t& r) {
        if (cfg.rectify) {
            l = buf.rect_left[i % 2];
            r = buf.rect_right[i % 2];
        } else {
            l = buf.raw_left[i % cfg.camera_slots];
            r = buf.raw_right[i % cfg.camera_slots];
        }
    };
    if (!cfg.double_buffer || !cfg.rectify) {
        for (int f = 0; f < cfg.frames; ++f) {
            seq = camera::wait_frame(hw.camera_base, seq, &slot);
            uint32_t l, r;
            if (cfg.rectify) {
                start_remap(slot, 0);
                wait_remaps();
                sgm_inputs(0, l, r);
            } else {
                l = buf.raw_left[slot];
                r = buf.raw_right[slot];
            }
            if (cfg.rectify) camera::release(hw.camera_base, slot);  // rectified copy made
            start_sgm(l, r, buf.disparity[f % 2]);
            wait_sgms();
            if (!cfg.rectify) camera::release(hw.camera_base, slot);
            vga::show(hw.vga_base, buf.disparity[f % 2]);
        }
        return 0;
    }
    // Double buffering: iteration i rectifies camera frame i into buffer i%2
    // while the SGM blocks match frame i-1 from buffer (i-1)%2.
    for (int i = 0; i <= cfg.frames; ++i) {
        const bool remap_now = i < cfg.frames, sgm_now = i > 0;
        if (remap_now) {
            seq = camera::wait_frame(hw.camera_base, seq, &slot);
            start_remap(slot, i % 2);
        }
        if (sgm_now) {
            uint32_t l, r;
            sgm_inputs(i - 1, l, r);
            start_sgm(l, r, buf.disparity[(i - 1) % 2]);
        }
        std::vector<Pending> w;
        if (remap_now) add_remaps(w);
        if (sgm_now) add_sgms(w);
        wait_all(w, cfg.use_irq, cfg.poll_us);
        if (remap_now) camera::release(hw.camera_base, slot);
        if (sgm_now) vga::show(hw.vga_base, buf.disparity[(i - 1) % 2]);
    }
    return 0;
}
