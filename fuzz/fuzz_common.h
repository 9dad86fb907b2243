#pragma once
// Shared by every fuzz target (fuzz/*.cpp). A target is written once with
// SVP_FUZZ_TARGET(name) and built two ways:
//   - with libFuzzer (SVP_FUZZ=ON, clang): fuzz/svp-fuzz-<name>, whose entry is
//     LLVMFuzzerTestOneInput;
//   - into build/fuzz/svp-fuzz-replay (every build): `svp-fuzz-replay NAME FILE...`
//     runs the same code on stored inputs, the CTest replay of fuzz/regressions/.
//
// The harnesses call the real loaders. A loader that needs a file gets the
// input written to a per-process scratch folder (in /dev/shm when there is
// one). What counts as a finding, besides what the sanitizers and libFuzzer
// catch (memory errors, UB, leaks, timeouts, memory over -rss_limit_mb):
// the rule of issue 11 for bad input, checked by refusal_ok():
//   - a loader refuses with svp::Error, no other exception escapes
//     (a std::bad_alloc, YAML::Exception, cv::Exception, json::exception,
//     std::out_of_range... means a check is missing);
//   - its message is one non-empty line;
//   - for a file, the message names the file.
// A broken rule aborts (a crash for libFuzzer, a failed test for CTest) with
// one line saying which rule. SVP_FUZZ_CONTRACT=0 in the environment turns
// these checks off (memory errors, hangs and leaks only).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace svp::fuzz {

using TargetFn = int (*)(const uint8_t* data, size_t size);
using InitFn = void (*)();

struct Target {
    const char* name;
    TargetFn run;
    InitFn init;  // may be null
};
std::vector<Target>& registry();
struct Register {
    Register(const char* name, TargetFn run, InitFn init) { registry().push_back({name, run, init}); }
};

// Per-process scratch folder: $SVP_FUZZ_TMP, else /dev/shm, else $TMPDIR or
// /tmp; "<base>/svp-fuzz-<pid>", created on first use, removed at exit.
const std::string& scratch();
// Writes `data` to scratch()/name (replacing it) and returns the path.
std::string write_input(const std::string& name, const uint8_t* data, size_t size);
void write_text(const std::string& path, const std::string& text);
// Empties scratch()/name (a folder) and returns its path.
std::string fresh_dir(const std::string& name);

// Runs `f`; a svp::Error is a clean refusal when its message is one
// non-empty line that contains `must_name` (when not empty). Anything else
// that escapes, or a bad message, aborts naming `target` and the rule
// broken. Returns true when f returned, false when it refused cleanly.
bool refusal_ok(const char* target, const std::function<void()>& f, const std::string& must_name = "");

// The split of an input into parts at a separator line ("\n" SEP "\n").
std::vector<std::string> split(const std::string& s, const std::string& sep);

// A harness calls this when the loader under test accepted the input (the
// replay of the seed corpus checks that the project's own files are accepted).
void note_accepted();
bool take_accepted();  // and resets
// The message of the last clean refusal (for the replay's report).
const std::string& last_refusal();

[[noreturn]] void broken(const char* target, const std::string& what);

// Output of the harness itself (contract failures) goes here: the real
// stderr, saved before libFuzzer's -close_fd_mask silences the target's.
int report_fd();

}  // namespace svp::fuzz

#define SVP_FUZZ_CAT2(a, b) a##b
#define SVP_FUZZ_CAT(a, b) SVP_FUZZ_CAT2(a, b)

#ifdef SVP_FUZZ_REPLAY
// Into the replay driver: registered by name.
#define SVP_FUZZ_TARGET(NAME, INIT)                                                                     \
    static int SVP_FUZZ_CAT(svp_fuzz_one_, NAME)(const uint8_t* data, size_t size);                   \
    static const ::svp::fuzz::Register SVP_FUZZ_CAT(svp_fuzz_reg_, NAME)(#NAME, SVP_FUZZ_CAT(svp_fuzz_one_, NAME), \
                                                                          INIT);                        \
    static int SVP_FUZZ_CAT(svp_fuzz_one_, NAME)(const uint8_t* data, size_t size)
#else
// A libFuzzer executable of its own.
#define SVP_FUZZ_TARGET(NAME, INIT)                                                                     \
    extern "C" int LLVMFuzzerInitialize(int*, char***) {                                              \
        ::svp::fuzz::report_fd();                                                                      \
        ::svp::fuzz::InitFn svp_fuzz_init_fn = INIT;                                                   \
        if (svp_fuzz_init_fn) svp_fuzz_init_fn();                                                      \
        return 0;                                                                                      \
    }                                                                                                  \
    extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
#endif
