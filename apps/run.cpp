#include "apps/run.h"

#include <chrono>
#include <cctype>
#include <cmath>
#include <type_traits>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>
#include "apps/quality.h"
#include "elab/hwh.h"
#include "elab/report.h"
#include "elab/resources.h"
#include "util/progress.h"
#include "util/temp_file.h"
#include "util/signals.h"
#include "util/install_paths.h"
#include "cpu/remote_port.h"
#include "elab/soc.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"
#include "svp/golden/scene.h"
#include "camera/frame_source.h"
#include "svp/vp/timeline.h"
#include "svp/vp/traffic.h"

namespace fs = std::filesystem;

namespace svp {

std::string default_platform_file() {
    // PREFIX/share/stereo-vp installed, platform/ in the sources (util/install_paths.h)
    const std::string p = platform_data_dir() + "/zedboard.yml";
    return fs::is_regular_file(p) ? p : "";
}

PlatformConfig load_platform(const std::string& path, const std::vector<std::string>& sets) {
    if (is_hwh_path(path)) return load_hwh(path, sets);  // a Vivado hardware handoff
    return PlatformConfig::load(path.empty() ? default_platform_file() : path, sets);
}

namespace {

// One run per --out at a time. Two runs into one folder both exited 0, and
// the first said "results in DIR" while the second's commit had replaced its
// files. The lock is an flock on a file beside the folder (the folder itself
// is swapped whole by Staging::commit, so a file inside it would move with
// it); the kernel drops it when the process ends, however it ends.
class OutLock {
  public:
    OutLock() = default;
    OutLock(const OutLock&) = delete;
    OutLock& operator=(const OutLock&) = delete;
    ~OutLock() {
        // unlinked while still held: a run that opened it meanwhile finds
        // another inode (or none) at the path and retries (take below)
        if (fd_ >= 0) ::unlink(file_.c_str()), ::close(fd_);
    }
    void take(const fs::path& file, const std::string& out) {
        for (int attempt = 0; attempt < 100; ++attempt) {
            const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
            if (fd < 0) throw Error(out + ": cannot create its lock file " + file.string() + " (" + std::strerror(errno) + ")");
            if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
                const int err = errno;
                char b[32] = {};
                const ssize_t n = ::pread(fd, b, sizeof b - 1, 0);
                ::close(fd);
                if (err != EWOULDBLOCK) throw Error(out + ": cannot lock " + file.string() + " (" + std::strerror(err) + ")");
                const long pid = n > 0 ? std::strtol(b, nullptr, 10) : 0;
                throw Error(out + ": is in use by another run" + (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                            "; wait for it or give another --out");
            }
            // the holder may have unlinked it between our open and our flock:
            // then this lock is on a file no one else will open; take the new one
            struct stat a {}, b {};
            if (::fstat(fd, &a) == 0 && ::stat(file.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
                // the pid only names the holder in a second run's message; the lock holds without it
                const std::string pid = std::to_string(getpid()) + "\n";
                if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
                }
                fd_ = fd;
                file_ = file;
                return;
            }
            ::close(fd);
        }
        throw Error(out + ": cannot lock " + file.string() + " (it keeps being replaced)");
    }

  private:
    fs::path file_;
    int fd_ = -1;
};

// Output folder written all-or-nothing: files go to a hidden staging folder
// that replaces --out only when the run succeeded, so --out holds this run's
// files and nothing else (no frame of an earlier, longer run), and a failed or
// interrupted run leaves it as it was. A folder that holds anything but an
// earlier run (no report.json) is refused rather than replaced.
class Staging {
  public:
    explicit Staging(const std::string& out) : out_(out) {
        if (out.empty()) return;
        const fs::path p = fs::absolute(out).lexically_normal();
        target_ = p.filename().empty() ? p.parent_path() : p;
        std::error_code ec;
        const fs::path parent = target_.parent_path();
        // SPEC 12a: a run creates missing parent folders (`make run` writes out/run on a fresh clone)
        fs::create_directories(parent, ec);
        if (!fs::is_directory(parent)) throw Error(out + ": cannot create the parent folder " + parent.string());
        lock_.take(parent / ("." + target_.filename().string() + ".lock"), out);
        if (fs::exists(target_, ec)) {
            if (!fs::is_directory(target_, ec)) throw Error(out + ": exists and is not a folder");
            if (!fs::is_empty(target_, ec) && !fs::is_regular_file(target_ / "report.json", ec))
                throw Error(out + ": is a folder with other files (no report.json of an earlier run); give a new or empty folder");
        }
        dir_ = parent / ("." + target_.filename().string() + ".partial-" + std::to_string(getpid()));
        fs::remove_all(dir_, ec);
        if (!fs::create_directory(dir_, ec)) throw Error(out + ": cannot write in " + parent.string() + " (" + ec.message() + ")");
    }
    ~Staging() {
        std::error_code ec;
        if (!dir_.empty()) fs::remove_all(dir_, ec);
    }  // then lock_ is released
    Staging(const Staging&) = delete;
    Staging& operator=(const Staging&) = delete;
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    bool active() const { return !dir_.empty(); }
    // Is `file` (a --vcd or --timeline target) directly in the --out folder?
    // Then it is written into the staging folder and moves with the run.
    bool holds(const std::string& file) const {
        if (dir_.empty()) return false;
        const fs::path p = fs::absolute(file).lexically_normal();
        return !p.filename().empty() && p.parent_path() == target_;
    }
    // Writes into the staging folder; a failure names the file as the user
    // will see it (--out/name), not the hidden staging path.
    template <typename Write>
    void write(const std::string& name, Write&& w) const {
        try {
            w(path(name));
        } catch (const Interrupted&) {
            throw;
        } catch (const Error& e) {
            std::string msg = e.what();
            const std::string hidden = path(name);
            if (msg.rfind(hidden, 0) == 0) msg = (fs::path(out_) / name).string() + msg.substr(hidden.size());
            throw Error(msg);
        }
    }
    void image(const std::string& name, const cv::Mat& m) const {
        write(name, [&](const std::string& p) { write_image(p, m); });
    }
    void text(const std::string& name, const std::string& t) const {
        write(name, [&](const std::string& p) { write_text(p, t); });
    }
    void commit() {
        if (dir_.empty()) return;
        std::error_code ec;
        const fs::path old = target_.parent_path() / ("." + target_.filename().string() + ".old-" + std::to_string(getpid()));
        const bool had = fs::exists(target_, ec);
        if (had) {
            fs::rename(target_, old, ec);
            if (ec) throw Error(out_ + ": cannot replace the earlier run (" + ec.message() + ")");
        }
        fs::rename(dir_, target_, ec);
        if (ec) {
            if (had) fs::rename(old, target_, ec);
            throw Error(out_ + ": cannot move the run into place (" + ec.message() + ")");
        }
        dir_.clear();
        if (had) {
            note_replaced(old);
            fs::remove_all(old, ec);
        }
    }

