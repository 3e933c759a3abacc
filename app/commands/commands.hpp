// The subcommands of `lahaut`. Each add_* registers one subcommand on the app and returns
// nothing; running it sets `exit_code` (0 ok, 2 bad input, 3 diverged).
#pragma once

#include <CLI/CLI.hpp>

namespace lahaut::cli {

enum ExitCode : int { kOk = 0, kFailure = 1, kBadInput = 2, kDiverged = 3 };

void add_step_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);  // both backends, scripted flight
void add_export_command(CLI::App& app, int& exit_code);   // a baked glTF 2.0 flight (app/export/)
void add_canopy_shape_command(CLI::App& app, int& exit_code);  // a built-in canopy shape as an OBJ
#ifdef LAHAUT_WITH_GUI
void add_gui_commands(CLI::App& app, int& exit_code);  // render, run (commands/gui/)
#endif

}  // namespace lahaut::cli
