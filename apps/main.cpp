// stereo-vp: the command line of SPEC section 12.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>
#include <systemc>
#include "apps/commands.h"
#include "apps/report/report_page.h"
#include "elab/platform_config.h"
#include <opencv2/core/utils/logger.hpp>
#include "util/signals.h"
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
    // OpenCV's own log lines would make a second line on stderr; its errors
    // reach the user through the exceptions the loaders turn into messages.
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    svp::install_stop_handlers();
    CLI::App app{"stereo-vp: virtual platform of the single-storage SGM stereo SoC\n"
                 "exit codes: 0 ok, 1 a check or comparison failed (regress differences), 2 bad usage or bad input,\n"
                 "3 internal error, 130/143 stopped by SIGINT/SIGTERM"};
    const std::string version = std::string("stereo-vp ") + SVP_VERSION + " (SystemC " + sc_core::sc_release() + ", OpenCV " +
                                CV_VERSION + ")";
    app.set_version_flag("--version", version);
    app.require_subcommand(1);
    svp::cli::add_golden_commands(app);
    svp::cli::add_platform_commands(app);
    svp::cli::add_accuracy_command(app);
    svp::cli::add_agreement_command(app);
    svp::cli::add_report_command(app);
    // --version on every subcommand too (issue 24: `stereo-vp run --version` was "not expected")
    std::vector<std::string> names;
    for (CLI::App* sub : app.get_subcommands({})) {
        sub->set_version_flag("--version", version);
        names.push_back(sub->get_name());
    }
    // An unknown subcommand says so and lists them (CLI11 says "A subcommand is required")
    if (argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
        std::string list, near;
        size_t best = 3;  // "did you mean": the closest name within 2 edits
        for (const std::string& n : names) {
            list += (list.empty() ? "" : ", ") + n;
            const size_t d = svp::edit_distance(argv[1], n);
            if (d < best) best = d, near = n;
        }
        std::string shown;
        for (const char* c = argv[1]; *c && shown.size() < 60; ++c) shown += (unsigned char)*c < 0x20 || *c == 0x7f ? '?' : *c;
        std::fprintf(stderr, "stereo-vp: error: no subcommand '%s'%s; the subcommands: %s (see stereo-vp --help)\n", shown.c_str(),
                     near.empty() ? "" : (" (did you mean '" + near + "'?)").c_str(), list.c_str());
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --help-all, --version: all Success in CLI11 2.x
        return app.exit(e);
    } catch (const CLI::RuntimeError& e) {  // a command's own exit code (regress: 1 = differences)
        return e.get_exit_code();
    } catch (const CLI::ParseError& e) {
        // bad usage: one line, exit 2 (SPEC 12a), like every other bad input
        std::string msg = e.what();
        for (char& c : msg)
            if (c == '\n') c = ' ';
        std::fprintf(stderr, "stereo-vp: error: %s (see stereo-vp --help)\n", msg.c_str());
        return 2;
    } catch (const svp::Interrupted& e) {
        // Cleanup ran while unwinding. A simulation stopped mid-run can leave
        // an SGM block's golden worker thread computing (its SystemC thread is
        // never resumed): leave without static destructors under its feet.
        std::fprintf(stderr, "stereo-vp: %s\n", e.what());
        std::fflush(nullptr);
        std::_Exit(e.code());
    } catch (const svp::Error& e) {
        std::fprintf(stderr, "stereo-vp: error: %s\n", e.what());
        std::fflush(nullptr);
        std::_Exit(2);
    } catch (const std::exception& e) {
        std::string msg = e.what();
        for (char& c : msg)
            if (c == '\n') c = ' ';
        std::fprintf(stderr, "stereo-vp: internal error: %s\n", msg.c_str());
        std::fflush(nullptr);
        std::_Exit(3);
    }
    return 0;
}
