// stereo-vp: the command line of SPEC section 12.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include "commands.h"
#include "svp/golden/error.h"

int main(int argc, char** argv) {
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
    CLI::App app{"stereo-vp: virtual platform of the single-storage SGM stereo SoC"};
    app.require_subcommand(1);
    svp::cli::add_golden_commands(app);
    svp::cli::add_platform_commands(app);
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
