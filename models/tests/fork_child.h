#pragma once
// SystemC elaborates once per process: tests that simulate run in a forked
// child, through the process pool the sweep and regress use
// (platform/src/util/process_pool.h). `body` runs there; the text it returns
// comes back to the parent (through the child's output memfd), or nothing
// when the child crashed. The child's messages are copied to stderr.
#include <functional>
#include <optional>
#include <string>
#include "util/process_pool.h"

namespace svp::test {

inline std::optional<std::string> in_fork(const std::function<std::string()>& body) {
    const ChildResult r = ProcessPool::run([&](int out_fd) { return ProcessPool::write_output(out_fd, body()) ? 0 : 3; });
    if (!r.exited_ok() || r.output.empty()) return std::nullopt;
    return r.output;
}

}  // namespace svp::test
