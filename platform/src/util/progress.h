#pragma once
// Progress of a long command on stderr (issue 12): a live bar redrawn in
// place on a terminal, plain lines every ~10 s otherwise (logs, CI), nothing
// for short work. Elapsed time and an ETA from the rate so far.
#include <chrono>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace svp {

class Progress {
  public:
    // what: "run", "regress"...; unit: "frames", "scenarios"
    Progress(std::string what, size_t total, std::string unit, bool enabled = true)
        : what_(std::move(what)), unit_(std::move(unit)), total_(total), enabled_(enabled && total > 0),
          tty_(isatty(2) != 0), t0_(Clock::now()), last_(t0_) {}
    ~Progress() { finish(); }
    void update(size_t done) {
        if (!enabled_) return;
        done_ = done;
        const auto now = Clock::now();
        const double since = std::chrono::duration<double>(now - last_).count();
        const double elapsed = std::chrono::duration<double>(now - t0_).count();
        if (tty_) {
            if (since < 0.1 && done < total_) return;
            draw(elapsed, true);
            drawn_ = true;
        } else {
            if (since < 10.0 || elapsed < 10.0) return;
            draw(elapsed, false);
        }
        last_ = now;
    }
    void finish() {
        if (!enabled_) return;
        if (tty_ && drawn_) std::fputs("\r\033[K", stderr);  // clear the bar: the result follows
        std::fflush(stderr);
        enabled_ = false;
    }

  private:
    using Clock = std::chrono::steady_clock;
    void draw(double elapsed, bool bar) {
        const double f = double(done_) / double(total_);
        char eta[32] = "";
        if (done_ > 0 && done_ < total_) std::snprintf(eta, sizeof eta, ", ETA %.0f s", elapsed * (1 - f) / f);
        if (bar) {
            const int w = 30, n = int(f * w + 0.5);
            std::fprintf(stderr, "\r\033[K%s [%.*s%*s] %zu/%zu %s, %.0f s%s", what_.c_str(), n, "==============================",
                         w - n, "", done_, total_, unit_.c_str(), elapsed, eta);
        } else {
            std::fprintf(stderr, "stereo-vp: %s: %zu/%zu %s, %.0f s%s\n", what_.c_str(), done_, total_, unit_.c_str(), elapsed, eta);
        }
        std::fflush(stderr);
    }
    std::string what_, unit_;
    size_t total_, done_ = 0;
    bool enabled_, tty_, drawn_ = false;
    Clock::time_point t0_, last_;
};

}  // namespace svp
