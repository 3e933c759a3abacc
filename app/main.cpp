// `lahaut`: the command line. With no subcommand it opens the sandbox (or, without a
// display, renders the default scene headless and says where the picture went).
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "asset_io/asset_error.hpp"
#include "commands/commands.hpp"
#include "commands/scene_options.hpp"
#include "physics/scene_error.hpp"

namespace {

int run_cli(std::vector<std::string> args) {
  CLI::App app{"Lahaut: the flying house from Up, on Bullet and on a hand-written solver"};
  app.require_subcommand(0, 1);
  int exit_code = lahaut::cli::kOk;
  lahaut::cli::add_step_command(app, exit_code);
  lahaut::cli::add_bench_command(app, exit_code);
  lahaut::cli::add_compare_command(app, exit_code);
  lahaut::cli::add_export_command(app, exit_code);
  lahaut::cli::add_canopy_shape_command(app, exit_code);
#ifdef LAHAUT_WITH_GUI
  lahaut::cli::add_gui_commands(app, exit_code);
#endif
  try {
    // As argc/argv, so that CLI11's messages (unknown arguments) list them in the order typed.
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "lahaut: " << e.what() << " (see lahaut --help)\n";
    return lahaut::cli::kBadInput;
  } catch (const lahaut::SceneError& e) {
    std::cerr << "lahaut: " << e.what() << "\n";
    return lahaut::cli::kBadInput;
  } catch (const lahaut::assets::AssetError& e) {  // a mesh the scene's physics needs (a house mesh)
    std::cerr << "lahaut: " << e.what() << "\n";
    return lahaut::cli::kBadInput;
  } catch (const std::bad_alloc&) {
    // Past the address-space cap (limit_memory) or the machine: bad input too large, not a bug.
    const std::string& what = lahaut::cli::memory_context();
    std::cerr << "lahaut: out of memory: " << (what.empty() ? std::string("the run") : what)
              << "; use fewer balloons or a larger --max-memory\n";
    return lahaut::cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "lahaut: " << e.what() << "\n";
    return lahaut::cli::kFailure;
  }
  if (app.get_subcommands().empty()) {
#ifdef LAHAUT_WITH_GUI
    return run_cli({args[0], "run"});
#else
    std::cout << app.help();
#endif
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) { return run_cli(std::vector<std::string>(argv, argv + argc)); }
