// `lahaut run`: the interactive sandbox (app/sandbox). `lahaut` with no subcommand runs it.
// --quit-after, --screenshot-on-exit and --stats-on-exit make it scriptable (tests, CI).
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asset_io/asset_error.hpp"
#include "commands/commands.hpp"
#include "commands/gui/gui_commands.hpp"
#include "commands/scene_meshes.hpp"
#include "commands/scene_options.hpp"
#include "render/render_error.hpp"
#include "sandbox/sandbox_app.hpp"
#include "sandbox/view_defaults.hpp"

namespace lahaut::cli {

namespace {

struct RunOptions {
  SceneOptions scene;
  int width = 1280;
  int height = 720;
  double quit_after = -1.0;
  std::string screenshot_on_exit;
  std::string stats_on_exit;
  int fps_cap = 120;
  std::optional<int> samples;          // unset: sandbox::view_defaults decides
  std::optional<double> render_scale;  // the same
  bool no_vsync = false;
  std::vector<std::string> bird_meshes;  // UP,DOWN
  std::string compare = "off";
};

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "open the interactive sandbox (the default when no subcommand is given)");
  add_scene_options(*cmd, opts->scene, "up");
  cmd->add_option("--width", opts->width, "window width")
      ->check(in_range(200, 8192))
      ->capture_default_str();
  cmd->add_option("--height", opts->height, "window height")
      ->check(in_range(150, 8192))
      ->capture_default_str();
  cmd->add_option("--quit-after", opts->quit_after,
                  "quit after this many simulated seconds (wall seconds while paused)")
      ->check(in_range(0.0, 1e7));
  cmd->add_option("--screenshot-on-exit", opts->screenshot_on_exit,
                  "save the last frame (panels included) to FILE.png");
  cmd->add_option("--stats-on-exit", opts->stats_on_exit,
                  "write the run's summary to FILE.json (the keys of step --json)");
  cmd->add_option("--fps-cap", opts->fps_cap, "most frames per second, 0 for none")
      ->check(in_range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--samples", opts->samples,
                  "MSAA samples of the window (default 4; 0 for scenes of over 2000 balloons)")
      ->check(in_range(0, 16));
  cmd->add_option("--render-scale", opts->render_scale,
                  "draw the scene at this fraction of the window's pixels, stretched over it, and keep it "
                  "(default: start at 1, 0.5 for scenes of over 2000 balloons, and follow the frame rate)")
      ->check(in_range(0.25, 1.0));
  cmd->add_flag("--no-vsync", opts->no_vsync, "do not wait for the display's refresh");
  cmd->add_option("--bird-meshes", opts->bird_meshes,
                  "draw this pair as the bird: UP,DOWN wing poses, same vertex order (scaled to the bird's span)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--compare", opts->compare,
                  "run the other backend beside this one: split (custom left, bullet right) or ghost (over it)")
      ->check(CLI::IsMember({"off", "split", "ghost"}))
      ->capture_default_str();
  cmd->callback([opts, &exit_code] {
    sandbox::SandboxOptions o;
    o.spec = load_scene(opts->scene);  // a bad scene throws SceneError: main prints it, exit 2
    o.scene_source = opts->scene.scene;
    o.backend = opts->scene.backend;
    o.width = opts->width;
    o.height = opts->height;
    o.quit_after = opts->quit_after;
    o.screenshot_on_exit = opts->screenshot_on_exit;
    o.stats_on_exit = opts->stats_on_exit;
    o.fps_cap = opts->fps_cap;
    o.compare = *sandbox::parse_compare_mode(opts->compare);
    const sandbox::ViewDefaults view = sandbox::view_defaults(opts->samples, opts->render_scale, o.spec.balloons.count);
    o.samples = view.samples;
    o.render_scale = static_cast<float>(view.render_scale);
    o.shadow_map_size = view.shadow_map_size;
    o.auto_resolution = !opts->render_scale.has_value();  // a scale asked for stays put
    o.vsync = !opts->no_vsync;
    // The command line's meshes override the scene's [meshes] keys.
    const SceneMeshes meshes(opts->scene.house_mesh, opts->scene.balloon_mesh, opts->bird_meshes, o.spec,
                             opts->scene.scene);
    o.house_mesh = meshes.house.path;
    o.balloon_mesh = meshes.balloon.path;
    o.bird_up_mesh = meshes.bird_up.path;
    o.bird_down_mesh = meshes.bird_down.path;
    try {
      exit_code = sandbox::run_sandbox(o);
    } catch (const render::RenderError& e) {
      std::cerr << "lahaut run: " << meshes.explain(e.what()) << "\n";
      exit_code = kBadInput;
    } catch (const assets::AssetError& e) {  // a mesh or texture the scene or the command line names
      std::cerr << "lahaut run: " << meshes.explain(e.what()) << "\n";
      exit_code = kBadInput;
    }
  });
}

}  // namespace lahaut::cli
