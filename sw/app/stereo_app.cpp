#include "stereo_app.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include "bsp/bsp.h"
#include "drivers/vga_scanout.h"
#include "drivers/xmedian_filter.h"
#include "drivers/xremap_hls.h"
#include "drivers/xsgm_greycost.h"

int camera_slots_for(const XParameters& hw, const AppConfig& cfg) {
    return hw.pipelines > 1 ? std::min(16, hw.pipelines + 2) : cfg.camera_slots;
}

BufferLayout buffer_layout(const XParameters& hw, const AppConfig& cfg) {
    const uint32_t frame = uint32_t(hw.width * hw.height);
    auto align = [](uint32_t a) { return (a + 4095u) & ~4095u; };
    BufferLayout b;
    uint32_t p = cfg.buffer_base;
    auto take = [&](uint32_t n) {
        const uint32_t a = p;
        p = align(p + n);
        return a;
    };
    for (int i = 0; i < camera_slots_for(hw, cfg); ++i) {
        b.raw_left.push_back(take(frame));
        b.raw_right.push_back(take(frame));
    }
    b.map_left = take(4 * frame);
    b.map_right = take(4 * frame);
    b.pipe.resize(size_t(std::max(1, hw.pipelines)));
    for (auto& pp : b.pipe)
        for (int i = 0; i < 2; ++i) {
            pp.rect_left[i] = take(frame);
            pp.rect_right[i] = take(frame);
            pp.disparity[i] = take(frame);
        }
    // (after every other buffer: a design without the filter keeps its layout)
    if (!hw.median_base.empty())
        for (int i = 0; i < 2; ++i) b.pipe[0].filtered[i] = take(frame);
    b.end = p;
    return b;
}

