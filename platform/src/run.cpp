#include "run.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>
#include "hwh.h"
#include "report.h"
#include "resources.h"
#include "soc.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"
#include "svp/golden/scene.h"
#include "svp/vp/timeline.h"

namespace fs = std::filesystem;

namespace svp {

std::string default_platform_file() {
    for (const char* p : {SVP_PLATFORM_DIR "/zedboard.yml", "platform/zedboard.yml"})
        if (fs::is_regular_file(p)) return p;
    return "";
}

PlatformConfig load_platform(const std::string& path, const std::vector<std::string>& sets) {
    if (is_hwh_path(path)) return load_hwh(path, sets);  // a Vivado hardware handoff
    return PlatformConfig::load(path.empty() ? default_platform_file() : path, sets);
}

namespace {

// Output folder written all-or-nothing: files go to a hidden staging folder
// that is moved into place only when the run succeeded.
class Staging {
  public:
    explicit Staging(const std::string& out) : out_(out) {
        if (out.empty()) return;
        fs::path p = fs::absolute(out);
        if (fs::exists(p) && !fs::is_directory(p)) throw Error(out + ": exists and is not a folder");
        const fs::path parent = p.parent_path();
        // SPEC 12a: a run creates missing parent folders (`make run` writes out/run on a fresh clone)
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (!fs::is_directory(parent)) throw Error(out + ": cannot create the parent folder " + parent.string());
        dir_ = parent / ("." + p.filename().string() + ".partial-" + std::to_string(getpid()));
        fs::remove_all(dir_);
        fs::create_directory(dir_);
    }
    ~Staging() {
        if (!dir_.empty()) fs::remove_all(dir_);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    bool active() const { return !dir_.empty(); }
    void commit() {
        if (dir_.empty()) return;
        fs::create_directories(out_);
        for (const auto& e : fs::directory_iterator(dir_)) fs::rename(e.path(), fs::path(out_) / e.path().filename());
        fs::remove_all(dir_);
        dir_.clear();
    }

  private:
    std::string out_;
    fs::path dir_;
};

// --vcd / --timeline: each written under a hidden name next to its target
// and renamed into place by commit(), so a failed run leaves neither behind.
// Made after the Soc (the VCD refers to its signals) and destroyed before it.
class TraceOutputs {
  public:
    TraceOutputs(const RunRequest& req, Soc& soc) : soc_(soc) {
        // both targets checked before anything is created
        std::string base;
        if (!req.vcd.empty()) {
            const std::string v = req.vcd;
            vcd_ = v.size() >= 4 && v.compare(v.size() - 4, 4, ".vcd") == 0 ? v : v + ".vcd";
            base = hidden(vcd_);  // SystemC appends ".vcd"
        }
        if (!req.timeline.empty()) {
            timeline_ = req.timeline;
            timeline_tmp_ = hidden(timeline_);
        }
        if (!req.vcd.empty()) {
            vcd_tmp_ = base + ".vcd";
            tf_ = sc_core::sc_create_vcd_trace_file(base.c_str());
            if (!tf_) throw Error(vcd_ + ": cannot write the VCD");
            // (quietly: the report may be JSON on stdout)
            sc_core::sc_report_handler::set_actions("tracing timescale unit set", sc_core::SC_DO_NOTHING);
            tf_->set_time_unit(1, sc_core::SC_PS);
            auto hls = [&](const sc_core::sc_module& m, HlsCtrl& c, const sc_core::sc_signal<bool>& busy) {
                const std::string n = m.name();
                sc_core::sc_trace(tf_, c.ap_start, n + ".ap_start");
                sc_core::sc_trace(tf_, c.ap_done, n + ".ap_done");
                sc_core::sc_trace(tf_, c.ap_idle, n + ".ap_idle");
                sc_core::sc_trace(tf_, c.ap_ready, n + ".ap_ready");
                sc_core::sc_trace(tf_, c.interrupt, n + ".interrupt");
                sc_core::sc_trace(tf_, busy, n + ".busy");
            };
            for (auto& r : soc.remaps) hls(*r, r->ctrl, r->busy);
            for (auto& s : soc.sgms) hls(*s, s->ctrl, s->busy);
            const std::string vn = soc.vga->name();
            sc_core::sc_trace(tf_, soc.vga->hsync, vn + ".hsync");
            sc_core::sc_trace(tf_, soc.vga->vsync, vn + ".vsync");
            sc_core::sc_trace(tf_, soc.vga->fetching, vn + ".fetching");
            sc_core::sc_trace(tf_, soc.camera->irq, std::string(soc.camera->name()) + ".irq");
        }
        if (!req.timeline.empty()) {
            tl_ = std::make_unique<Timeline>();
            Timeline::install(tl_.get());
        }
    }
    ~TraceOutputs() {
        close();
        std::error_code ec;
        if (!vcd_tmp_.empty()) fs::remove(vcd_tmp_, ec);
        if (!timeline_tmp_.empty()) fs::remove(timeline_tmp_, ec);
    }
    // After the simulation: closes the VCD, adds the frame marks and writes the timeline (still hidden).
    void finish() {
        close();
        if (!tl_) return;
        const std::string fr = "frames";
        int i = 0;
        for (const sc_core::sc_time& t : soc_.camera->capture_times())
            tl_->instant(fr, "camera", "capture " + std::to_string(i++), t);
        i = 0;
        for (const DisparityFrame& f : soc_.frames()) tl_->instant(fr, "disparity", "disparity " + std::to_string(i++) + " done", f.done);
        for (const ScanoutEvent& e : soc_.vga->scanouts())
            tl_->instant(fr, "vga", "scanout of camera frame " + std::to_string(e.tag.seq), e.time);
        tl_->write(timeline_tmp_);
    }
    void commit() {
        if (!vcd_tmp_.empty()) fs::rename(vcd_tmp_, vcd_);
        if (!timeline_tmp_.empty()) fs::rename(timeline_tmp_, timeline_);
        vcd_tmp_.clear();
        timeline_tmp_.clear();
    }

