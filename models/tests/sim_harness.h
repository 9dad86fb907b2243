#pragma once
// Unit tests of single SystemC models. SystemC elaborates once per process,
// so each test builds its little testbench in a forked child, runs `body` in
// an SC_THREAD and reports the failed checks back as text.
#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <systemc>

namespace svp::test {

struct Checks {
    std::string failures;
    void check(bool ok, const std::string& what) {
        if (!ok) failures += what + "\n";
    }
};

// build(): instantiate modules (elaboration); body(checks): runs in a thread.
inline std::string in_sim(const std::function<std::shared_ptr<void>()>& build,
                          const std::function<void(Checks&)>& body) {
    char tmpl[] = "/tmp/svp_unit_XXXXXX";
    close(mkstemp(tmpl));
    const std::string path = tmpl;
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        Checks c;
        try {
            auto keep = build();
            sc_core::sc_spawn([&] { body(c); sc_core::sc_stop(); }, "testbody");
            sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
            sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_SEC));
        } catch (const std::exception& e) {
            c.failures += std::string("exception: ") + e.what() + "\n";
        }
        std::ofstream(path) << (c.failures.empty() ? "OK" : c.failures);
        std::fflush(nullptr);
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    std::remove(path.c_str());
    if (!WIFEXITED(status)) return "child crashed";
    return ss.str() == "OK" ? "" : ss.str();
}

}  // namespace svp::test