namespace {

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

namespace {

// Block k's first row: SPEC 6's even split, or the authors' driver's fixed
// section step (sgm.sections = driver).
uint32_t section_first_row(const XParameters& hw, const AppConfig& cfg, int k, int nblocks) {
    return cfg.sgm_section_rows > 0 ? uint32_t(k * cfg.sgm_section_rows) : uint32_t((int64_t(k) * hw.height) / nblocks);
}

// One pipeline's accelerators: its remap pairs (one per image band) and its
// SGM blocks (one per section).
struct PipelineDevices {
    std::vector<XRemap_hls> remap;      // left, right, left, right, ... (band 0, band 1, ...)
    std::vector<XSgm_greycost> sgm;
};

int multi_pipeline_app(const XParameters& hw, const AppConfig& cfg, const BufferLayout& buf,
                       std::vector<PipelineDevices>& dev);

}  // namespace

int stereo_app(const XParameters& hw, const AppConfig& cfg) {
    const uint32_t frame = uint32_t(hw.width * hw.height);
    const BufferLayout buf = buffer_layout(hw, cfg);
    const int pipes = std::max(1, hw.pipelines);
    const int nremap = int(hw.remap_base.size()) / pipes, nblocks = int(hw.sgm_base.size()) / pipes;
    if (cfg.rectify && (nremap < 2 || nremap % 2)) {
        std::fprintf(stderr, "stereo_app: rectification needs remap_hls instances in left/right pairs\n");
        return -1;
    }
    const int bands = cfg.rectify ? nremap / 2 : 0;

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

    std::vector<PipelineDevices> dev(static_cast<size_t>(pipes));
    for (int p = 0; p < pipes; ++p) {
        dev[size_t(p)].remap.resize(cfg.rectify ? size_t(nremap) : 0);
        dev[size_t(p)].sgm.resize(size_t(nblocks));
        for (int i = 0; i < int(dev[size_t(p)].remap.size()); ++i)
            XRemap_hls_Initialize(&dev[size_t(p)].remap[size_t(i)], hw.remap_base[size_t(p * nremap + i)]);
        for (int k = 0; k < nblocks; ++k) XSgm_greycost_Initialize(&dev[size_t(p)].sgm[size_t(k)], hw.sgm_base[size_t(p * nblocks + k)]);
    }
    if (cfg.use_irq) {
        for (auto& d : dev)
            for (auto& r : d.remap) {
                XRemap_hls_InterruptEnable(&r, 1);
                XRemap_hls_InterruptGlobalEnable(&r);
            }
        for (auto& d : dev)
            for (auto& s : d.sgm) {
                XSgm_greycost_InterruptEnable(&s, 1);
                XSgm_greycost_InterruptGlobalEnable(&s);
            }
        for (int i = 0; i < int(hw.remap_base.size()); ++i)
            if (cfg.rectify) bsp_irq_enable(hw.remap_irq[size_t(i)]);
        for (int id : hw.sgm_irq) bsp_irq_enable(id);
    }

    camera::start(hw.camera_base, buf.raw_left.data(), buf.raw_right.data(), int(buf.raw_left.size()));
    vga::enable(hw.vga_base, cfg.vga_colour, cfg.vga_gain);
    if (pipes > 1) return multi_pipeline_app(hw, cfg, buf, dev);

    // ---- one pipeline: the published driver's flow (SPEC 8) ----
    PipelineDevices& d0 = dev[0];
    const BufferLayout::Pipeline& pb = buf.pipe[0];
    std::vector<XRemap_hls*> remaps;
    std::vector<XSgm_greycost*> sgms;
    for (auto& r : d0.remap) remaps.push_back(&r);
    for (auto& s : d0.sgm) sgms.push_back(&s);

    // Each remap pair rectifies its band of rows (one band: the whole frame);
    // the source pointer is the whole raw frame, the map and the output start
    // at the band's first row.
    auto start_remap = [&](int slot, int rb) {
        for (int b = 0; b < bands; ++b) {
            const uint32_t row0 = uint32_t((int64_t(b) * hw.height) / bands) * uint32_t(hw.width);
            XRemap_hls* l = &d0.remap[size_t(2 * b)];
            XRemap_hls* r = &d0.remap[size_t(2 * b + 1)];
            XRemap_hls_Set_map_data(l, buf.map_left + 4 * row0);
            XRemap_hls_Set_pin(l, buf.raw_left[size_t(slot)]);
            XRemap_hls_Set_pout(l, pb.rect_left[rb] + row0);
            XRemap_hls_Set_map_data(r, buf.map_right + 4 * row0);
            XRemap_hls_Set_pin(r, buf.raw_right[size_t(slot)]);
            XRemap_hls_Set_pout(r, pb.rect_right[rb] + row0);
        }
        for (auto* r : remaps) XRemap_hls_Start(r);
    };
    // Block k's pointers are at its section's first output row (SPEC 6), or
    // k * ADDRESS_OFFSET as in the authors' driver (mgm_overlay_test_image.py).
    auto start_sgm = [&](uint32_t left, uint32_t right, uint32_t out) {
        for (int k = 0; k < nblocks; ++k) {
            const uint32_t row = section_first_row(hw, cfg, k, nblocks) * uint32_t(hw.width);
            XSgm_greycost_Set_inL(sgms[size_t(k)], left + row);
            XSgm_greycost_Set_inR(sgms[size_t(k)], right + row);
            XSgm_greycost_Set_outD(sgms[size_t(k)], out + row);
        }
        for (auto* s : sgms) XSgm_greycost_Start(s);
    };
    // The median filter (when the design has one) reads the finished disparity
    // frame and writes the filtered one, which is what the screen shows; the
    // firmware polls its ap_done (the filter gets no interrupt line).
    XMedian_filter median;
    if (!hw.median_base.empty()) XMedian_filter_Initialize(&median, hw.median_base[0]);
    auto filtered = [&](int parity) {
        if (hw.median_base.empty()) return pb.disparity[parity];
        XMedian_filter_Set_pin(&median, pb.disparity[parity]);
        XMedian_filter_Set_pout(&median, pb.filtered[parity]);
        XMedian_filter_Start(&median);
        wait_all({{[] { return 0u; }, [] {}, [&] { return XMedian_filter_IsDone(&median) != 0; }}}, false, cfg.poll_us);
        return pb.filtered[parity];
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
    const int slots = int(buf.raw_left.size());
    // Rectified inputs of the SGM stage (camera slot in rectified mode).
    auto sgm_inputs = [&](int i, uint32_t& l, uint32_t& r) {
        if (cfg.rectify) {
            l = pb.rect_left[i % 2];
            r = pb.rect_right[i % 2];
        } else {
            l = buf.raw_left[size_t(i % slots)];
            r = buf.raw_right[size_t(i % slots)];
        }
    };
    if (!cfg.double_buffer || !cfg.rectify) {
        for (int f = 0; f < cfg.frames; ++f) {
            seq = camera::wait_frame(hw.camera_base, seq, &slot);
            uint32_t l, r;
            if (cfg.rectify && cfg.shared_buffer) {
                // the SGM blocks start with the remaps on the buffer they are writing
                start_remap(slot, 0);
                sgm_inputs(0, l, r);
                start_sgm(l, r, pb.disparity[f % 2]);
                std::vector<Pending> w;
                add_remaps(w);
                add_sgms(w);
                wait_all(w, cfg.use_irq, cfg.poll_us);
                camera::release(hw.camera_base, slot);
                vga::show(hw.vga_base, filtered(f % 2));
                continue;
            }
            if (cfg.rectify) {
                start_remap(slot, 0);
                wait_remaps();
                sgm_inputs(0, l, r);
            } else {
                l = buf.raw_left[size_t(slot)];
                r = buf.raw_right[size_t(slot)];
            }
            if (cfg.rectify) camera::release(hw.camera_base, slot);  // rectified copy made
            start_sgm(l, r, pb.disparity[f % 2]);
            wait_sgms();
            if (!cfg.rectify) camera::release(hw.camera_base, slot);
            vga::show(hw.vga_base, filtered(f % 2));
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
            start_sgm(l, r, pb.disparity[(i - 1) % 2]);
        }
        std::vector<Pending> w;
        if (remap_now) add_remaps(w);
        if (sgm_now) add_sgms(w);
        wait_all(w, cfg.use_irq, cfg.poll_us);
        if (remap_now) camera::release(hw.camera_base, slot);
        if (sgm_now) vga::show(hw.vga_base, filtered((i - 1) % 2));
    }
    return 0;
}

namespace {

// ---- several whole pipelines: frames dealt to them in turn ----
// Pipeline p takes camera frames p, p + N, p + 2N, ... Each pipeline runs
// the double-buffered flow of one pipeline on its own frames (rectify frame
// n into buffer n%2 while its SGM blocks match the previous one), and the
// pipelines overlap: nothing waits for another pipeline. The loop starts
// whatever can start, then waits (WFI, or polling) for any accelerator or a
// camera frame; a finished frame is shown unless a later one already was.
int multi_pipeline_app(const XParameters& hw, const AppConfig& cfg, const BufferLayout& buf,
                       std::vector<PipelineDevices>& dev) {
    const int pipes = int(dev.size());
    const int nblocks = int(dev[0].sgm.size());
    const int bands = cfg.rectify ? int(dev[0].remap.size()) / 2 : 0;
    struct State {
        int remap_frame = -1, remap_slot = -1, remap_buf = 0;  // frame being rectified
        int ready_frame = -1, ready_buf = 0, ready_slot = -1;  // rectified (or, rectified camera: in its slot), waiting for the SGMs
        int sgm_frame = -1, sgm_buf = 0, sgm_slot = -1;        // frame being matched
        int next_buf = 0;
        std::vector<bool> remap_busy, sgm_busy;
    };
    std::vector<State> st(static_cast<size_t>(pipes));
    for (int p = 0; p < pipes; ++p) {
        st[size_t(p)].remap_busy.assign(dev[size_t(p)].remap.size(), false);
        st[size_t(p)].sgm_busy.assign(size_t(nblocks), false);
    }
    if (cfg.use_irq) bsp_irq_enable(hw.camera_irq);  // a camera frame also ends a WFI
    uint32_t seq = 0;
    int dealt = 0, done = 0, shown = -1;
    auto any = [](const std::vector<bool>& v) { return std::find(v.begin(), v.end(), true) != v.end(); };
    while (done < cfg.frames) {
        bool progress = false;
        // a new camera frame for the pipeline whose turn it is
        if (dealt < cfg.frames) {
            State& s = st[size_t(dealt % pipes)];
            const bool stage_free = cfg.rectify ? (s.remap_frame < 0 && s.ready_frame < 0) : (s.ready_frame < 0);
            if (stage_free && Xil_In32(hw.camera_base + camera::SEQ) > seq) {
                int slot = 0;
                seq = camera::wait_frame(hw.camera_base, seq, &slot);  // (a frame is there: no wait)
                const int p = dealt % pipes;
                if (cfg.rectify) {
                    const int rb = s.next_buf;
                    s.next_buf ^= 1;
                    for (int b = 0; b < bands; ++b) {
                        const uint32_t row0 = uint32_t((int64_t(b) * hw.height) / bands) * uint32_t(hw.width);
                        XRemap_hls* l = &dev[size_t(p)].remap[size_t(2 * b)];
                        XRemap_hls* r = &dev[size_t(p)].remap[size_t(2 * b + 1)];
                        XRemap_hls_Set_map_data(l, buf.map_left + 4 * row0);
                        XRemap_hls_Set_pin(l, buf.raw_left[size_t(slot)]);
                        XRemap_hls_Set_pout(l, buf.pipe[size_t(p)].rect_left[rb] + row0);
                        XRemap_hls_Set_map_data(r, buf.map_right + 4 * row0);
                        XRemap_hls_Set_pin(r, buf.raw_right[size_t(slot)]);
                        XRemap_hls_Set_pout(r, buf.pipe[size_t(p)].rect_right[rb] + row0);
                    }
                    for (auto& r : dev[size_t(p)].remap) XRemap_hls_Start(&r);
                    s.remap_busy.assign(s.remap_busy.size(), true);
                    s.remap_frame = dealt;
                    s.remap_slot = slot;
                    s.remap_buf = rb;
                } else {
                    s.ready_frame = dealt;
                    s.ready_slot = slot;
                }
                ++dealt;
                progress = true;
            }
        }
        for (int p = 0; p < pipes; ++p) {
            State& s = st[size_t(p)];
            // rectified and the SGM blocks free: match it (into the disparity buffer of its parity)
            if (s.ready_frame >= 0 && s.sgm_frame < 0) {
                const int rb = s.ready_buf;
                const uint32_t l = cfg.rectify ? buf.pipe[size_t(p)].rect_left[rb] : buf.raw_left[size_t(s.ready_slot)];
                const uint32_t r = cfg.rectify ? buf.pipe[size_t(p)].rect_right[rb] : buf.raw_right[size_t(s.ready_slot)];
                const uint32_t out = buf.pipe[size_t(p)].disparity[(s.ready_frame / pipes) % 2];
                for (int k = 0; k < nblocks; ++k) {
                    const uint32_t row = section_first_row(hw, cfg, k, nblocks) * uint32_t(hw.width);
                    XSgm_greycost* b = &dev[size_t(p)].sgm[size_t(k)];
                    XSgm_greycost_Set_inL(b, l + row);
                    XSgm_greycost_Set_inR(b, r + row);
                    XSgm_greycost_Set_outD(b, out + row);
                }
                for (auto& b : dev[size_t(p)].sgm) XSgm_greycost_Start(&b);
                s.sgm_busy.assign(s.sgm_busy.size(), true);
                s.sgm_frame = s.ready_frame;
                s.sgm_buf = rb;
                s.sgm_slot = s.ready_slot;
                s.ready_frame = -1;
                progress = true;
            }
        }
        if (progress) continue;
        // wait for something to finish
        if (cfg.use_irq) bsp_wait_for_interrupt();
        else bsp_usleep(cfg.poll_us);
        if (cfg.use_irq) Xil_Out32(hw.camera_base + camera::IRQ_STATUS, 1);  // (the frame is seen by SEQ)
        for (int p = 0; p < pipes; ++p) {
            State& s = st[size_t(p)];
            auto finished = [&](auto* ip, auto status, auto clear, auto is_done) {
                if (cfg.use_irq) {
                    if (!(status(ip) & 1)) return false;
                    clear(ip, 1);
                    return true;
                }
                return is_done(ip) != 0;
            };
            for (size_t i = 0; i < s.remap_busy.size(); ++i)
                if (s.remap_busy[i] && finished(&dev[size_t(p)].remap[i], XRemap_hls_InterruptGetStatus, XRemap_hls_InterruptClear,
                                                XRemap_hls_IsDone))
                    s.remap_busy[i] = false;
            if (s.remap_frame >= 0 && !any(s.remap_busy)) {
                camera::release(hw.camera_base, s.remap_slot);  // rectified copy made
                s.ready_frame = s.remap_frame;
                s.ready_buf = s.remap_buf;
                s.remap_frame = -1;
            }
            for (size_t i = 0; i < s.sgm_busy.size(); ++i)
                if (s.sgm_busy[i] && finished(&dev[size_t(p)].sgm[i], XSgm_greycost_InterruptGetStatus,
                                              XSgm_greycost_InterruptClear, XSgm_greycost_IsDone))
                    s.sgm_busy[i] = false;
            if (s.sgm_frame >= 0 && !any(s.sgm_busy)) {
                if (!cfg.rectify) camera::release(hw.camera_base, s.sgm_slot);
                if (s.sgm_frame > shown) {
                    vga::show(hw.vga_base, buf.pipe[size_t(p)].disparity[(s.sgm_frame / pipes) % 2]);
                    shown = s.sgm_frame;
                }
                s.sgm_frame = -1;
                ++done;
            }
        }
    }
    return 0;
}

}  // namespace
