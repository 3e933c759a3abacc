// The sandbox's loop: events, actions, fixed physics steps (Simulation::advance: an accumulator
// with a cap, so the simulation behaves the same at any frame rate), panels, drawing, and the
// exit files of automated runs.
#include "sandbox/sandbox_app.hpp"

#include <epoxy/gl.h>
// epoxy first: GLFW then skips its own GL header.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

#include "render/gl_context.hpp"
#include "render/render_error.hpp"
#include "render/scaled_view.hpp"
#include "render/scene_renderer.hpp"
#include "sandbox/imgui_layer.hpp"
#include "sandbox/input.hpp"
#include "sandbox/orbit_controller.hpp"
#include "sandbox/panels.hpp"
#include "sandbox/resolution_control.hpp"
#include "sandbox/sandbox_state.hpp"
#include "sandbox/scene_view.hpp"
#include "sandbox/screenshot.hpp"
#include "sandbox/world_builder.hpp"
#include "sim/bounded_record.hpp"

namespace lahaut::sandbox {

namespace {

constexpr float kFullScale = 0.999f;  // a render scale above this draws straight into the window
constexpr double kMaxFrameSeconds = 0.25;  // a longer frame (a drag, a stall) is not caught up
constexpr size_t kFrameRecords = 1 << 15;  // frames kept for the exit stats' medians (4.5 min at 120 fps)

// SIGINT / SIGTERM close the window like its close button, so an interrupted automated run
// still writes its exit files.
volatile std::sig_atomic_t g_stop_signal = 0;
void on_stop_signal(int sig) { g_stop_signal = sig; }

std::unique_ptr<render::GlContext> open_window(const SandboxOptions& o, const std::string& title) {
  render::ContextOptions c;
  c.width = o.width;
  c.height = o.height;
  c.visible = true;
  c.title = title;
  c.vsync = o.vsync;
  c.samples = o.samples;
  try {
    return std::make_unique<render::GlContext>(c);
  } catch (const render::RenderError&) {
    if (c.samples == 0) throw;
    c.samples = 0;  // some X servers offer no multisampled visual
    return std::make_unique<render::GlContext>(c);
  }
}

std::string window_title(const Simulation& sim) {
  return "Lahaut - " + sim.spec().name + " (" + sim.backend_name() + ")";
}

class SandboxApp {
 public:
  // The window opens first and the world is built beside it (build_world), so that a large one
  // shows a progress line instead of no window at all.
  explicit SandboxApp(const SandboxOptions& o) : options_(o) {
    builder_.start(o.spec, o.backend);
    title_ = "Lahaut - building " + o.spec.name;
    context_ = open_window(o, title_);
    renderer_ = make_renderer();
    imgui_ = std::make_unique<ImGuiLayer>(context_->window());
    state_.compare.mode = o.compare;
    state_.render_scale = o.render_scale;
    state_.auto_resolution = o.auto_resolution;
  }

  int run() {
    build_world();
    GLFWwindow* window = context_->window();
    double last = glfwGetTime();
    for (;;) {
      const double frame_start = glfwGetTime();
      glfwPollEvents();
      const double wall_dt = std::clamp(frame_start - last, 0.0, 1.0);
      last = frame_start;
      count_frame(frame_start, wall_dt);

      perform_pending(state_);
      if (state_.rebuild_request) rebuild_beside();
      step_physics(wall_dt);
      const bool last_frame =
          glfwWindowShouldClose(window) || g_stop_signal != 0 || quit_time_reached();
      draw_frame(wall_dt, last_frame);
      glfwSwapBuffers(window);
      state_.frame_ms = 1e3 * (glfwGetTime() - frame_start);  // the frame's work, not the cap's wait
      record_frame(wall_dt);
      if (last_frame) break;
      cap_frame_rate(frame_start);
    }
    finish();
    return state_.sim->diverged() ? 3 : 0;
  }

 private:
  // Draws the progress line until the world is built, then takes it. The input callbacks are
  // installed only then (they act on the world); closing the window meanwhile is kept, and the
  // run's first frame is its last. A build that fails throws what it threw (main: one line).
  void build_world() {
    GLFWwindow* window = context_->window();
    wait_for_build();
    init_state(state_, builder_.take(), options_.scene_source);
    inputs_ = {&state_, &orbit_, options_.height};
    install_input(window, &inputs_);
    max_steps_ = std::max(1, static_cast<int>(std::ceil(kMaxFrameSeconds / state_.sim->spec().dt)));
    if (g_stop_signal != 0) glfwSetWindowShouldClose(window, GLFW_TRUE);
  }

