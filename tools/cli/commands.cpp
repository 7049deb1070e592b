// Subcommand registry: the list of commands and the dispatch to the selected one, which runs
// inside one output set.
#include "commands.h"
#include "heap_policy.h"
#include "output_set.h"

namespace hamstrip::cli
{

std::vector<Command>& commands()
{
    static std::vector<Command> list;
    return list;
}

void register_commands(CLI::App& app)
{
    register_bench(app);
    register_gen(app);
    register_render(app);
    register_scale(app);
    register_strip(app);
    register_subdiv(app);
    register_verify(app);
}

int run_selected(CLI::App& app)
{
    for (const Command& c : commands())
        if (c.app->parsed())
        {
            if (c.keeps_freed_memory) keep_freed_memory();
            // Every file the command writes (write_output) joins this set: a command that throws,
            // or is stopped by SIGINT/SIGTERM, leaves none of its outputs (output_set.h).
            OutputSet outputs;
            const int code = c.run();
            outputs.commit();
            return code;
        }
    (void)app;
    return 1;
}

} // namespace hamstrip::cli
