#pragma once
// SystemC elaborates once per process, so every simulation in a test runs
// in a forked child; the report (or the error text) comes back as JSON.
#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <nlohmann/json.hpp>
#include "run.h"
#include "svp/golden/error.h"

namespace svp::test {

// Runs `body` in a child; returns {"ok": true, "report": ...} or {"ok": false, "error": "..."}.
inline nlohmann::json in_child(const std::function<nlohmann::json()>& body) {
    char tmpl[] = "/tmp/svp_child_XXXXXX";
    const int fd = mkstemp(tmpl);
    close(fd);
    const std::string path = tmpl;
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        nlohmann::json out;
        try {
            out = {{"ok", true}, {"report", body()}};
        } catch (const std::exception& e) {
            out = {{"ok", false}, {"error", e.what()}};
        }
        std::ofstream(path) << out.dump();
        std::fflush(nullptr);
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    std::remove(path.c_str());
    if (!WIFEXITED(status) || ss.str().empty()) return {{"ok", false}, {"error", "child crashed"}};
    return nlohmann::json::parse(ss.str());
}

inline nlohmann::json run_child(const RunRequest& req) {
    return in_child([req] { return run_platform(req); });
}

}  // namespace svp::test
