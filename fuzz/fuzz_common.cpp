#include "fuzz_common.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <typeinfo>
#include <cxxabi.h>
#include <fcntl.h>
#include <unistd.h>
#include "svp/golden/error.h"

namespace fs = std::filesystem;

namespace svp::fuzz {

std::vector<Target>& registry() {
    static std::vector<Target> r;
    return r;
}

int report_fd() {
    // dup'd on first use (LLVMFuzzerInitialize runs before libFuzzer applies -close_fd_mask)
    static const int fd = [] {
        const int d = dup(2);
        if (d >= 0) fcntl(d, F_SETFD, FD_CLOEXEC);
        return d >= 0 ? d : 2;
    }();
    return fd;
}

namespace {
bool g_accepted = false;
std::string g_last_refusal;
std::string g_scratch;
void remove_scratch() {
    if (g_scratch.empty()) return;
    std::error_code ec;
    fs::remove_all(g_scratch, ec);
}
bool contract_checks() {
    const char* e = std::getenv("SVP_FUZZ_CONTRACT");
    return !(e && std::string(e) == "0");
}
std::string exception_type() {
    const std::type_info* t = abi::__cxa_current_exception_type();
    if (!t) return "unknown";
    int st = 0;
    char* d = abi::__cxa_demangle(t->name(), nullptr, nullptr, &st);
    std::string s = st == 0 && d ? d : t->name();
    std::free(d);
    return s;
}
}  // namespace

const std::string& last_refusal() { return g_last_refusal; }
void note_accepted() { g_accepted = true; }
bool take_accepted() {
    const bool a = g_accepted;
    g_accepted = false;
    return a;
}

const std::string& scratch() {
    if (g_scratch.empty()) {
        std::string base;
        if (const char* e = std::getenv("SVP_FUZZ_TMP"); e && *e) base = e;
        else if (access("/dev/shm", W_OK) == 0) base = "/dev/shm";  // tmpfs: no disk writes per input
        else base = fs::temp_directory_path().string();
        // SVP_FUZZ_FIXED_DIR=1 (a seeded `make fuzz`): the folder is `base` itself. The
        // paths the code under test sees end up in its messages and string compares, and
        // libFuzzer's compare feedback steers the mutations by them: a pid or a random
        // folder name in the path made two seeded runs explore different inputs (CI of
        // stop 17 found a defect that the same seed missed here).
        const char* fixed = std::getenv("SVP_FUZZ_FIXED_DIR");
        g_scratch = fixed && std::string(fixed) == "1" ? base : base + "/svp-fuzz-" + std::to_string(getpid());
        fs::create_directories(g_scratch);
        std::atexit(remove_scratch);
    }
    return g_scratch;
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(text.data(), std::streamsize(text.size()));
    if (!f) broken("fuzz", "cannot write the scratch file " + path);
}

std::string write_input(const std::string& name, const uint8_t* data, size_t size) {
    const std::string p = scratch() + "/" + name;
    write_text(p, std::string(reinterpret_cast<const char*>(data), size));
    return p;
}

std::string fresh_dir(const std::string& name) {
    const std::string p = scratch() + "/" + name;
    std::error_code ec;
    fs::remove_all(p, ec);
    fs::create_directories(p);
    return p;
}

void broken(const char* target, const std::string& what) {
    std::string line = "svp-fuzz: " + std::string(target) + ": " + what;
    for (char& c : line)
        if (c == '\n' || c == '\r') c = '|';
    line += "\n";
    if (write(report_fd(), line.data(), line.size()) < 0) {
    }
    std::abort();
}

bool refusal_ok(const char* target, const std::function<void()>& f, const std::string& must_name) {
    try {
        f();
        return true;
    } catch (const Error& e) {
        g_last_refusal = e.what();
        if (!contract_checks()) return false;
        const std::string m = e.what();
        g_last_refusal = m;
        if (m.empty()) broken(target, "svp::Error with an empty message");
        if (m.find('\n') != std::string::npos || m.find('\r') != std::string::npos)
            broken(target, "svp::Error message is not one line: " + m);
        if (!must_name.empty() && m.find(must_name) == std::string::npos &&
            m.find(fs::path(must_name).filename().string()) == std::string::npos)
            broken(target, "svp::Error message does not name " + must_name + ": " + m);
        return false;
    } catch (const std::exception& e) {
        if (!contract_checks()) return false;
        broken(target, "escaped " + exception_type() + " (not svp::Error): " + e.what());
    } catch (...) {
        if (!contract_checks()) return false;
        broken(target, "escaped " + exception_type() + " (not a std::exception)");
    }
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
    std::vector<std::string> parts;
    const std::string mark = "\n" + sep + "\n";
    size_t from = 0;
    for (;;) {
        const size_t at = s.find(mark, from);
        if (at == std::string::npos) {
            parts.push_back(s.substr(from));
            return parts;
        }
        parts.push_back(s.substr(from, at - from + 1));  // keep the part's last newline
        from = at + mark.size();
    }
}

}  // namespace svp::fuzz
