// `lahaut render`: steps a scene for --seconds at its fixed dt and draws it offscreen (hidden
// GLFW window, 4x MSAA FBO): the last frame to a .png, a frame sequence at --fps to DIR/ or an
// .mp4 (ffmpeg). --frames N draws N more frames after the stepping; --json adds the timings.
// The animation layer is drawn too (birds, pipes, smoke); --boost or --motor X,Y,Z holds the
// motor's thrust for the whole run, so the pipes open and shoot flames (and the house moves).
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "asset_io/asset_error.hpp"
#include "commands/commands.hpp"
#include "commands/gui/frame_sink.hpp"
#include "commands/gui/gui_commands.hpp"
#include "commands/scene_meshes.hpp"
#include "commands/scene_options.hpp"
#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/offscreen_target.hpp"
#include "render/render_error.hpp"
#include "render/scene_renderer.hpp"
#include "sim/run_summary.hpp"
#include "sim/simulation.hpp"

namespace lahaut::cli {

namespace {

constexpr int kMaxSide = 8192;

struct RenderOptions {
  SceneOptions scene;
  double seconds = 8.0;
  std::string out = "lahaut.png";
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  std::string camera = "default";
  std::optional<int> frames;
  bool json = false;
  std::vector<std::string> bird_meshes;  // UP,DOWN
  int samples = 4;
  bool boost = false;
  bool no_cull = false;
  bool no_latex = false;  // the balloons' flat sun glow of before, without the latex's rim
  std::vector<std::string> hide;  // of house, ground, sky
  std::vector<double> motor;  // X,Y,Z thrust held the whole run
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Checks what CLI11 cannot say in one line of ours; throws RenderError.
void validate(const RenderOptions& o) {
  using render::RenderError;
  // Sizes, rates and counts are checked by the options' in_range; --motor's count here.
  if (!o.motor.empty() && o.motor.size() != 3) throw RenderError("--motor: expected X,Y,Z, three numbers");
  const auto& names = render::camera_preset_names();
  if (std::find(names.begin(), names.end(), o.camera) == names.end())
    throw RenderError("--camera: unknown camera '" + o.camera + "' (expected " + join(names) + ")");
}

double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// The command line's meshes, else the scene's [meshes] keys (empty: the generated ones).
render::RendererOptions renderer_options(const RenderOptions& o, const SceneMeshes& meshes) {
  render::RendererOptions r;
  r.house_mesh = meshes.house.path;
  r.balloon_mesh = meshes.balloon.path;
  r.bird_up_mesh = meshes.bird_up.path;
  r.bird_down_mesh = meshes.bird_down.path;
  r.occlusion_culling = !o.no_cull;
  return r;
}

class Renderer {
 public:
  Renderer(const RenderOptions& o, const SceneSpec& spec, const SceneMeshes& meshes)
      : o_(o),
        context_(render::ContextOptions{}),
        target_(o.width, o.height, o.samples),
        scene_(renderer_options(o, meshes)) {
    scene_.set_stage(render::stage_from_spec(spec));
    const auto shown = [&](const char* part) {
      return std::find(o.hide.begin(), o.hide.end(), part) == o.hide.end();
    };
    scene_.set_parts({shown("house"), shown("ground"), shown("sky")});
    if (o.no_latex) scene_.lighting().latex_transmission = 0.0f;
  }

  // Draws the snapshot and reads it back; returns the pixels. Times draw + resolve + readback.
  const std::vector<uint8_t>& frame(const WorldSnapshot& snapshot, const AnimSnapshot& anim) {
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = process_cpu_ms();
    const float aspect = static_cast<float>(o_.width) / static_cast<float>(o_.height);
    const render::Camera camera = *render::camera_preset(o_.camera, snapshot, aspect);
    target_.bind();
    scene_.draw(snapshot, camera, {0, 0, o_.width, o_.height}, &anim);
    target_.read_rgb(pixels_);
    ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu_ms_.push_back(process_cpu_ms() - cpu0);
    return pixels_;
  }