  // A reset, backend switch (a hot swap) or scene load of a large world (RebuildRequest): built beside the
  // window the same way; the running world stays until the new one is there, and stays if it
  // fails. Keys pressed meanwhile wait in the queue.
  void rebuild_beside() {
    const RebuildRequest r = std::move(*state_.rebuild_request);
    state_.rebuild_request.reset();
    if (r.swap) {  // a hot swap of the running world: it takes no step until it is done
      builder_.start_swap(*state_.sim, r.backend);
      wait_for_build();
      try {
        builder_.take_swap();
        finish_swap(state_, r);
      } catch (const std::exception& e) {
        fail_rebuild(state_, r, e.what());
      }
      return;
    }
    builder_.start(r.spec, r.backend);
    wait_for_build();
    try {
      finish_rebuild(state_, builder_.take(), r);
    } catch (const std::exception& e) {
      fail_rebuild(state_, r, e.what());
    }
  }

  void wait_for_build() {
    while (builder_.busy()) {
      glfwWaitEventsTimeout(0.05);
      draw_progress(builder_.progress_line());
      glfwSwapBuffers(context_->window());
    }
  }

  void draw_progress(const std::string& line) {
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(context_->window(), &fb_w, &fb_h);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w, fb_h);
    glClearColor(0.53f, 0.70f, 0.88f, 1.0f);  // the sky's colour, so the first frame is not black
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    imgui_->begin_frame();
    draw_progress_line(line);
    imgui_->end_frame();
  }

  std::unique_ptr<render::SceneRenderer> make_renderer() const {
    render::RendererOptions r;
    r.house_mesh = options_.house_mesh;
    r.balloon_mesh = options_.balloon_mesh;
    r.bird_up_mesh = options_.bird_up_mesh;
    r.bird_down_mesh = options_.bird_down_mesh;
    r.shadows = state_.view.shadows;
    r.shadow_map_size = options_.shadow_map_size;
    return std::make_unique<render::SceneRenderer>(r);
  }

  void step_physics(double wall_dt) {
    SandboxState& s = state_;
    Simulation& sim = *s.sim;
    // A quarter second of steps at most, and no more than the physics' budget at the last
    // frame's cost per step: a heavy scene (film) slows down instead of its frames.
    const int by_time = std::max(1, static_cast<int>(std::ceil(kMaxFrameSeconds / sim.spec().dt)));
    const int by_budget = s.physics_ms > 0.0 ? static_cast<int>(kPhysicsBudgetMs / s.physics_ms) : by_time;
    max_steps_ = std::clamp(by_budget, 1, by_time);
    sim.set_thrust(s.thrust.thrust());
    // The state before this frame's steps: what is drawn if one of them diverges.
    if (!sim.diverged()) last_good_ = sim.snapshot();
    const long before = sim.steps();
    if (s.compare.mode != CompareMode::kOff) s.compare.twin.follow(sim);
    else s.compare.twin.clear();
    if (!s.paused) {
      sim.advance(std::min(wall_dt, kMaxFrameSeconds), s.tunables.time_scale, max_steps_);
    } else {
      for (int n = 0; s.steps_requested > 0 && n < max_steps_; --s.steps_requested, ++n) sim.step();
      s.steps_requested = 0;
      paused_seconds_ += wall_dt;
    }
    const long taken = sim.steps() - before;  // advance counts no-op steps of a diverged world
    s.steps_last_frame = static_cast<int>(taken);
    if (s.compare.mode != CompareMode::kOff) s.compare.twin.step(static_cast<int>(taken));
    if (taken > 0) {
      simulated_seconds_ += static_cast<double>(taken) * sim.spec().dt;
      const auto& ms = sim.step_ms();
      const size_t k = std::min<size_t>(ms.size(), static_cast<size_t>(taken));
      s.physics_ms =
          k == 0 ? 0.0 : std::accumulate(ms.end() - static_cast<long>(k), ms.end(), 0.0) / k;
    }
    if (sim.diverged() && !s.paused_by_divergence) {
      s.paused = s.paused_by_divergence = s.divergence_popup = true;
      s.status = "diverged: " + sim.stats().divergence;
    }
    const StepStats st = sim.stats();
    const WorldSnapshot& w = sim.snapshot();
    const glm::vec3 v = w.house_velocity;
    s.history.tick(wall_dt,
                   {static_cast<float>(s.fps), static_cast<float>(s.physics_ms),
                    static_cast<float>(st.balloons_attached), static_cast<float>(st.balloons_free),
                    w.house_position.y, std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z),
                    static_cast<float>(100.0 * st.max_string_stretch),
                    static_cast<float>(st.max_penetration)});
  }

