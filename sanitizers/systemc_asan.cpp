// ASan builds only (cmake/Sanitizers.cmake adds this file to every executable
// that links the SystemC models): tells AddressSanitizer that the main stack
// is the current stack again when the SystemC kernel returns.
//
// Why. SystemC 2.3.4 (Debian libsystemc 2.3.4-2) runs SC_THREADs on
// QuickThreads coroutines and reports each switch to ASan
// (__sanitizer_start/finish_switch_fiber), except one: sc_cor_pkg_qt::abort,
// the switch away from a thread that ends (returns, or dies by an
// exception). After it, ASan still takes the ended thread's coroutine stack
// for the current one; back on the main stack after sc_start, the first C++
// throw (__cxa_throw -> __asan_handle_no_return) finds "stack top" on the
// heap and "bottom" on the main stack, prints "ASan is ignoring requested
// __asan_handle_no_return" and leaves the redzones of the frames it unwinds
// poisoned. The next throw then trips over them: __asan_handle_no_return
// calls sigaltstack() on a local that lies on that stale poison, and ASan
// reports a stack-buffer-overflow in __interceptor_sigaltstack (the Faults
// tests: a DECERR kills the CPU thread, sc_start rethrows, the test's catch
// throws again). use_sigaltstack=0 or detect_stack_use_after_return=0 do not
// help: the sigaltstack() query is made on every throw, whatever the flags.
// (SystemC fixed abort after 2.3.4: it reports that switch too.)
//
// The fix: the project's one call of the kernel, sc_start(const sc_time&,
// policy), is wrapped here (the executable's definition interposes the
// library's; the real one is found with dlsym(RTLD_NEXT)). When it returns
// or throws, the wrapper reports a switch to the main thread's stack and
// unpoisons the part of it below the wrapper's frame (dead frames only), so
// ASan's picture is right again before anything else throws. A report on a
// live frame is not hidden: nothing above the wrapper is touched.
#include <dlfcn.h>
#include <pthread.h>
#include <cstdio>
#include <cstdlib>
#include <sanitizer/asan_interface.h>
#include <sanitizer/common_interface_defs.h>
#include <systemc>

namespace {

// The main thread's stack bounds, asked once: glibc's pthread_getattr_np reads and
// parses /proc/self/maps for the main thread, and a run returns from sc_start
// once per simulation step (Soc::simulate: 155 times for 2 frames), which made
// that parse 38 % of an ASan run's time (perf, issue 23 item 3). The main stack's
// place does not change while the process lives (thread_local: a program that
// runs the kernel from another thread gets that thread's stack, as before).
struct MainStack {
    void* low = nullptr;
    size_t size = 0;
    bool ok = false;
};

const MainStack& main_stack() {
    thread_local const MainStack s = [] {
        MainStack m;
        pthread_attr_t attr;
        if (pthread_getattr_np(pthread_self(), &attr) != 0) return m;
        pthread_attr_getstack(&attr, &m.low, &m.size);
        pthread_attr_destroy(&attr);
        m.ok = true;
        return m;
    }();
    return s;
}

// no_sanitize: its own frame is then plain memory, below what it unpoisons' upper bound
__attribute__((noinline, no_sanitize("address"))) void main_stack_is_current() {
    const MainStack& m = main_stack();
    if (!m.ok) return;
    void* low = m.low;
    const size_t size = m.size;
    void* fake = nullptr;
    __sanitizer_start_switch_fiber(&fake, low, size);
    __sanitizer_finish_switch_fiber(fake, nullptr, nullptr);
    char* here = static_cast<char*>(__builtin_frame_address(0));
    if (here > static_cast<char*>(low)) __asan_unpoison_memory_region(low, size_t(here - static_cast<char*>(low)));
}

using StartFn = void (*)(const sc_core::sc_time&, sc_core::sc_starvation_policy);

StartFn real_sc_start() {
    static const StartFn f = reinterpret_cast<StartFn>(
        dlsym(RTLD_NEXT, "_ZN7sc_core8sc_startERKNS_7sc_timeENS_20sc_starvation_policyE"));
    if (!f) {
        std::fprintf(stderr, "sanitizers/systemc_asan.cpp: sc_core::sc_start not found in libsystemc\n");
        std::abort();
    }
    return f;
}

}  // namespace

namespace sc_core {
void sc_start(const sc_time& duration, sc_starvation_policy p) {
    try {
        real_sc_start()(duration, p);
    } catch (...) {
        main_stack_is_current();
        throw;
    }
    main_stack_is_current();
}
}  // namespace sc_core