  private:
    // One line on stderr when a rerun replaced an earlier run, naming what it
    // took away: the earlier run's files this run did not write again (its
    // report.html, waves.vcd, timeline.json went silently before; issue 24).
    void note_replaced(const fs::path& old) const {
        std::error_code ec;
        std::vector<std::string> gone;
        size_t files = 0;
        for (fs::directory_iterator it(old, ec), end; !ec && it != end; it.increment(ec)) {
            ++files;
            const std::string n = it->path().filename().string();
            std::error_code e2;
            if (!fs::exists(target_ / n, e2)) gone.push_back(n);
        }
        std::sort(gone.begin(), gone.end());
        std::string list;
        for (size_t i = 0; i < gone.size() && i < 8; ++i) list += (list.empty() ? "" : ", ") + gone[i];
        if (gone.size() > 8) list += ", and " + std::to_string(gone.size() - 8) + " more";
        std::fprintf(stderr, "stereo-vp: note: %s: replaced the earlier run (%zu files)%s\n", out_.c_str(), files,
                     gone.empty() ? "" : ("; not written by this run, so gone: " + list).c_str());
    }

    std::string out_;
    fs::path target_, dir_;
    OutLock lock_;  // a member: released even when the constructor throws after taking it
};


// Files written on a thread of their own, beside the simulation (issue 23:
// PNG encoding was a fifth of a `run` on the simulation's thread). A bounded
// queue: put() waits while `depth` jobs are queued, so a slow disk holds the
// simulation back rather than filling memory. The first job that throws stops
// the rest; its exception is rethrown by the next put() or by finish(), so
// a failed write fails the run with its own message, as it did when it was
// written in place. Destroyed before the Staging whose folder it writes into
// (declared after it); the destructor drops what is queued and joins.
class FileWriter {
  public:
    explicit FileWriter(size_t depth) : depth_(depth), thread_([this] { loop(); }) {}
    ~FileWriter() {
        {
            std::lock_guard<std::mutex> lock(m_);
            stop_ = true;
            jobs_.clear();
        }
        more_.notify_all();
        thread_.join();
    }
    FileWriter(const FileWriter&) = delete;
    FileWriter& operator=(const FileWriter&) = delete;
    void put(std::function<void()> job) {
        std::unique_lock<std::mutex> lock(m_);
        room_.wait(lock, [&] { return jobs_.size() < depth_ || failed_; });
        if (failed_) std::rethrow_exception(failed_);
        jobs_.push_back(std::move(job));
        more_.notify_one();
    }
    // Every job done (or the first failure rethrown).
    void finish() {
        std::unique_lock<std::mutex> lock(m_);
        room_.wait(lock, [&] { return (jobs_.empty() && !busy_) || failed_; });
        if (failed_) std::rethrow_exception(failed_);
    }

  private:
    void loop() {
        std::unique_lock<std::mutex> lock(m_);
        for (;;) {
            more_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
            if (stop_) return;
            std::function<void()> job = std::move(jobs_.front());
            jobs_.pop_front();
            busy_ = true;
            lock.unlock();
            std::exception_ptr e;
            try {
                job();
            } catch (...) {
                e = std::current_exception();
            }
            lock.lock();
            busy_ = false;
            if (e && !failed_) {
                failed_ = e;
                jobs_.clear();
            }
            room_.notify_all();
        }
    }
    const size_t depth_;
    std::mutex m_;
    std::condition_variable more_, room_;
    std::deque<std::function<void()>> jobs_;
    bool busy_ = false, stop_ = false;
    std::exception_ptr failed_;
    std::thread thread_;  // (last: started when everything it uses is made)
};

bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
    if (a.size() != b.size() || a.type() != b.type()) return false;
    const size_t row = a.cols * a.elemSize();
    for (int y = 0; y < a.rows; ++y)
        if (std::memcmp(a.ptr(y), b.ptr(y), row) != 0) return false;
    return true;
}

// Can a file be created at `p` (checked by creating and removing it)? The
// message names the user's path, not the hidden name.
void check_writable(const std::string& p, const std::string& shown, const std::string& what) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(shown + ": cannot write the " + what + " (" + std::strerror(errno) + ")");
    close(fd);
    ::unlink(p.c_str());
}

