// svp-fuzz-replay TARGET [--seeds] FILE|DIR...: runs fuzz target TARGET on
// stored inputs, in an ordinary build (no libFuzzer). CTest runs it on every
// file of fuzz/regressions/TARGET/ (inputs the fuzzers found, kept fixed) and
// on the generated seed corpus. With --seeds, a file whose name starts with
// "ok-" (a file the project itself wrote) must be accepted by the loader.
// A broken rule aborts (fuzz_common.h), so the test fails.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>
#include <sys/resource.h>
#include "fuzz_common.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define SVP_REPLAY_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SVP_REPLAY_SANITIZED 1
#endif

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    auto& reg = svp::fuzz::registry();
    if (argc < 3) {
        std::fprintf(stderr, "usage: svp-fuzz-replay TARGET [--seeds] FILE|DIR...\ntargets:");
        for (const auto& t : reg) std::fprintf(stderr, " %s", t.name);
        std::fprintf(stderr, "\n");
        return 2;
    }
    const auto it = std::find_if(reg.begin(), reg.end(), [&](const svp::fuzz::Target& t) { return std::strcmp(t.name, argv[1]) == 0; });
    if (it == reg.end()) {
        std::fprintf(stderr, "svp-fuzz-replay: no target '%s'\n", argv[1]);
        return 2;
    }
#ifndef SVP_REPLAY_SANITIZED
    // What libFuzzer's -rss_limit_mb does in `make fuzz`: a reproducer of
    // unbounded memory must fail here too, not swap (sanitizers reserve
    // terabytes of shadow, so only without them).
    const rlimit lim{rlim_t(4) << 30, rlim_t(4) << 30};
    setrlimit(RLIMIT_AS, &lim);
#endif
    bool seeds = false;
    std::vector<fs::path> files;
    for (int i = 2; i < argc; ++i) {
        if (std::strcmp(argv[i], "--seeds") == 0) {
            seeds = true;
            continue;
        }
        const fs::path p = argv[i];
        if (fs::is_directory(p)) {
            std::vector<fs::path> in;
            for (const auto& e : fs::directory_iterator(p))
                if (e.is_regular_file()) in.push_back(e.path());
            std::sort(in.begin(), in.end());
            files.insert(files.end(), in.begin(), in.end());
        } else if (fs::is_regular_file(p)) {
            files.push_back(p);
        } else {
            std::fprintf(stderr, "svp-fuzz-replay: %s: no such file\n", argv[i]);
            return 2;
        }
    }
    if (files.empty()) {
        std::fprintf(stderr, "svp-fuzz-replay: no input files\n");
        return 2;
    }
    if (it->init) it->init();
    int bad = 0, accepted = 0;
    for (const fs::path& f : files) {
        std::ifstream in(f, std::ios::binary);
        const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "replay %s %s (%zu bytes)\n", it->name, f.string().c_str(), data.size());
        it->run(reinterpret_cast<const uint8_t*>(data.data()), data.size());
        const bool ok = svp::fuzz::take_accepted();
        accepted += ok;
        if (seeds && f.filename().string().rfind("ok-", 0) == 0 && !ok) {
            std::fprintf(stderr, "svp-fuzz-replay: %s: the project's own file was refused: %s\n", f.string().c_str(),
                         svp::fuzz::last_refusal().c_str());
            ++bad;
        }
    }
    std::fprintf(stderr, "svp-fuzz-replay: %s: %zu input(s), %d accepted, %zu refused cleanly%s\n", it->name, files.size(),
                 accepted, files.size() - accepted, bad ? ", SEED REFUSED" : "");
    return bad ? 1 : 0;
}