  // Frames counted over half a second: a steady number, right from the first frames.
  void count_frame(double now, double wall_dt) {
    ++fps_frames_;
    if (fps_since_ < 0.0) fps_since_ = now;
    const double span = now - fps_since_;
    if (span >= 0.5) {
      state_.fps = fps_frames_ / span;
      if (state_.auto_resolution) state_.render_scale = next_render_scale(state_.render_scale, 1e3 * span / fps_frames_);
      const double running = span - (paused_seconds_ - paused_since_);
      if (running > 0.25 * span) state_.sim_speed = (simulated_seconds_ - simulated_since_) / running;
      fps_frames_ = 0;
      fps_since_ = now;
      simulated_since_ = simulated_seconds_;
      paused_since_ = paused_seconds_;
    } else if (state_.fps <= 0.0 && wall_dt > 0.0) {
      state_.fps = 1.0 / wall_dt;
    }
  }

  // The run's frames, for --stats-on-exit's "sandbox" object: its medians are over the last
  // kFrameRecords to 2 kFrameRecords frames (a long run keeps a bounded record).
  void record_frame(double wall_dt) {
    if (frames_seen_++ > 0) append_bounded(frame_intervals_ms_, 1e3 * wall_dt, kFrameRecords);  // the first has no interval
    wall_seconds_ += wall_dt;
    append_bounded(frame_work_ms_, state_.frame_ms, kFrameRecords);
    append_bounded(draw_ms_, state_.draw_ms, kFrameRecords);
    append_bounded(steps_per_frame_, state_.steps_last_frame, kFrameRecords);
  }

  nlohmann::json frame_json() const {
    nlohmann::json j;
    j["frames"] = frames_seen_;
    const double interval = frame_intervals_ms_.empty() ? 0.0 : median(frame_intervals_ms_);
    j["frame_interval_ms_median"] = interval;
    j["fps_median"] = interval > 0.0 ? 1e3 / interval : 0.0;
    j["frame_ms_median"] = frame_work_ms_.empty() ? 0.0 : median(frame_work_ms_);
    j["frame_ms_p95"] = frame_work_ms_.empty() ? 0.0 : percentile(frame_work_ms_, 0.95);
    j["draw_ms_median"] = draw_ms_.empty() ? 0.0 : median(draw_ms_);
    j["steps_per_frame_median"] = steps_per_frame_.empty() ? 0.0 : median(steps_per_frame_);
    j["step_ms_median"] = state_.sim->step_ms().empty() ? 0.0 : median(state_.sim->step_ms());
    const double running = wall_seconds_ - paused_seconds_;
    j["sim_speed"] = running > 0.0 ? simulated_seconds_ / running : 0.0;
    j["width"] = options_.width;
    j["height"] = options_.height;
    j["samples"] = options_.samples;
    j["render_scale"] = state_.render_scale;  // at the end
    j["auto_resolution"] = state_.auto_resolution;
    j["shadow_map_size"] = options_.shadow_map_size;
    return j;
  }

  bool quit_time_reached() const {
    return options_.quit_after >= 0.0 &&
           simulated_seconds_ + paused_seconds_ >= options_.quit_after;
  }

  void update_renderer() {
    SandboxState& s = state_;
    if (s.shadows_changed) {
      renderer_ = make_renderer();
      s.shadows_changed = false;
      s.stage_changed = true;
    }
    renderer_->set_occlusion_culling(s.view.cull_hidden);
    renderer_->set_parts({s.view.house, s.view.ground, s.view.sky});
    if (s.stage_changed) {
      renderer_->set_stage(render::stage_from_spec(s.sim->spec()));
      s.stage_changed = false;
    }
    const std::string title = window_title(*s.sim);
    if (title != title_) {
      glfwSetWindowTitle(context_->window(), title.c_str());
      title_ = title;
    }
  }

