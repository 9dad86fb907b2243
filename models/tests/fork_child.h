#pragma once
// SystemC elaborates once per process: tests that simulate run in a forked
// child. `body` runs there; the text it returns comes back to the parent
// (through a temp file), or nothing when the child crashed.
#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>

namespace svp::test {

inline std::optional<std::string> in_fork(const std::function<std::string()>& body) {
    char tmpl[] = "/tmp/svp_child_XXXXXX";
    close(mkstemp(tmpl));
    const std::string path = tmpl;
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        const std::string out = body();
        std::ofstream(path) << out;
        std::fflush(nullptr);
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    std::remove(path.c_str());
    if (!WIFEXITED(status) || ss.str().empty()) return std::nullopt;
    return ss.str();
}

}  // namespace svp::test