// --vcd / --timeline: each written under a hidden name next to its target
// and renamed into place by commit(), so a failed run leaves neither behind.
// The VCD comes with a GTKWave save file beside it (waves.vcd -> waves.gtkw,
// written and replaced with it) that shows its signals grouped per block.
// Made after the Soc (the VCD refers to its signals) and destroyed before it.
// Nothing of this exists without --vcd or --timeline: no sampler, no watch.
class TraceOutputs {
  public:
    // Before anything is read or simulated: every target can be written.
    static void check_targets(const RunRequest& req, const Staging& stage) {
        if (!req.vcd.empty()) {
            const std::string v = vcd_name(req.vcd);
            check_writable(temp_of(v, stage, true) + ".vcd", v, "VCD");
            check_writable(temp_of(gtkw_name(v), stage), gtkw_name(v), "GTKWave save file");
        }
        if (!req.timeline.empty()) check_writable(temp_of(req.timeline, stage), req.timeline, "timeline");
        if (!req.vcd.empty() && !req.timeline.empty()) {
            const fs::path t = fs::absolute(req.timeline).lexically_normal();
            const std::string v = vcd_name(req.vcd);
            if (fs::absolute(v).lexically_normal() == t) throw Error(req.timeline + ": --vcd and --timeline name the same file");
            if (fs::absolute(gtkw_name(v)).lexically_normal() == t)
                throw Error(req.timeline + ": is the GTKWave save file written beside --vcd " + v + "; choose another name");
        }
    }
    TraceOutputs(const RunRequest& req, Soc& soc, const Staging& stage) : soc_(soc) {
        // every target checked before anything is created
        std::string base;
        if (!req.vcd.empty()) {
            vcd_ = vcd_name(req.vcd);
            base = temp_of(vcd_, stage, true);  // SystemC appends ".vcd"
            vcd_staged_ = stage.holds(vcd_);
            gtkw_ = gtkw_name(vcd_);
            gtkw_tmp_ = temp_of(gtkw_, stage);
        }
        if (!req.timeline.empty()) {
            timeline_ = req.timeline;
            timeline_tmp_ = temp_of(timeline_, stage);
            timeline_staged_ = stage.holds(timeline_);
        }
        if (!req.vcd.empty()) {
            check_writable(base + ".vcd", vcd_, "VCD");
            check_writable(gtkw_tmp_, gtkw_, "GTKWave save file");
        }
        if (!req.timeline.empty()) check_writable(timeline_tmp_, timeline_, "timeline");
        if (req.vcd.empty() && req.timeline.empty()) return;

        // the HLS blocks (remap, registered kinds, SGM) and the ports of the report's "ports" list
        std::vector<HlsIp*> blocks;
        for (const Soc::HlsBlock& b : soc.hls_blocks) blocks.push_back(b.hls);  // (placement order)
        add_ports();

        if (!req.vcd.empty()) {
            vcd_tmp_ = base + ".vcd";
            tf_ = sc_core::sc_create_vcd_trace_file(base.c_str());
            if (!tf_) throw Error(vcd_ + ": cannot write the VCD");
            // (quietly: the report may be JSON on stdout)
            sc_core::sc_report_handler::set_actions("tracing timescale unit set", sc_core::SC_DO_NOTHING);
            tf_->set_time_unit(1, sc_core::SC_PS);
            // in the save file's order: the frame counter, then the pipeline (camera,
            // remap, SGM, VGA), then DDR and per-port throughput sampled every 10 us
            trace(frames_done_, "soc.frames_done", "soc", Look::dec);  // disparity frames completed
            trace(soc.camera->irq, std::string(soc.camera->name()) + ".irq", soc.camera->basename());
            for (HlsIp* b : blocks) {
                const std::string n = b->name(), g = b->basename();
                trace(b->ctrl.ap_start, n + ".ap_start", g);
                trace(b->ctrl.ap_done, n + ".ap_done", g);
                trace(b->ctrl.ap_idle, n + ".ap_idle", g);
                trace(b->ctrl.ap_ready, n + ".ap_ready", g);
                trace(b->ctrl.interrupt, n + ".interrupt", g);
                trace(b->busy, n + ".busy", g);
                if (auto* row = b->trace_row_signal()) trace(*row, n + ".row", g, Look::dec);  // input rows read in this run
            }
            const std::string vn = soc.vga->name(), vg = soc.vga->basename();
            trace(soc.vga->hsync, vn + ".hsync", vg);
            trace(soc.vga->vsync, vn + ".vsync", vg);
            for (size_t i = 0; i < ports_.size(); ++i) {
                Port& p = ports_[i];
                p.mb_s = std::make_unique<sc_core::sc_signal<uint32_t>>(("port_mb_s_" + std::to_string(i)).c_str());
                trace(*p.mb_s, p.vcd, "ddr and ports (MB/s)", Look::analog, p.label);
            }
        }
        if (!req.timeline.empty()) {
            tl_ = std::make_unique<Timeline>(req.timeline_max_events);
            Timeline::install(tl_.get());
            for (HlsIp* b : blocks) watch(*b);
        }
        spawn_sampler();
    }
    ~TraceOutputs() {
        close();
        std::error_code ec;
        if (!vcd_tmp_.empty()) fs::remove(vcd_tmp_, ec);
        if (!gtkw_tmp_.empty()) fs::remove(gtkw_tmp_, ec);
        if (!timeline_tmp_.empty()) fs::remove(timeline_tmp_, ec);
    }
    // After the simulation: closes the VCD and writes its save file, adds the
    // frame marks and the last counter values and writes the timeline (all still hidden).
    void finish() {
        const bool had_vcd = tf_ != nullptr;
        close();
        if (had_vcd) {
            check_vcd_complete();
            write_gtkw();
        }
        if (!tl_) return;
        const sc_core::sc_time end = sc_core::sc_time_stamp();
        // the interval since the last sample, then every counter back to 0 at the end
        for (Port& p : ports_) {
            if (!p.bins.empty()) p.tl_bytes += p.bins.front();  // (the step under way)
            if (end > sampled_) counter(p, sampled_, end);
            if (p.tl_value != 0) tl_->counter(p.process, p.name, "MB/s", end, 0);
        }
        for (auto& w : watches_)
            if (w->pending) end_interrupt(*w, end);  // still raised when the simulation stopped
        const std::string fr = "frames";
        int i = 0;
        for (const sc_core::sc_time& t : soc_.camera->capture_times())
            tl_->instant(fr, "camera", "capture " + std::to_string(i++), t);
        i = 0;
        for (const DisparityFrame& f : soc_.frames()) tl_->instant(fr, "disparity", "disparity " + std::to_string(i++) + " done", f.done);
        for (const ScanoutEvent& e : soc_.vga->scanouts())
            tl_->instant(fr, "vga", "scanout of camera frame " + std::to_string(e.tag.seq), e.time);
        try {
            tl_->write(timeline_tmp_);
        } catch (const Error& e) {
            throw Error(timeline_ + ": cannot write the timeline (disk full?)");
        }
        // a truncated timeline was only `truncated: true` inside the file (89k spans of a
        // 20-frame run went unseen): said on stderr, whatever -q, since data is missing
        if (tl_->dropped() > 0)
            std::fprintf(stderr,
                         "stereo-vp: warning: %s: truncated at %zu spans, %zu more dropped (later frames are missing; "
                         "--timeline-max-events raises the cap)\n",
                         timeline_.c_str(), tl_->max_events(), tl_->dropped());
    }
    // After the run folder's commit: a trace inside it has moved with it.
    void commit() {
        if (!vcd_tmp_.empty() && !vcd_staged_) {
            fs::rename(vcd_tmp_, vcd_);
            // a save file that GTKWave wrote over ours (a layout saved from it) is replaced too, but said
            std::ifstream old(gtkw_);
            std::string first;
            if (old && std::getline(old, first) && first.rfind(kGtkwMark, 0) != 0)
                std::fprintf(stderr, "stereo-vp: note: %s: replaced a save file stereo-vp had not written (a layout saved "
                                     "from GTKWave?); save layouts under another name\n", gtkw_.c_str());
            if (!gtkw_tmp_.empty()) fs::rename(gtkw_tmp_, gtkw_);
        }
        if (!timeline_tmp_.empty() && !timeline_staged_) fs::rename(timeline_tmp_, timeline_);
        vcd_tmp_.clear();
        gtkw_tmp_.clear();
        timeline_tmp_.clear();
    }