  void draw_frame(double wall_dt, bool last_frame) {
    GLFWwindow* window = context_->window();
    int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    glfwGetWindowSize(window, &win_w, &win_h);
    if (fb_w <= 0 || fb_h <= 0 || win_w <= 0 || win_h <= 0) return;  // minimised
    const float scale = static_cast<float>(fb_w) / static_cast<float>(win_w);

    imgui_->begin_frame();
    const Layout layout =
        compute_layout(static_cast<float>(win_w), static_cast<float>(win_h), state_.show_panels);
    draw_panels(state_, layout);

    update_renderer();
    render::Viewport vp;
    vp.x = static_cast<int>(std::lround(layout.side_width * scale));
    vp.y = static_cast<int>(std::lround(layout.status_height * scale));
    vp.width = std::max(1, fb_w - vp.x);
    vp.height = std::max(1, fb_h - vp.y);
    inputs_.viewport_height = std::max(1, static_cast<int>(vp.height / scale));
    const float aspect = view_aspect(vp, state_.compare.mode);

    // A diverged world is not drawn (its numbers are garbage): the last sane state stays up.
    const WorldSnapshot& snapshot = state_.sim->diverged() ? last_good_ : state_.sim->snapshot();
    if (state_.frame_requested || !orbit_.framed()) {
      orbit_.frame(snapshot, aspect);
      state_.frame_requested = false;
    }
    if (orbit_.follow() != state_.follow) orbit_.set_follow(state_.follow);
    orbit_.update(snapshot, wall_dt);

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w, fb_h);
    glClearColor(0.09f, 0.10f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (state_.render_scale < kFullScale) {
      if (!scaled_) scaled_ = std::make_unique<render::ScaledView>();
      const render::Viewport low = scaled_->begin(static_cast<int>(std::lround(vp.width * state_.render_scale)),
                                                  static_cast<int>(std::lround(vp.height * state_.render_scale)),
                                                  options_.samples);
      state_.draw_ms = scene_view_.draw(*renderer_, state_, snapshot, orbit_.camera(), vp, scale, fb_h, &low);
      scaled_->end(0, vp);
    } else {
      state_.draw_ms = scene_view_.draw(*renderer_, state_, snapshot, orbit_.camera(), vp, scale, fb_h);
    }
    state_.balloons_culled = renderer_->stats().balloons_culled;
    state_.shadow_balloons_culled = renderer_->stats().shadow_balloons_culled;
    glViewport(0, 0, fb_w, fb_h);
    imgui_->end_frame();

    if (state_.screenshot_requested) {
      state_.screenshot_requested = false;
      const std::filesystem::path file = timestamped_screenshot_name();
      try {
        write_png(file, fb_w, fb_h, read_back_buffer(fb_w, fb_h));
        state_.status = "screenshot saved: " + file.string();
      } catch (const std::exception& e) {
        state_.status = e.what();
      }
    }
    if (last_frame && !options_.screenshot_on_exit.empty()) {
      last_pixels_ = read_back_buffer(fb_w, fb_h);
      last_size_ = {fb_w, fb_h};
    }
  }

  void cap_frame_rate(double frame_start) const {
    if (options_.fps_cap <= 0) return;
    const double left = 1.0 / options_.fps_cap - (glfwGetTime() - frame_start);
    if (left > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
  }

  void finish() {
    if (!options_.stats_on_exit.empty()) {
      std::ofstream out(options_.stats_on_exit);
      if (!out) throw std::runtime_error(options_.stats_on_exit + ": cannot write the stats file");
      nlohmann::json j = state_.summary.to_json(*state_.sim);
      if (state_.compare.mode != CompareMode::kOff) j["compare"] = compare_json(state_.compare, *state_.sim);
      j["sandbox"] = frame_json();
      out << j.dump(2) << "\n";
    }
    if (!options_.screenshot_on_exit.empty())
      write_png(options_.screenshot_on_exit, last_size_.first, last_size_.second, last_pixels_);
  }

  SandboxOptions options_;
  WorldBuilder builder_;
  SandboxState state_;
  std::string title_;
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::unique_ptr<render::ScaledView> scaled_;  // made when the render scale first drops below 1
  std::unique_ptr<ImGuiLayer> imgui_;
  OrbitController orbit_;
  InputTargets inputs_;
  WorldSnapshot last_good_;  // the snapshot before the last frame's steps
  SceneView scene_view_;     // the scene as drawn: hidden parts left out, the comparison
  int max_steps_ = 15;
  int fps_frames_ = 0;
  double fps_since_ = -1.0;
  long frames_seen_ = 0;
  double wall_seconds_ = 0.0;
  std::vector<double> frame_intervals_ms_, frame_work_ms_, draw_ms_, steps_per_frame_;
  double simulated_seconds_ = 0.0, paused_seconds_ = 0.0;
  double simulated_since_ = 0.0, paused_since_ = 0.0;  // at fps_since_
  std::vector<uint8_t> last_pixels_;
  std::pair<int, int> last_size_{0, 0};
};

}  // namespace

int run_sandbox(const SandboxOptions& options) {
  g_stop_signal = 0;
  const auto old_int = std::signal(SIGINT, on_stop_signal);
  const auto old_term = std::signal(SIGTERM, on_stop_signal);
  struct Restore {
    decltype(old_int) i, t;
    ~Restore() {
      std::signal(SIGINT, i);
      std::signal(SIGTERM, t);
    }
  } restore{old_int, old_term};
  SandboxApp app(options);
  return app.run();
}

}  // namespace lahaut::sandbox
