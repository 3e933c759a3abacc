// add_gui_commands: every subcommand that draws (render; the sandbox's run is added here too).
#include "commands/commands.hpp"
#include "commands/gui/gui_commands.hpp"

namespace lahaut::cli {

void add_gui_commands(CLI::App& app, int& exit_code) {
  add_render_command(app, exit_code);
  add_run_command(app, exit_code);
}

}  // namespace lahaut::cli