  private:
    static constexpr int kVcdStepUs = 10;        // the VCD's MB/s: per 10 us
    static constexpr int kTimelineStepUs = 100;  // the timeline's counters: per 100 us (a tenth of the events)
    static constexpr const char* kGtkwMark = "[*] stereo-vp:";  // the save file's first line

    static std::string vcd_name(const std::string& v) {
        return v.size() >= 4 && v.compare(v.size() - 4, 4, ".vcd") == 0 ? v : v + ".vcd";
    }
    static std::string gtkw_name(const std::string& vcd) { return vcd.substr(0, vcd.size() - 4) + ".gtkw"; }
    // Where a trace is written until commit(): inside the --out folder, the
    // staging folder under its own name (it moves with the run; names the run
    // writes itself are refused); elsewhere a hidden name next to its target.
    // (The VCD's is given without its ".vcd", which SystemC appends.)
    static std::string temp_of(const std::string& target, const Staging& stage, bool vcd = false) {
        if (!stage.holds(target)) return hidden(target);
        const std::string n = fs::path(target).filename().string();
        const std::string stem = vcd ? n.substr(0, n.size() - 4) : n;  // (vcd_name: it ends with .vcd)
        const std::string ext = fs::path(n).extension().string();
        if (n == "report.json" || n == "register_trace.txt" || n == "report.html" || ext == ".png" || ext == ".yml")
            throw Error(target + ": is a name the run writes in its --out folder; choose another");
        return stage.path(stem);
    }
    static std::string hidden(const std::string& target) {
        const fs::path p = fs::absolute(target);
        if (fs::is_directory(p)) throw Error(target + ": is a folder");
        if (!fs::is_directory(p.parent_path())) throw Error(target + ": parent folder " + p.parent_path().string() + " does not exist");
        return (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(getpid()))).string();
    }
    // SystemC writes the VCD through stdio without checking a write: a full
    // disk would leave a truncated file and exit 0. Its last line is the
    // closing timestamp (the simulated time now, in the file's ps), so a file
    // that does not end with it was cut short.
    void check_vcd_complete() const {
        const std::string want = "#" + std::to_string(uint64_t(sc_core::sc_time_stamp().to_seconds() * 1e12 + 0.5)) + "\n";
        std::ifstream f(vcd_tmp_, std::ios::binary | std::ios::ate);
        const std::streamoff size = f ? std::streamoff(f.tellg()) : 0;
        std::string tail(size_t(std::min<std::streamoff>(size, std::streamoff(want.size()) + 1)), '\0');
        if (f && size >= std::streamoff(tail.size())) {
            f.seekg(size - std::streamoff(tail.size()));
            f.read(tail.data(), std::streamsize(tail.size()));
        }
        if (!f || tail.size() <= want.size() || tail.compare(1, want.size(), want) != 0 || tail[0] != '\n')
            throw Error(vcd_ + ": the VCD could not be written completely (disk full?)");
    }
    void close() {
        if (tf_) sc_core::sc_close_vcd_trace_file(tf_);
        tf_ = nullptr;
        if (tl_) Timeline::install(nullptr);
        if (traffic_) TrafficProbe::install(nullptr);
    }

    // ---- the VCD's signals, as the save file lists them
    enum class Look { bit, dec, analog };
    struct Wave {
        std::string group, name;
        int width;
        Look look;
        std::string alias;  // shown instead of the name's last part
    };
    template <typename Signal>
    void trace(const Signal& s, const std::string& name, const std::string& group, Look look = Look::bit,
               const std::string& alias = "") {
        sc_core::sc_trace(tf_, s, name);
        constexpr int width = std::is_same_v<std::decay_t<decltype(s.read())>, bool> ? 1 : 8 * int(sizeof(s.read()));
        waves_.push_back({group, name, width, look, alias});
    }
    // GTKWave's save file (a list of directives, one a line: [dumpfile], the
    // window, then the traces, each after the flags line "@hex" that applies:
    // 0x8 binary, 0x4 decimal, 0x20 right-justified name, 0x8000 analog step,
    // 0x20000 (with blank lines "-") a taller analog trace, 0x800000 /
    // 0x1000000 a group's begin / end with 0x200 (blank: the group's label)).
    // The VCD's scopes are under SystemC's top scope "SystemC"; a vector is
    // named with its bit range, as GTKWave lists it.
    void write_gtkw() const {
        std::string g;
        g += std::string(kGtkwMark) + " GTKWave save file for " + fs::path(vcd_).filename().string() +
             " (gtkwave " + fs::path(gtkw_).filename().string() + "), signals grouped per block\n";
        g += "[dumpfile] \"" + fs::absolute(vcd_).lexically_normal().string() + "\"\n";
        g += "[savefile] \"" + fs::absolute(gtkw_).lexically_normal().string() + "\"\n";
        g += "[timestart] 0\n[size] 1600 1000\n[pos] -1 -1\n";
        // the whole run in the window: GTKWave's "Zoom Full" of a 1600-pixel
        // window is -log2(ps) + 2.28 (measured with GTKWave 3.3.118); a little less
        const double ps = std::max(1.0, sc_core::sc_time_stamp().to_seconds() * 1e12);
        char z[64];
        std::snprintf(z, sizeof z, "*%.6f -1", -std::log2(ps) + 2.2);
        g += z;
        for (int i = 0; i < 26; ++i) g += " -1";
        g += "\n[treeopen] SystemC.\n[treeopen] SystemC.soc.\n[sst_width] 240\n[signals_width] 330\n[sst_expanded] 1\n"
             "[sst_vpaned_height] 300\n";
        std::string flags;
        auto set_flags = [&](const char* f) {
            if (flags != f) g += std::string("@") + f + "\n";
            flags = f;
        };
        for (size_t i = 0; i < waves_.size();) {
            const std::string group = waves_[i].group;
            set_flags("800200");
            g += "-" + group + "\n";
            for (; i < waves_.size() && waves_[i].group == group; ++i) {
                const Wave& w = waves_[i];
                const std::string n = "SystemC." + w.name + (w.width > 1 ? "[" + std::to_string(w.width - 1) + ":0]" : "");
                set_flags(w.look == Look::bit ? "28" : w.look == Look::dec ? "24" : "8024");
                g += (w.alias.empty() ? "" : "+{" + w.alias + "} ") + n + "\n";
                if (w.look == Look::analog) {
                    set_flags("20000");
                    g += "-\n-\n";
                }
            }
            set_flags("1000200");
            g += "-" + group + "\n";
        }
        g += "[pattern_trace] 1\n[pattern_trace] 0\n";
        try {
            write_text(gtkw_tmp_, g);
        } catch (const Error&) {
            throw Error(gtkw_ + ": cannot write the GTKWave save file (disk full?)");
        }
    }

    // ---- traffic per port (the VCD's mb_s signals, the timeline's MB/s counters)
    // Each port's bytes are binned by time as the models report them (svp/vp/traffic.h:
    // a transaction's bytes spread over its issue-to-response time), one bin per
    // sampling step; the sampler takes the bin that has just ended.
    struct Port {
        std::string process, name, vcd, label;  // the timeline's counter `name` of `process`; the VCD's signal; the save file's alias
        std::unique_ptr<sc_core::sc_signal<uint32_t>> mb_s;  // (with --vcd)
        std::deque<double> bins;  // bytes per step from the sampler's current step on
        double vcd_total = 0, tl_bytes = 0;
        double tl_value = -1;
    };
    class Traffic : public TrafficProbe {
      public:
        explicit Traffic(TraceOutputs& o) : o_(o) {}
        void moved(const void* component, int port, const sc_core::sc_time& start, const sc_core::sc_time& dur,
                   uint64_t bytes) override {
            const auto it = o_.routes_.find(component);
            if (it == o_.routes_.end()) return;
            for (const auto& [p, to] : it->second)
                if (p < 0 || p == port) o_.add(to, start, dur, bytes);
        }

      private:
        TraceOutputs& o_;
    };
    // bytes over [start, start + dur) into the bins they fall in, pro rata
    void add(const std::vector<int>& to, const sc_core::sc_time& start, const sc_core::sc_time& dur, uint64_t bytes) {
        const uint64_t w = step_.value(), s = start.value(), d = dur.value();
        const uint64_t first = std::max(s / w, bin0_), last = d ? std::max((s + d - 1) / w, first) : first;
        for (uint64_t k = first; k <= last; ++k) {
            const uint64_t lo = k == first ? s : k * w, hi = std::min(s + d, (k + 1) * w);  // (before bin0_: into the first)
            const double share = d ? double(hi - lo) / double(d) : 1.0;
            for (int i : to) {
                std::deque<double>& b = ports_[size_t(i)].bins;
                if (b.size() <= k - bin0_) b.resize(k - bin0_ + 1, 0.0);
                b[k - bin0_] += double(bytes) * share;
            }
        }
    }
    static std::string vcd_word(const std::string& s) {
        std::string o = s;
        for (char& c : o)
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
        return o;
    }
    // The DDR in total, then the ports of report.json's "ports" (each PL
    // interconnect's masters, the PS7 slave ports S_AXI_*, "PS" for the
    // masters inside the PS), then M_AXI_GP0/1 (the register accesses, all
    // masters together). The VCD's DDR signals are under "soc.ddr" (its
    // soc.ddr.mb_s from before; the model itself is soc.ps7.ddr).
    void add_ports() {
        Ddr* ddr = soc_.ddr;
        const std::string dn = "soc.ddr", dp = ddr->basename();
        auto port = [&](const std::string& process, const std::string& name, const std::string& vcd, const std::string& label) {
            ports_.push_back({process, name, vcd, label, nullptr, {}, 0, 0, -1});
            return int(ports_.size()) - 1;
        };
        const int total = port(dp, "DDR", dn + ".mb_s", "DDR MB/s");
        for (const auto& ic : soc_.interconnects)
            for (size_t i = 0; i < ic->masters(); ++i) {
                const std::string m = ic->master_name(int(i)).empty() ? "master " + std::to_string(i) : ic->master_name(int(i));
                const std::string b = ic->basename();
                routes_[ic.get()].push_back({int(i), {port(b, m, std::string(ic->name()) + "." + vcd_word(m) + ".mb_s", b + "/" + m + " MB/s")}});
            }
        int ps = -1;
        for (size_t i = 0; i < ddr->ports.size(); ++i) {
            const std::string n = ddr->port_name(i);
            int to;
            if (n.rfind("S_AXI_", 0) == 0) {
                to = port(dp, n, dn + "." + vcd_word(n) + ".mb_s", "ddr/" + n + " MB/s");
            } else {  // the PS's own masters, together
                if (ps < 0) ps = port(dp, "PS", dn + ".PS.mb_s", "ddr/PS MB/s");
                to = ps;
            }
            routes_[ddr].push_back({int(i), {total, to}});
        }
        if (ps < 0) port(dp, "PS", dn + ".PS.mb_s", "ddr/PS MB/s");  // (report.json lists it whatever)
        for (const auto& gp : soc_.gp_periph)
            if (gp) {
                std::string n = gp->basename();
                for (char& c : n) c = char(std::toupper(static_cast<unsigned char>(c)));
                routes_[gp.get()].push_back({-1, {port(gp->basename(), n, std::string(gp->name()) + ".mb_s", n + " MB/s")}});
            }
    }
    // One process: every step (10 us with --vcd, else 100 us) it takes each
    // port's bin that has just ended: the VCD gets its MB/s (bytes per us,
    // the remainder carried so the samples add up to the bytes); every 100 us
    // the timeline gets a counter value for the interval, placed at its start
    // and written only when it changed.
    void spawn_sampler() {
        step_ = sc_core::sc_time(tf_ ? kVcdStepUs : kTimelineStepUs, sc_core::SC_US);
        traffic_ = std::make_unique<Traffic>(*this);
        TrafficProbe::install(traffic_.get());
        sc_core::sc_spawn(
            [this] {
                const int every = tf_ ? kTimelineStepUs / kVcdStepUs : 1;
                const double step_us = step_.to_seconds() * 1e6;
                for (int k = 1;; ++k) {
                    sc_core::wait(step_);
                    const bool tl = tl_ && k % every == 0;
                    const sc_core::sc_time now = sc_core::sc_time_stamp();
                    for (Port& p : ports_) {
                        double b = 0;
                        if (!p.bins.empty()) {
                            b = p.bins.front();
                            p.bins.pop_front();
                        }
                        if (p.mb_s) {
                            const double before = p.vcd_total;
                            p.vcd_total += b;
                            p.mb_s->write(uint32_t(std::floor(p.vcd_total / step_us) - std::floor(before / step_us)));
                        }
                        p.tl_bytes += b;
                        if (tl) counter(p, sampled_, now);
                    }
                    ++bin0_;
                    if (tl) sampled_ = now;
                }
            },
            "trace_sampler");
    }
    // the bytes since `from` as MB/s over [from, to)
    void counter(Port& p, const sc_core::sc_time& from, const sc_core::sc_time& to) {
        const double v = p.tl_bytes / ((to - from).to_seconds() * 1e6);
        p.tl_bytes = 0;
        if (v != p.tl_value) tl_->counter(p.process, p.name, "MB/s", from, v);
        p.tl_value = v;
    }

    // ---- per block (timeline): busy 0/1 as a counter, ap_start -> interrupt as a flow
    struct Watch {
        std::string name;
        sc_core::sc_time start, irq, irq_start;
        bool started = false, pending = false, irq_started = false;
    };
    void watch(HlsIp& b) {
        watches_.push_back(std::make_unique<Watch>());
        Watch* w = watches_.back().get();
        w->name = b.basename();
        HlsCtrl* c = &b.ctrl;
        const sc_core::sc_signal<bool>* busy = &b.busy;
        sc_core::sc_spawn(
            [this, w, c, busy] {
                tl_->counter("PL", w->name, "busy", sc_core::SC_ZERO_TIME, 0);
                for (;;) {
                    sc_core::wait(c->ap_start.value_changed_event() | c->interrupt.value_changed_event() |
                                  busy->value_changed_event());
                    const sc_core::sc_time now = sc_core::sc_time_stamp();
                    if (busy->event()) tl_->counter("PL", w->name, "busy", now, busy->read() ? 1 : 0);
                    if (c->ap_start.event() && c->ap_start.read()) {
                        w->start = now;
                        w->started = true;
                    }
                    if (c->interrupt.event()) {
                        if (c->interrupt.read()) {  // the run started last is the one that interrupts
                            w->irq = now;
                            w->pending = true;
                            w->irq_started = w->started;
                            w->irq_start = w->start;
                            w->started = false;
                        } else if (w->pending) {
                            end_interrupt(*w, now);
                        }
                    }
                }
            },
            ("timeline_watch_" + w->name).c_str());
    }
    // The interrupt, raised until `end`, on the block's "ctrl" track: with the
    // flow from its ap_start (an instant slice) when the run was started since.
    void end_interrupt(Watch& w, const sc_core::sc_time& end) {
        w.pending = false;
        const std::string track = w.name + " ctrl";
        if (w.irq_started)
            tl_->flow("PL", track, "ap_start", w.irq_start, sc_core::SC_ZERO_TIME, "interrupt", w.irq, end - w.irq);
        else if (tl_->want())
            tl_->span("PL", track, "interrupt", w.irq, end - w.irq);
    }

    Soc& soc_;
    sc_core::sc_trace_file* tf_ = nullptr;
    sc_core::sc_signal<uint32_t> frames_done_{"frames_done"};
    std::vector<Wave> waves_;
    std::vector<Port> ports_;
    // per component: (its port, or -1 for all; the ports_ its bytes count for)
    std::map<const void*, std::vector<std::pair<int, std::vector<int>>>> routes_;
    std::unique_ptr<Traffic> traffic_;
    sc_core::sc_time step_;
    uint64_t bin0_ = 0;  // the step the bins start at
    std::vector<std::unique_ptr<Watch>> watches_;
    sc_core::sc_time sampled_ = sc_core::SC_ZERO_TIME;  // the timeline's counters are written up to here

  public:
    // a disparity frame left DDR (the VCD's frame counter)
    void frame_done(size_t n) {
        if (tf_) frames_done_.write(uint32_t(n));
    }

  private:
    std::unique_ptr<Timeline> tl_;
    std::string vcd_, vcd_tmp_, gtkw_, gtkw_tmp_, timeline_, timeline_tmp_;
    bool vcd_staged_ = false, timeline_staged_ = false;
};

}  // namespace

