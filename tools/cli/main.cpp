// hamstrip command-line entry point: registers the subcommands and turns every failure into
// one line on stderr and a documented exit code (docs/cli.md).
#include "cli_common.h"
#include "commands.h"
#include "output_set.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <new>

int main(int argc, char** argv)
{
    using namespace hamstrip::cli;
    install_interrupt_handlers(); // first: SIGINT/SIGTERM at any later point exit 130/143 cleanly
    CLI::App app{"hamstrip: Hamiltonian triangle strips on quad meshes and their Catmull-Clark levels.\n"
                 "Exit codes: 0 ok, 1 usage, 2 input, 3 topology, 4 output, 5 invalid strip, 6 internal,\n"
                 "7 too large, 130 SIGINT, 143 SIGTERM (outputs of the run removed). See docs/cli.md."};
    app.require_subcommand(1);
    app.set_version_flag("--version", "hamstrip 0.1.0");
    register_commands(app);
    try
    {
        app.parse(argc, argv);
        return run_selected(app);
    }
    catch (const CLI::CallForHelp& e)
    {
        return app.exit(e);
    }
    catch (const CLI::CallForAllHelp& e)
    {
        return app.exit(e);
    }
    catch (const CLI::CallForVersion& e)
    {
        return app.exit(e);
    }
    catch (const CLI::ParseError& e)
    {
        std::fprintf(stderr, "hamstrip: usage error: %s (try --help)\n", e.what());
        return exit_usage;
    }
    catch (const Error& e)
    {
        std::fprintf(stderr, "hamstrip: error: %s\n", e.what());
        return e.code;
    }
    catch (const std::bad_alloc&)
    {
        std::fprintf(stderr, "hamstrip: error: out of memory (try a smaller input or --max-faces)\n");
        return exit_too_large;
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "hamstrip: internal error: %s\n", e.what());
        return exit_internal;
    }
}
