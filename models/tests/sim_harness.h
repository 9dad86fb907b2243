#pragma once
// Unit tests of single SystemC models: each test builds its little testbench
// in a forked child (tests/fork_child.h), runs `body` in an SC_THREAD and
// reports the failed checks back as text.
#include <functional>
#include <memory>
#include <string>
#include <systemc>
#include "tests/fork_child.h"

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
    const auto out = in_fork([&] {
        Checks c;
        try {
            auto keep = build();
            sc_core::sc_spawn([&] { body(c); sc_core::sc_stop(); }, "testbody");
            sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
            sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_SEC));
        } catch (const std::exception& e) {
            c.failures += std::string("exception: ") + e.what() + "\n";
        }
        return c.failures.empty() ? std::string("OK") : c.failures;
    });
    if (!out) return "child crashed";
    return *out == "OK" ? "" : *out;
}

}  // namespace svp::test
