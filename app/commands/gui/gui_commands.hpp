// The subcommands that need a display (GL): each add_* registers one on the app.
// add_gui_commands (commands.hpp) calls them all.
#pragma once

#include <CLI/CLI.hpp>

namespace lahaut::cli {

void add_render_command(CLI::App& app, int& exit_code);  // render_command.cpp
void add_run_command(CLI::App& app, int& exit_code);     // run_command.cpp: the sandbox

}  // namespace lahaut::cli
