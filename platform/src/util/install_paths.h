#pragma once
// Where an installed or a build-tree stereo-vp finds its files (issue 24 item 1).
//   installed: PREFIX/bin/stereo-vp reads PREFIX/share/stereo-vp/ (zedboard.yml, zc706.yml,
//              devices/, profiles/), found relative to /proc/self/exe, so a package unpacked
//              into any root works from there;
//   build tree: the platform/ folder of the sources (SVP_PLATFORM_DIR, compiled in).
#include <string>

namespace svp {

// The running executable's folder ("" when /proc/self/exe cannot be read).
std::string exe_dir();
// PREFIX/share/stereo-vp beside an installed executable, else the sources' platform/ folder.
const std::string& platform_data_dir();
// The sources' folder this binary was built from (the project root: traces/, platform/...).
// Compiled into install_paths.cpp alone, so no other object's flags name a worktree's path
// (ccache hits across checkouts).
const std::string& source_dir();
// True when platform_data_dir() is the installed one.
bool installed_layout();
// The default of --shared (the reference data): $SVP_SHARED_DIR when set, else for a
// build-tree binary the shared/ folder beside the sources, else "" (installed: none).
std::string default_shared_dir();
// The help text of --shared's default (static: the man page is made from --help).
extern const char* const kSharedDefaultHelp;

}  // namespace svp