  const std::vector<double>& frame_ms() const { return ms_; }
  // CPU time of all the process's threads (llvmpipe's rasteriser threads included): on a
  // shared machine it says what a frame costs when wall time says how busy the machine is.
  const std::vector<double>& frame_cpu_ms() const { return cpu_ms_; }
  const render::FrameStats& stats() const { return scene_.stats(); }
  std::string gl_renderer() const { return context_.renderer_name(); }

 private:
  const RenderOptions& o_;
  render::GlContext context_;
  render::OffscreenTarget target_;
  render::SceneRenderer scene_;
  std::vector<uint8_t> pixels_;
  std::vector<double> ms_, cpu_ms_;
};

int run_render(const RenderOptions& o) {
  validate(o);
  const SceneSpec spec = load_scene(o.scene);
  step_count(o.seconds + o.frames.value_or(0) / o.fps, spec);  // refuses a run of absurdly many steps
  std::unique_ptr<FrameSink> sink = FrameSink::open(o.out, o.width, o.height, o.fps);
  const SceneMeshes meshes(o.scene.house_mesh, o.scene.balloon_mesh, o.bird_meshes, spec, o.scene.scene);
  // Fails fast (no display, bad asset) before the stepping.
  std::optional<Renderer> made;
  try {
    made.emplace(o, spec, meshes);
  } catch (const render::RenderError& e) {
    throw render::RenderError(meshes.explain(e.what()));
  } catch (const assets::AssetError& e) {
    throw assets::AssetError(meshes.explain(e.what()));
  }
  Renderer& renderer = *made;
  Simulation sim(spec, o.scene.backend);
  // The motor, held: --boost pushes the house forward (+z: the flames leave the back pipes).
  if (!o.motor.empty()) sim.set_thrust({o.motor[0], o.motor[1], o.motor[2]});
  else if (o.boost) sim.set_thrust({0.0, 0.0, spec.thrust.max > 0.0 ? spec.thrust.max : 1.0});
  RunSummary summary;
  int exit_code = kOk;

  const auto step_to = [&](double t) {
    const long target_steps = std::lround(t / spec.dt);
    while (sim.steps() < target_steps && !sim.diverged()) {
      sim.step();
    }
  };
  const double frame_dt = 1.0 / o.fps;
  int frames = 0;
  const auto emit = [&] {
    sink->write(renderer.frame(sim.snapshot(), sim.anim_snapshot()));
    ++frames;
  };

  if (o.frames) {
    step_to(o.seconds);
    for (int i = 0; i < *o.frames; ++i) {
      if (i > 0) step_to(o.seconds + i * frame_dt);
      emit();
    }
  } else if (sink->kind() == FrameSink::Kind::kPng) {
    step_to(o.seconds);
    emit();
  } else {
    // A clip of the stepped seconds: frame k shows time (k + 1) / fps.
    const long n = std::max(1L, std::lround(o.seconds * o.fps));
    for (long k = 0; k < n; ++k) {
      step_to(static_cast<double>(k + 1) * frame_dt);
      emit();
    }
  }
  sink->close();

  if (sim.diverged()) {
    std::cerr << "lahaut render: the simulation diverged at t = " << sim.time() << ": " << sim.stats().divergence
              << " (frames after that show the last state)\n";
    exit_code = kDiverged;
  }
  const double ms = median(renderer.frame_ms());
  const render::FrameStats& st = renderer.stats();
  if (o.json) {
    nlohmann::json j = summary.to_json(sim);
    j["frames"] = frames;
    j["ms_per_frame_median"] = ms;
    j["ms_per_frame_p95"] = percentile(renderer.frame_ms(), 0.95);
    j["cpu_ms_per_frame_median"] = median(renderer.frame_cpu_ms());
    j["draw_calls"] = st.draw_calls;
    j["shadow_draw_calls"] = st.shadow_draw_calls;
    j["balloons_drawn"] = st.balloons_drawn;
    j["balloons_detailed"] = st.balloons_detailed;
    j["balloons_impostor"] = st.balloons_impostor;
    j["balloons_culled"] = st.balloons_culled;
    j["shadow_balloons_culled"] = st.shadow_balloons_culled;
    j["strings_thinned"] = st.strings_thinned;
    j["string_segments"] = st.string_segments;
    j["string_segments_culled"] = st.string_segments_culled;
    j["triangles"] = st.triangles;
    j["birds_drawn"] = st.birds_drawn;
    j["billboards_drawn"] = st.billboards_drawn;
    j["width"] = o.width;
    j["height"] = o.height;
    j["out"] = sink->path();
    j["camera"] = o.camera;
    j["gl_renderer"] = renderer.gl_renderer();
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << std::fixed << std::setprecision(1) << "lahaut render: wrote " << sink->path() << " (" << o.width
              << "x" << o.height << ", " << frames << (frames == 1 ? " frame" : " frames") << ", scene "
              << spec.name << " on " << sim.backend_name() << " to t = " << std::setprecision(2) << sim.time()
              << " s; " << std::setprecision(1) << ms << " ms per frame, " << st.draw_calls << " draw calls)\n";
  }
  return exit_code;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "step a scene and draw it offscreen to a PNG, a PNG sequence or an MP4");
  add_scene_options(*cmd, opts->scene, "up");
  cmd->add_option("--seconds", opts->seconds, "simulated seconds before the (last) frame")
      ->check(in_range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--out", opts->out, "FILE.png (last frame), DIR/ (frame_00000.png ...) or FILE.mp4")
      ->capture_default_str();
  cmd->add_option("--width", opts->width, "image width in pixels")->check(in_range(16, kMaxSide))->capture_default_str();
  cmd->add_option("--height", opts->height, "image height in pixels")->check(in_range(16, kMaxSide))->capture_default_str();
  cmd->add_option("--fps", opts->fps, "frames per simulated second for sequences and --frames")
      ->check(in_range(0.001, 1000.0))
      ->capture_default_str();
  cmd->add_option("--camera", opts->camera, "camera preset: " + join(render::camera_preset_names()))
      ->capture_default_str();
  cmd->add_option("--frames", opts->frames, "draw N frames after the stepping, one frame's time apart")
      ->check(in_range(1, 1000000));
  cmd->add_flag("--json", opts->json, "print a JSON object: frames, ms_per_frame_median, draw_calls, ... + the step summary");
  cmd->add_option("--bird-meshes", opts->bird_meshes,
                  "draw this pair as the bird: UP,DOWN wing poses, same vertex order (scaled to the bird's span)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_flag("--boost", opts->boost, "fire the motor the whole run (thrust.max forward): the pipes open and shoot flames");
  cmd->add_option("--motor", opts->motor, "hold this thrust X,Y,Z the whole run (capped by thrust.max)")
      ->delimiter(',')
      ->expected(3)
      ->check(in_range(-1e6, 1e6));
  cmd->add_option("--samples", opts->samples, "MSAA samples")->check(in_range(0, 16))->capture_default_str();
  cmd->add_flag("--no-cull", opts->no_cull,
                "draw the balloons other balloons hide too (occlusion culling off: same picture, slower)");
  cmd->add_flag("--no-latex", opts->no_latex,
                "balloons without the sun's transmission through the latex (no rim glow when backlit; for comparison)");
  cmd->add_option("--hide", opts->hide, "leave these fixed parts out of the picture: house,ground,sky (any of them)")
      ->delimiter(',')
      ->check(CLI::IsMember({"house", "ground", "sky"}));
  cmd->callback([opts, &exit_code] {
    try {
      exit_code = run_render(*opts);
    } catch (const render::RenderError& e) {
      std::cerr << "lahaut render: " << e.what() << "\n";
      exit_code = kBadInput;
    } catch (const assets::AssetError& e) {  // a mesh or texture the scene or the command line names
      std::cerr << "lahaut render: " << e.what() << "\n";
      exit_code = kBadInput;
    }
  });
}

}  // namespace lahaut::cli
