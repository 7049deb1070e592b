// The subcommands of the hamstrip CLI. Each lives in its own cmd_<name>.cpp and registers its
// options and the function that runs it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace hamstrip::cli
{

// A subcommand: its CLI11 node and the function run when it was selected. A command that
// times memory itself (bench, scale) sets keeps_freed_memory to false: the others run under
// keep_freed_memory (heap_policy.h).
struct Command
{
    CLI::App* app;
    std::function<int()> run;
    bool keeps_freed_memory = true;
};

// Every command's registration function appends to this list.
std::vector<Command>& commands();

void register_commands(CLI::App& app);
int run_selected(CLI::App& app);

void register_bench(CLI::App& app);
void register_gen(CLI::App& app);
void register_render(CLI::App& app);
void register_scale(CLI::App& app);
void register_strip(CLI::App& app);
void register_subdiv(CLI::App& app);
void register_verify(CLI::App& app);

} // namespace hamstrip::cli
