#pragma once
// Every simulation in a test runs in a forked child (models/tests/fork_child.h);
// the report (or the error text) comes back as JSON.
#include <functional>
#include <string>
#include <nlohmann/json.hpp>
#include "tests/fork_child.h"
#include "apps/run.h"
#include "svp/golden/error.h"

namespace svp::test {

// Runs `body` in a child; returns {"ok": true, "report": ...} or {"ok": false, "error": "..."}.
inline nlohmann::json in_child(const std::function<nlohmann::json()>& body) {
    const auto out = in_fork([&] {
        nlohmann::json r;
        try {
            r = {{"ok", true}, {"report", body()}};
        } catch (const std::exception& e) {
            r = {{"ok", false}, {"error", e.what()}};
        }
        return r.dump();
    });
    if (!out) return {{"ok", false}, {"error", "child crashed"}};
    return nlohmann::json::parse(*out);
}

inline nlohmann::json run_child(const RunRequest& req) {
    return in_child([req] { return run_platform(req); });
}

}  // namespace svp::test
