#include "util/signals.h"

#include <cstring>
#include <string>
#include <unistd.h>

namespace svp {

namespace {
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
    if (g_signal != 0) {  // the second one: no more waiting
        static const char msg[] = "stereo-vp: stopped at once (second signal)\n";
        ssize_t n = write(2, msg, sizeof msg - 1);
        (void)n;
        _exit(128 + sig);
    }
    g_signal = sig;
}
}  // namespace

Interrupted::Interrupted(int sig)
    : Error(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal") +
            ": stopped, temporary files removed, outputs left as they were"),
      signal(sig) {}

void install_stop_handlers() {
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and sees the flag
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    // A file-size limit (ulimit -f) is a full disk to us: the write fails with
    // EFBIG and is reported, instead of the default SIGXFSZ core dump.
    std::signal(SIGXFSZ, SIG_IGN);
}

int stop_signal() { return g_signal; }

void throw_if_stopped() {
    if (g_signal) throw Interrupted(g_signal);
}

}  // namespace svp
