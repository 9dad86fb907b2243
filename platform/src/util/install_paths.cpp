#include "util/install_paths.h"

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#ifndef SVP_DATADIR_REL
#define SVP_DATADIR_REL "../share/stereo-vp"
#endif

namespace fs = std::filesystem;

namespace svp {

const char* const kSharedDefaultHelp =
    "default $SVP_SHARED_DIR, else for a build-tree binary the shared/ folder beside the sources; "
    "an installed stereo-vp has no default";

std::string exe_dir() {
    char buf[4096];
    const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) return "";
    return fs::path(std::string(buf, size_t(n))).parent_path().string();
}

namespace {
struct Layout {
    std::string dir;
    bool installed = false;
};
const Layout& layout() {
    static const Layout l = [] {
        Layout r;
        const std::string e = exe_dir();
        if (!e.empty()) {
            const fs::path d = (fs::path(e) / SVP_DATADIR_REL).lexically_normal();
            std::error_code ec;
            if (fs::is_regular_file(d / "zedboard.yml", ec)) {
                r.dir = d.string();
                r.installed = true;
                return r;
            }
        }
        r.dir = SVP_PLATFORM_DIR;
        return r;
    }();
    return l;
}
}  // namespace

const std::string& platform_data_dir() { return layout().dir; }
const std::string& source_dir() {
    static const std::string d = fs::path(SVP_PLATFORM_DIR).parent_path().string();
    return d;
}
bool installed_layout() { return layout().installed; }

std::string default_shared_dir() {
    if (const char* e = std::getenv("SVP_SHARED_DIR"); e && *e) return e;
    if (installed_layout()) return "";
    return SVP_SHARED_DIR;
}

}  // namespace svp
