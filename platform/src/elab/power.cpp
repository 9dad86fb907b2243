#include "elab/power.h"
#include "elab/ip_kind.h"

#include <algorithm>
#include <filesystem>
#include <yaml-cpp/yaml.h>
#include "svp/golden/error.h"

namespace svp {

PowerModel load_power_model() {
    const std::string path = resource_model_file();
    if (!std::filesystem::is_regular_file(path)) throw Error("no power model " + path);
    const YAML::Node n = YAML::LoadFile(path)["power"];
    if (!n) throw Error(path + ": no 'power' section");
    auto get = [&](const char* k) {
        if (!n[k]) throw Error(path + ": power." + k + " missing");
        return n[k].as<double>();
    };
    PowerModel pm;
    pm.lut_uw_per_mhz = get("lut_uw_per_mhz");
    pm.ff_uw_per_mhz = get("ff_uw_per_mhz");
    pm.bram36_uw_per_mhz = get("bram36_uw_per_mhz");
    pm.dsp_uw_per_mhz = get("dsp_uw_per_mhz");
    pm.idle = get("idle");
    pm.ps_static_w = get("ps_static_w");
    pm.cpu_mw_per_mhz = get("cpu_mw_per_mhz");
    pm.cpu_idle = get("cpu_idle");
    pm.ddr_w_per_dq_bit = get("ddr_w_per_dq_bit");
    pm.ddr_nj_per_byte = get("ddr_nj_per_byte");
    return pm;
}

double module_dynamic_w(const PowerModel& pm, const ModuleResources& m, double mhz, double activity) {
    const double full_uw_per_mhz = m.lut * pm.lut_uw_per_mhz + m.ff * pm.ff_uw_per_mhz +
                                   m.bram18 / 2.0 * pm.bram36_uw_per_mhz + m.dsp * pm.dsp_uw_per_mhz;
    const double a = std::clamp(activity, 0.0, 1.0);
    return mhz * full_uw_per_mhz * 1e-6 * (pm.idle + (1 - pm.idle) * a);
}

nlohmann::json power_report(const Soc& soc, const Resources& res, const Throughput& tp) {
    const PowerModel pm = load_power_model();
    const double fps = tp.fps;
    const double f_pl = soc.pl_clock.mhz();
    // Activities at the design's frame rate (elab/throughput.h): a block's busy
    // time per run x its runs per second, the time-driven camera and VGA at their
    // own rates. Not the busy fraction of the whole simulation, which the run's
    // start (the first frame's capture and remap, nothing yet to overlap) dilutes,
    // and which made a one-frame run's power differ from a three-frame one's.
    nlohmann::json mods = nlohmann::json::array();
    double pl_dyn = 0;
    for (const ModuleResources& m : res.modules) {
        double mhz = f_pl, a = 0;
        std::string from;
        if (const IpKind* k = find_ip_kind(m.kind)) {  // an IP instance: its kind's activity
            if (k->activity.continuous) {
                if (k->activity.mhz > 0) mhz = k->activity.mhz;
                a = 1;
            } else {
                a = tp.block_activity(m.name);
            }
            from = k->activity.from;
        } else if (m.kind == "smartconnect") {
            a = tp.interconnect_activity(m.name);
            from = "data path busy per frame x frame rate, + the VGA's per refresh";
        } else {
            from = "idle (register accesses only)";
        }
        const double p = module_dynamic_w(pm, m, mhz, a);
        pl_dyn += p;
        mods.push_back({{"name", m.name}, {"clock_mhz", mhz}, {"activity", a}, {"activity_from", from}, {"dynamic_w", p}});
    }
    const double pl_static = res.device.static_w;
    const double pl = pl_static + pl_dyn;

    // PS: static, ARM scaled by the fraction of time it was not in WFI, DDR, camera
    const Platform& cfg = soc.platform();
    const double cpu_mhz = cfg.cpu.cpu_mhz;
    const double cpu_active = tp.cpu_active;
    const double ps_cpu = cpu_mhz * pm.cpu_mw_per_mhz * 1e-3 * (pm.cpu_idle + (1 - pm.cpu_idle) * cpu_active);
    const double ddr_bytes_s = tp.ddr_bytes_per_s;
    const double ddr_static = cfg.ddr.bus_bits * pm.ddr_w_per_dq_bit;
    const double ddr_dyn = ddr_bytes_s * pm.ddr_nj_per_byte * 1e-9;
    const double camera = cfg.camera.power_w;
    const double ps = pm.ps_static_w + ps_cpu + ddr_static + ddr_dyn + camera;
    const double total = pl + ps;

    nlohmann::json j;
    j["pl"] = pl;
    j["ps"] = ps;  // PS + DDR + camera (the paper's "ARM + camera")
    j["total"] = total;
    j["pl_static"] = pl_static;
    j["pl_dynamic"] = pl_dyn;
    j["ps_static"] = pm.ps_static_w;
    j["ps_cpu"] = ps_cpu;
    j["cpu_active_fraction"] = cpu_active;
    j["ddr"] = ddr_static + ddr_dyn;
    j["ddr_static"] = ddr_static;
    j["ddr_dynamic"] = ddr_dyn;
    j["ddr_mb_s"] = ddr_bytes_s / 1e6;
    j["camera"] = camera;
    j["modules"] = mods;
    j["fps"] = fps;
    j["fps_measured"] = tp.measured;  // false: at the bound of a run too short to measure (elab/throughput.h)
    j["energy_per_frame_mj"] = fps > 0 ? nlohmann::json(total / fps * 1e3) : nlohmann::json(nullptr);
    j["pl_energy_per_frame_mj"] = fps > 0 ? nlohmann::json(pl / fps * 1e3) : nlohmann::json(nullptr);
    j["coefficients"] = {{"lut_uw_per_mhz", pm.lut_uw_per_mhz}, {"ff_uw_per_mhz", pm.ff_uw_per_mhz},
                         {"bram36_uw_per_mhz", pm.bram36_uw_per_mhz}, {"dsp_uw_per_mhz", pm.dsp_uw_per_mhz},
                         {"idle", pm.idle}, {"ps_static_w", pm.ps_static_w}, {"cpu_mw_per_mhz", pm.cpu_mw_per_mhz},
                         {"cpu_idle", pm.cpu_idle}, {"ddr_w_per_dq_bit", pm.ddr_w_per_dq_bit},
                         {"ddr_nj_per_byte", pm.ddr_nj_per_byte}};
    j["model"] = "activity-based: PL static (device) + per-module f x resources x coefficient x (idle + (1-idle) x busy); "
                 "PS static + ARM x active fraction + DDR (bus width, bytes moved) + camera; "
                 "coefficients in platform/devices/resource_model.yml";
    return j;
}

}  // namespace svp
