// Run-time options of the sanitizer builds (cmake/Sanitizers.cmake), compiled
// into every executable so that plain `ctest` in a sanitizer build tree
// behaves as `make sanitize` does. The environment (ASAN_OPTIONS,
// LSAN_OPTIONS, UBSAN_OPTIONS, TSAN_OPTIONS) is applied after these and so
// overrides them. Each option is explained in README "Fuzzing and sanitizers".
extern "C" {

// Used by ASan and TSan when present; unused symbols in other builds.
const char* __asan_default_options() {
    return "detect_leaks=1:strict_string_checks=1:check_initialization_order=1";
}

const char* __lsan_default_options() { return "suppressions=" SVP_LSAN_SUPP ":print_suppressions=0"; }

const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

const char* __tsan_default_options() { return "suppressions=" SVP_TSAN_SUPP ":halt_on_error=1:second_deadlock_stack=1"; }
}
