// A stand-in for `stereo-vp run ... --out DIR` in the scenario fuzz target:
// copies the files of a real run of the tiny design ($SVP_FUZZ_FAKE_RUN_FIXTURE,
// made once per fuzzer process by fuzz/tiny.h) into DIR, so that
// `regress` gets to compare a scenario's references without simulating
// (an exec of this is ~1 ms, a simulation ~1 s). Built without sanitizers.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    const char* fixture = std::getenv("SVP_FUZZ_FAKE_RUN_FIXTURE");
    const char* out = nullptr;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--out") == 0) out = argv[i + 1];
    if (!fixture || !out) {
        std::fprintf(stderr, "svp-fuzz-fake-run: needs SVP_FUZZ_FAKE_RUN_FIXTURE and --out DIR\n");
        return 2;
    }
    std::error_code ec;
    fs::create_directories(out, ec);
    fs::copy(fixture, out, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) {
        std::fprintf(stderr, "svp-fuzz-fake-run: %s\n", ec.message().c_str());
        return 1;
    }
    return 0;
}