  private:
    static std::string hidden(const std::string& target) {
        const fs::path p = fs::absolute(target);
        if (fs::is_directory(p)) throw Error(target + ": is a folder");
        if (!fs::is_directory(p.parent_path())) throw Error(target + ": parent folder " + p.parent_path().string() + " does not exist");
        return (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(getpid()))).string();
    }
    void close() {
        if (tf_) sc_core::sc_close_vcd_trace_file(tf_);
        tf_ = nullptr;
        if (tl_) Timeline::install(nullptr);
    }

    Soc& soc_;
    sc_core::sc_trace_file* tf_ = nullptr;
    std::unique_ptr<Timeline> tl_;
    std::string vcd_, vcd_tmp_, timeline_, timeline_tmp_;
};

}  // namespace

nlohmann::json run_platform(const RunRequest& req) {
    std::vector<std::string> sets = req.sets;
    if (!req.vcd.empty()) sets.insert(sets.begin(), "vga.trace_lines=true");  // hsync in the VCD; an explicit --set wins
    if (req.frames > 0) sets.push_back("firmware.frames=" + std::to_string(req.frames));
    if (!req.video.empty() && (!req.left.empty() || !req.right.empty()))
        throw Error("--video and --left/--right are alternatives");
    const bool have_inputs = !req.left.empty() || !req.right.empty() || !req.video.empty();
    if (req.video.empty() && have_inputs && (req.left.empty() || req.right.empty()))
        throw Error("--left and --right go together");
    if (have_inputs && req.calib.empty()) {
        // a rectified pair: the camera delivers rectified frames, no remap
        sets.insert(sets.begin(), "camera.mode=rectified");
        sets.insert(sets.begin(), "remap.count=0");
    }
    PlatformConfig cfg = load_platform(req.platform, sets);
    Staging stage(req.out);

    RunInputs in;
    const int w = int(cfg.integer("image.width")), h = int(cfg.integer("image.height"));
    if (!req.video.empty()) {
        in.source = make_video_source(req.video);
    } else if (have_inputs && req.left.find('%') != std::string::npos) {
        in.source = make_sequence_source(req.left, req.right);
    } else if (have_inputs) {
        in.source = make_pair_source({{req.left, req.right}});
    } else {
        // (the shared copy: a sweep's parent has made it once for all its points)
        const Scene scene = make_scene_shared(builtin_scene_options(w, h, int(cfg.integer("sgm.disparities"))));
        if (stage.active()) {  // its exact ground truth, for `stereo-vp eval --gt-scale 256`
            cv::Mat gt16;
            scene.gt.convertTo(gt16, CV_16U, 256.0);
            write_image(stage.path("builtin_gt_x256.png"), gt16);
        }
        if (cfg.text("camera.mode") == "raw") {
            const std::string calib = stage.active() ? stage.path("builtin_calibration.yml")
                                                     : (fs::temp_directory_path() / ("svp_calib_" + std::to_string(getpid()) + ".yml")).string();
            RawScene raw = make_raw_scene_shared(scene, calib);
            in.source = make_memory_source({{raw.left_raw, raw.right_raw}}, "built-in scene (raw, distorted)");
            const StereoMaps maps = maps_from_calibration_shared(calib);
            in.left_map = maps.left;
            in.right_map = maps.right;
            in.have_maps = true;
            if (!stage.active()) fs::remove(calib);
        } else {
            in.source = make_memory_source({{scene.left, scene.right}}, "built-in scene (rectified)");
        }
    }
    if (!req.calib.empty()) {
        const StereoMaps maps = maps_from_calibration(req.calib);
        in.left_map = maps.left;
        in.right_map = maps.right;
        in.have_maps = true;
    }
    if (in.source->size() != cv::Size(w, h))
        throw Error("input frames are " + std::to_string(in.source->size().width) + "x" +
                    std::to_string(in.source->size().height) + " but the platform is " + std::to_string(w) + "x" +
                    std::to_string(h) + " (image.width/image.height)");
    if (in.have_maps && (in.left_map.width() != w || in.left_map.height() != h))
        throw Error("rectification maps are " + std::to_string(in.left_map.width()) + "x" +
                    std::to_string(in.left_map.height()) + " but the platform is " + std::to_string(w) + "x" + std::to_string(h));
    try {
        check_platform(cfg);
    } catch (const Error& e) {
        // the capacity check is the last one check_platform makes: every
        // other check has passed when it is the one that threw
        if (!req.ignore_capacity || std::string(e.what()).rfind("the design does not fit the device: ", 0) != 0) throw;
    }
    const Resources res = estimate_resources(cfg);

    // What the remap hardware sees: the maps decoded back from their DDR words
    // (only written with the images: a sweep's points skip it).
    FixedMap seen_left, seen_right;
    if (stage.active() && req.write_images && in.have_maps && cfg.text("camera.mode") == "raw") {
        const auto wl = map_to_ddr(in.left_map), wr = map_to_ddr(in.right_map);
        seen_left = map_from_ddr(wl.data(), w, h);
        seen_right = map_from_ddr(wr.data(), w, h);
    }
    const auto first = in.source->frame(0);

    const auto t0 = std::chrono::steady_clock::now();
    Soc soc("soc", cfg, std::move(in));
    TraceOutputs traces(req, soc);
    try {
        soc.simulate(sc_core::sc_time(3600, sc_core::SC_SEC));
    } catch (const sc_core::sc_report& e) {
        std::string msg = e.get_msg();
        for (char& c : msg)
            if (c == '\n') c = ' ';
        throw Error("simulation stopped: " + msg);
    }
    if (!soc.cpu->finished()) throw Error("simulation stopped before the firmware finished");
    if (soc.cpu->exit_code() != 0) throw Error("firmware exited with code " + std::to_string(soc.cpu->exit_code()));
    RunStats stats;
    stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    traces.finish();
    nlohmann::json report = make_report(soc, res, stats);
    if (is_hwh_path(req.platform)) report["config_source"] = req.platform;  // (PlatformConfig's source is YAML-only)

    if (stage.active()) {
        if (req.write_images) {
            int i = 0;
            for (const DisparityFrame& f : soc.frames()) {
                char n[64];
                std::snprintf(n, sizeof n, "disparity_%04d.png", i++);
                write_image(stage.path(n), f.image);
            }
            write_image(stage.path("vga.png"), soc.vga->screen());
            write_image(stage.path("camera_left_0000.png"), first.first);
            write_image(stage.path("camera_right_0000.png"), first.second);
            if (!seen_left.map1.empty()) {
                save_map(stage.path("remap_left_map.yml"), seen_left);
                save_map(stage.path("remap_right_map.yml"), seen_right);
            }
        }
        write_text(stage.path("report.json"), report.dump(2) + "\n");
        std::string trace;  // firmware register accesses, one a line: time ns, R/W, address, value
        for (const RegAccess& a : soc.cpu->register_trace()) {
            char l[96];
            std::snprintf(l, sizeof l, "%.3f %c 0x%08llx 0x%08x\n", a.time.to_seconds() * 1e9, a.write ? 'W' : 'R',
                          (unsigned long long)a.addr, unsigned(a.value));
            trace += l;
        }
        write_text(stage.path("register_trace.txt"), trace);
        stage.commit();
    }
    traces.commit();
    return report;
}

}  // namespace svp