nlohmann::json run_platform(const RunRequest& req) {
    if (req.frames < 0 || req.frames > 100000)
        throw Error("--frames " + std::to_string(req.frames) + " is out of range [1, 100000]");
    // the evaluation set checked before anything runs
    std::unique_ptr<QualitySet> quality;
    if (!req.quality.empty()) quality = std::make_unique<QualitySet>(load_quality_set(req.quality, req.shared, req.quality_gt_scale));
    std::vector<std::string> sets = req.sets;
    if (!req.vcd.empty()) sets.insert(sets.begin(), "vga.trace_lines=true");  // hsync in the VCD; an explicit --set wins
    if (req.frames > 0) sets.push_back("firmware.frames=" + std::to_string(req.frames));
    if (!req.video.empty() && (!req.left.empty() || !req.right.empty()))
        throw Error("--video and --left/--right are alternatives");
    const bool have_inputs = !req.left.empty() || !req.right.empty() || !req.video.empty();
    const bool remote = !req.remote_port.empty();
    if (remote) {
        if (have_inputs || !req.calib.empty() || !req.left_map.empty() || !req.right_map.empty())
            throw Error("--remote-port: the program drives the platform; it takes no --left/--right/--video/--calib/--left-map");
        if (req.ddr_file.empty()) throw Error("--remote-port needs --ddr-file (the DDR storage shared with the program)");
        if (!(req.max_sim_s >= 0 && req.max_sim_s <= 1e6)) throw Error("--max-sim-s must be in [0, 1e6] seconds");
        // no camera frames: the program brings its own images (cv2.VideoCapture on the board is the CPU's)
        sets.insert(sets.begin(), "camera.mode=rectified");
    } else if (!req.ddr_file.empty() || req.max_sim_s != 0) {
        throw Error("--ddr-file and --max-sim-s go with --remote-port");
    }
    if (req.video.empty() && have_inputs && (req.left.empty() || req.right.empty()))
        throw Error("--left and --right go together");
    const bool sequence = have_inputs && req.video.empty() && (is_sequence_pattern(req.left) || is_sequence_pattern(req.right));
    const bool given_maps = !req.left_map.empty() || !req.right_map.empty();
    if (given_maps && (req.left_map.empty() || req.right_map.empty())) throw Error("--left-map and --right-map go together");
    if (given_maps && !req.calib.empty()) throw Error("--calib and --left-map/--right-map are alternatives");
    if (given_maps && !have_inputs && !remote)
        throw Error("--left-map/--right-map rectify raw inputs: give --left/--right or --video (the built-in scene has its own calibration)");
    if (have_inputs && req.calib.empty() && !given_maps) {
        // a rectified pair: the camera delivers rectified frames, no remap
        sets.insert(sets.begin(), "camera.mode=rectified");
        sets.insert(sets.begin(), "remap.count=0");
    }
    if (req.design && (!req.sets.empty() || req.frames > 0 || have_inputs || remote || !req.vcd.empty() || given_maps || !req.calib.empty()))
        throw Error("run: a request with an elaborated design takes no --set, --frames, inputs, --vcd or --remote-port");
    // Everything that needs no input is checked before any input is read or
    // made (issue 11: a 4096x4096 design that does not fit was refused only
    // after 19 s and 735 MB of scene generation).
    // The design is elaborated once (typed parameters, placement, checks,
    // resource estimate) and shared by everything below.
    std::shared_ptr<const Design> elaborated = req.design;
    if (!elaborated) elaborated = std::make_shared<const Design>(elaborate(load_platform(req.platform, sets)));
    else if (!elaborated->error.empty()) throw Error(elaborated->error);
    const Design& design = *elaborated;
    if (!req.ignore_capacity) check_capacity(design);
    const Platform& plat = design.platform;
    const int w = plat.sgm.width, h = plat.sgm.height;
    if (!have_inputs) {
        // the built-in scene's own limits, named by the platform keys that set them
        const int d = plat.sgm.disparities;
        if (d < 10)
            throw Error("sgm.disparities = " + std::to_string(d) +
                        ": the built-in scene needs at least 10 (its disparities start at 8); give --left/--right for fewer");
        if (w < 64 || h < 64)
            throw Error("image.width x image.height = " + std::to_string(w) + "x" + std::to_string(h) +
                        ": the built-in scene needs at least 64x64; give --left/--right for smaller frames");
    }
    Staging stage(req.out);
    TraceOutputs::check_targets(req, stage);
    throw_if_stopped();

    RunInputs in;
    in.ddr_backing = req.ddr_file;
    if (remote) {
        const cv::Mat black(h, w, CV_8UC1, cv::Scalar(0));
        in.source = make_memory_source({{black, black}}, "remote port (no camera input)");
    } else if (!req.video.empty()) {
        in.source = make_video_source(req.video);
    } else if (sequence) {
        in.source = make_sequence_source(req.left, req.right);
    } else if (have_inputs) {
        in.source = make_pair_source({{req.left, req.right}});
    } else {
        // (the shared copy: a sweep's parent has made it once for all its points)
        const Scene scene = make_scene_shared(builtin_scene_options(w, h, plat.sgm.disparities));
        if (stage.active()) {  // its exact ground truth, for `stereo-vp eval --gt-scale 256`
            cv::Mat gt16;
            scene.gt.convertTo(gt16, CV_16U, 256.0);
            stage.image("builtin_gt_x256.png", gt16);
        }
        if (plat.camera.raw) {
            std::unique_ptr<TempFile> tmp;
            if (!stage.active()) tmp = std::make_unique<TempFile>("svp_calib_");
            const std::string calib = stage.active() ? stage.path("builtin_calibration.yml") : tmp->path();
            RawScene raw = make_raw_scene_shared(scene, calib);
            in.source = make_memory_source({{raw.left_raw, raw.right_raw}}, "built-in scene (raw, distorted)");
            const StereoMaps maps = maps_from_calibration_shared(calib);
            in.left_map = maps.left;
            in.right_map = maps.right;
            in.have_maps = true;
        } else {
            in.source = make_memory_source({{scene.left, scene.right}}, "built-in scene (rectified)");
        }
    }
    throw_if_stopped();
    if (!req.calib.empty()) {
        const StereoMaps maps = maps_from_calibration(req.calib);
        in.left_map = maps.left;
        in.right_map = maps.right;
        in.have_maps = true;
    }
    if (given_maps) {  // (a .bin is the map of a frame of the platform's size)
        in.left_map = load_map(req.left_map, w, h);
        in.right_map = load_map(req.right_map, w, h);
        in.have_maps = true;
    }
    if (in.source->size() != cv::Size(w, h))
        throw Error("input frames are " + std::to_string(in.source->size().width) + "x" +
                    std::to_string(in.source->size().height) + " but the platform is " + std::to_string(w) + "x" +
                    std::to_string(h) + " (image.width/image.height)");
    if (in.have_maps && (in.left_map.width() != w || in.left_map.height() != h))
        throw Error("rectification maps are " + std::to_string(in.left_map.width()) + "x" +
                    std::to_string(in.left_map.height()) + " but the platform is " + std::to_string(w) + "x" + std::to_string(h));
    const Resources& res = design.resources;

    // What the remap hardware sees: the maps decoded back from their DDR words
    // (only written with the images: a sweep's points skip it).
    FixedMap seen_left, seen_right;
    if (stage.active() && req.write_images && in.have_maps && plat.camera.raw) {
        const auto wl = map_to_ddr(in.left_map), wr = map_to_ddr(in.right_map);
        seen_left = map_from_ddr(wl.data(), w, h);
        seen_right = map_from_ddr(wr.data(), w, h);
    }
    const auto first = in.source->frame(0);

    const auto t0 = std::chrono::steady_clock::now();
    // the remote port's mailbox is checked before the SoC maps the DDR file
    std::unique_ptr<remote_port::Server> port;
    const double limit_s = remote && req.max_sim_s > 0 ? req.max_sim_s : 3600;
    if (remote) port = std::make_unique<remote_port::Server>(req.remote_port, uint64_t(limit_s * 1e12));
    Soc soc("soc", design, std::move(in));
    Progress progress("run", size_t(plat.firmware.frames), "frames", !req.quiet);
    const bool images = stage.active() && req.write_images;
    // each frame written as it completes: nothing per frame is kept in memory
    TraceOutputs* traced = nullptr;  // (made below: the VCD refers to the SoC's signals)
    const int top_disparity = plat.sgm.disparities - 1;
    // (the frames' files: encoded and written beside the simulation, a few frames queued at most)
    FileWriter writer(8);
    // The last frame's pixels and their two PNGs (the writer thread's alone): a
    // frame equal to the one before (a static scene such as the built-in one,
    // whose frames all repeat) is written as the same bytes without encoding
    // again, since encoding is a function of the pixels alone.
    struct Encoded {
        cv::Mat image;
        std::vector<uint8_t> values, colour;
    };
    auto last = std::make_shared<Encoded>();
    soc.on_frame = [&stage, &progress, images, &traced, top_disparity, &writer, last](size_t i, const cv::Mat& image) {
        if (traced) traced->frame_done(i + 1);
        if (images) {
            writer.put([&stage, i, top_disparity, last, m = image.clone()] {
                const bool same = !last->image.empty() && same_pixels(last->image, m);
                if (!same) last->image.release();
                char n[64];
                // the values (SPEC 1), and a colour-mapped companion with its scale
                std::snprintf(n, sizeof n, "disparity_%04zu.png", i);
                stage.write(n, [&](const std::string& p) {
                    if (!same) last->values = encode_image(p, m);
                    write_bytes(p, last->values.data(), last->values.size());
                });
                std::snprintf(n, sizeof n, "disparity_%04zu_colour.png", i);
                stage.write(n, [&](const std::string& p) {
                    if (!same) last->colour = encode_image(p, colour_disparity(m, top_disparity));
                    write_bytes(p, last->colour.data(), last->colour.size());
                });
                if (!same) last->image = m;
            });
        }
        progress.update(i + 1);
    };
    TraceOutputs traces(req, soc, stage);
    traced = &traces;
    if (remote) {
        ArmCpu* cpu = soc.cpu;
        remote_port::Server* server = port.get();
        nlohmann::json info = {{"instances", nlohmann::json::array()},
                               {"gp_read_ns", soc.platform().cpu.gp_read_ns},
                               {"gp_write_ns", soc.platform().cpu.gp_write_ns}};
        for (const IpInstance& ip : soc.instances())
            info["instances"].push_back({{"name", ip.name}, {"kind", ip.kind}, {"base", ip.base},
                                         {"gic_id", ip.irq_line >= 0 ? kIrqF2P(ip.irq_line) : -1}});
        server->set_info(info.dump());
        server->set_stop_check([] { return stop_signal() != 0; });
        Soc* s = &soc;
        // (any kind's block: a client polling a running median filter is waiting, not stalled)
        server->set_activity([s] {
            for (const Soc::HlsBlock& b : s->hls_blocks)
                if (!b.hls->ctrl.idle()) return true;
            return false;
        });
        cpu->set_firmware([cpu, server] { return server->serve(*cpu); });
    }
    try {
        // (the remote port refuses requests past its limit; the margin lets the scanout finish)
        soc.simulate(sc_core::sc_time(limit_s + 1, sc_core::SC_SEC));
    } catch (const sc_core::sc_report& e) {
        std::string msg = e.get_msg();
        for (char& c : msg)
            if (c == '\n') c = ' ';
        throw Error("simulation stopped: " + msg);
    }
    if (remote && !port->client_quit()) throw Error("the remote-port program went away without quitting");
    if (!soc.cpu->finished()) throw Error("simulation stopped before the firmware finished");
    if (!remote && soc.cpu->exit_code() != 0) throw Error("firmware exited with code " + std::to_string(soc.cpu->exit_code()));
    writer.finish();  // every frame's files written (a failed one fails the run here)
    RunStats stats;
    stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    progress.finish();
    traces.finish();
    nlohmann::json report = make_report(soc, res, stats);
    if (remote) {
        // fps as completed SGM frames per simulated second of the program's run
        const double t = port->quit_time_s();
        const size_t n = soc.completed_frames();
        report["fps"] = t > 0 ? double(n) / t : 0.0;
        report["remote_port"] = {{"requests", port->requests()},
                                 {"exit_status", soc.cpu->exit_code()},
                                 {"simulated_s", t},
                                 {"sgm_frames", n},
                                 {"fps_definition", "completed SGM frames / simulated seconds until the program quit"}};
    }
    if (quality) report["quality"] = compute_quality(*quality, report["config"], 0);
    if (is_hwh_path(req.platform)) report["config_source"] = req.platform;  // (PlatformConfig's source is YAML-only)

    if (stage.active()) {
        if (req.write_images) {
            stage.image("vga.png", soc.vga->screen());
            stage.image("camera_left_0000.png", first.first);
            stage.image("camera_right_0000.png", first.second);
            if (!seen_left.map1.empty()) {
                stage.write("remap_left_map.yml", [&](const std::string& p) { save_map(p, seen_left); });
                stage.write("remap_right_map.yml", [&](const std::string& p) { save_map(p, seen_right); });
            }
        }
        stage.text("report.json", report.dump(2) + "\n");
        std::string trace;  // firmware register accesses, one a line: time ns, R/W, address, value
        for (const RegAccess& a : soc.cpu->register_trace()) {
            char l[96];
            std::snprintf(l, sizeof l, "%.3f %c 0x%08llx 0x%08x\n", a.time.to_seconds() * 1e9, a.write ? 'W' : 'R',
                          (unsigned long long)a.addr, unsigned(a.value));
            trace += l;
        }
        stage.text("register_trace.txt", trace);
        throw_if_stopped();
        stage.commit();
    }
    throw_if_stopped();
    traces.commit();
    return report;
}

}  // namespace svp
