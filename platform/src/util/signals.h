#pragma once
// SIGINT / SIGTERM: the long commands (run, regress, sweep) stop cleanly. The
// handler only records the signal; the work checks it at safe points (between
// simulated milliseconds, between scenarios, while waiting for children),
// unwinds, removes its temporary files, leaves --out as it was, and the
// process exits 128 + signal (130 for SIGINT, 143 for SIGTERM). A second
// signal while stopping ends the process at once.
#include <csignal>
#include "svp/golden/error.h"

namespace svp {

// Thrown when a stop signal arrived; main() exits with code().
struct Interrupted : Error {
    explicit Interrupted(int sig);
    int signal;
    int code() const { return 128 + signal; }
};

void install_stop_handlers();
// 0, or the signal that asked the process to stop.
int stop_signal();
// Throws Interrupted when a stop signal arrived.
void throw_if_stopped();

}  // namespace svp
