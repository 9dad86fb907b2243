#include "vga/vga_scanout.h"

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include "svp/vp/axi.h"

namespace svp {

using sc_core::sc_time;

const ParamTable<VgaTiming>& VgaTiming::params() {
    using T = VgaTiming;
    static const ParamTable<T> t{{param::flag("vga.trace_lines", &T::trace_lines, "drive hsync per line (for VCD; slower)")}};
    return t;
}

VgaScanout::VgaScanout(sc_core::sc_module_name name, const VgaTiming& timing, Provenance* provenance, bool trace_lines)
    : sc_module(name),
      s_axi_control("s_axi_control"),
      m_axi("m_axi"),
      hsync("hsync"),
      vsync("vsync"),
      timing_(timing),
      provenance_(provenance),
      trace_lines_(trace_lines),
      bank_(std::string(this->name()), vga_hw::SPAN),
      ctrl_(bank_, "CTRL", vga_hw::CTRL, 0, Access::RW, vga_hw::CTRL_ENABLE | vga_hw::CTRL_JET),
      fb_base_(bank_, "FB_BASE", vga_hw::FB_BASE, 0, Access::RW),
      status_(bank_, "STATUS", vga_hw::STATUS, 0, Access::RO),
      underflow_reg_(bank_, "UNDERFLOW", vga_hw::UNDERFLOW, 0, Access::RO),
      gain_(bank_, "GAIN", vga_hw::GAIN, 32, Access::RW, 0xFFFF),
      raw_(timing.v_active, timing.h_active, CV_8UC1, cv::Scalar::all(0)),
      line_key_(size_t(timing.v_active), NOT_SHOWN) {
    status_.on_read([this] { return uint32_t(vblank_) | uint32_t(frames_ & 0xFFFF) << 16; });
    underflow_reg_.on_read([this] { return uint32_t(std::min<uint64_t>(underflow_, 0xFFFFFFFF)); });
    bank_.serve(s_axi_control);
    SC_HAS_PROCESS(VgaScanout);
    SC_THREAD(thread);
}

// The colour of one 8-bit disparity value through the gain and the map.
cv::Vec3b VgaScanout::colour_of(uint8_t v, uint32_t gain, bool jet) {
    const int g = std::min(255, int(v) * int(gain) / 16);
    int r = g, gr = g, b = g;
    if (jet) {  // jet: blue (far) -> red (near)
        const double t = g / 255.0;
        auto ramp = [](double x) { return int(255 * std::clamp(1.5 - std::abs(x), 0.0, 1.0)); };
        r = ramp(4 * t - 3);
        gr = ramp(4 * t - 2);
        b = ramp(4 * t - 1);
    }
    // 4 bits per channel on the Zedboard's VGA DAC, shown as v * 17
    return cv::Vec3b(uint8_t((b >> 4) * 17), uint8_t((gr >> 4) * 17), uint8_t((r >> 4) * 17));
}

// The monitor's last picture, coloured now: a line's colour depends on its
// values and on GAIN and CTRL when it was scanned (line_key_), so the scanout
// keeps the fetched values and colours once, here, instead of every line 60
// times a simulated second (it was 21 % of an ASan run's time, perf, issue 23).
cv::Mat VgaScanout::screen() const {
    cv::Mat out(raw_.rows, raw_.cols, CV_8UC3, cv::Scalar::all(0));
    cv::Vec3b lut[256];
    uint32_t lut_key = NOT_SHOWN;
    for (int y = 0; y < raw_.rows; ++y) {
        const uint32_t key = line_key_[size_t(y)];
        if (key == NOT_SHOWN) continue;  // never scanned with a framebuffer: black
        if (key != lut_key) {
            for (int v = 0; v < 256; ++v) lut[v] = colour_of(uint8_t(v), key >> 2, (key & 2) != 0);
            lut_key = key;
        }
        const uint8_t* src = raw_.ptr<uint8_t>(y);
        cv::Vec3b* dst = out.ptr<cv::Vec3b>(y);
        for (int x = 0; x < raw_.cols; ++x) dst[x] = lut[src[x]];
    }
    return out;
}

void VgaScanout::thread() {
    const sc_time pixel(1.0 / timing_.pixel_mhz, sc_core::SC_US);
    const sc_time line = pixel * double(timing_.h_total());
    const int w = timing_.h_active;
    line_.assign(size_t(w), 0);
    qk_.reset();
    for (;;) {
        // frame start: vertical active region begins; latch the framebuffer
        qk_.sync();
        vsync.write(false);
        const uint32_t fb = fb_base_;
        const bool on = (ctrl_ & 1) && fb != 0;
        vblank_ = false;
        if (on) {
            ++frames_;
            FrameTag tag = provenance_ ? provenance_->lookup(fb, uint64_t(w) * timing_.v_active) : FrameTag{};
            if (scanouts_.empty() || scanouts_.back().fb != fb || scanouts_.back().tag.seq != tag.seq)
                scanouts_.push_back({sc_core::sc_time_stamp(), fb, tag});
        }
        for (int y = 0; y < timing_.v_active; ++y) {
            if (on) {
                // the fetch for this line starts one line earlier (line FIFO of two)
                sc_time d = qk_.get_local_time() - std::min(qk_.get_local_time(), line);
                const sc_time issued = d;
                axi_transport(m_axi, name(), tlm::TLM_READ_COMMAND, uint64_t(fb) + uint64_t(y) * w, line_.data(), w, d);
                if (d - issued > line) ++underflow_;
                std::memcpy(raw_.ptr<uint8_t>(y), line_.data(), size_t(w));
                line_key_[size_t(y)] = uint32_t(gain_) << 2 | (ctrl_ & 2);
            }
            if (trace_lines_) {
                qk_.sync();
                hsync.write(true);
                qk_.inc(pixel * double(timing_.h_sync));
                qk_.sync();
                hsync.write(false);
                qk_.inc(line - pixel * double(timing_.h_sync));
            } else {
                qk_.inc(line);
            }
            if (qk_.need_sync()) qk_.sync();
        }
        qk_.sync();
        vblank_ = true;
        qk_.inc(line * double(timing_.v_front));
        qk_.sync();
        vsync.write(true);
        if (trace_lines_) {  // (a waveform: the pulse is v_sync lines, then the back porch)
            qk_.inc(line * double(timing_.v_sync));
            qk_.sync();
            vsync.write(false);
            qk_.inc(line * double(timing_.v_back));
        } else {
            qk_.inc(line * double(timing_.v_sync + timing_.v_back));
        }
    }
}

}  // namespace svp
