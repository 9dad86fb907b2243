// stereo-vp: the command line of SPEC section 12.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <systemc>
#include "commands.h"
#include "svp/golden/error.h"

// Simulation warnings as one line each on stderr (errors become exceptions
// that main reports); SystemC's default handler prints several.
static void report_handler(const sc_core::sc_report& r, const sc_core::sc_actions& actions) {
    if (r.get_severity() == sc_core::SC_WARNING && (actions & sc_core::SC_DISPLAY))
        std::fprintf(stderr, "stereo-vp: warning: %s\n", r.get_msg());
    else if (r.get_severity() != sc_core::SC_WARNING)
        sc_core::sc_report_handler::default_handler(r, actions);
}

int main(int argc, char** argv) {
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
    sc_core::sc_report_handler::set_handler(report_handler);
    CLI::App app{"stereo-vp: virtual platform of the single-storage SGM stereo SoC"};
    app.require_subcommand(1);
    svp::cli::add_golden_commands(app);
    svp::cli::add_platform_commands(app);
    svp::cli::add_accuracy_command(app);
    svp::cli::add_agreement_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const svp::Error& e) {
        std::fprintf(stderr, "stereo-vp: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stereo-vp: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
