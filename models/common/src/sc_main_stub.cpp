// libsystemc.so refers to sc_main; stereo-vp and the tests have their own
// main() and elaborate the platform themselves, so this is never called.
extern "C" int sc_main(int, char**) { return 1; }
