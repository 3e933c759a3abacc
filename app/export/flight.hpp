// Flight: a run sampled at a fixed frame rate, as plain data the glTF writer bakes: the house's
// path, every balloon's path under a stable identity (balloons released, removed when their free
// lifetime ends, or added keep their track), the strings resampled to a fixed number of points,
// the curtains' particles, the birds' poses and wing weights. record_flight fills it from a
// Simulation; nothing here knows of glTF.
#pragma once

#include <functional>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "physics/backend.hpp"
#include "sim/simulation.hpp"

namespace lahaut::exporter {

struct BalloonTrack {
  int first = 0, last = -1;  // canopy frames it is in the world, [first, last]
  float radius = 1.0f;
  glm::vec3 color{0.8f};
  bool keep_string = false;
  std::vector<glm::vec3> position;   // one per canopy frame (held before first and after last)
  std::vector<glm::quat> orientation;
  std::vector<glm::vec3> string;     // string_points per canopy frame, when keep_string
  bool present(int frame) const { return frame >= first && frame <= last; }
};

struct BirdTrack {
  float scale = 1.0f;
  std::vector<glm::vec3> position;
  std::vector<glm::quat> orientation;
  std::vector<float> flap;  // 0 wings up .. 1 wings down (overshoots: the flock's extrapolation)
};

struct CurtainTrack {
  int rows = 0, cols = 0;
  std::vector<glm::vec3> points;  // rows * cols per frame, row-major
};

// The default camera: the renderer's default view direction (35 degrees right of the front, 8
// below the horizon, 40-degree vertical field of view) framing the house and canopy, as
// `lahaut render` frames every frame anew (so an export's camera follows the rising house).
struct CameraPose {
  glm::vec3 eye{0.0f}, target{0.0f};
  float fov_y_deg = 40.0f, aspect = 16.0f / 9.0f, near_plane = 0.1f, far_plane = 1000.0f;
};

// An exhaust pipe at rest, in the house's frame (the animation layer's placement at frame 0).
struct FlightPipe {
  glm::vec3 base{0.0f}, axis{0.0f, 0.0f, -1.0f};
  float radius = 0.05f, length = 0.3f;
};

struct Flight {
  std::vector<double> times;         // every frame, seconds: frame k at k / fps
  std::vector<int> canopy_frames;    // the frames the balloons and strings are sampled at
  std::vector<glm::vec3> house;      // base centre, per frame
  glm::vec3 house_size{1.0f};
  float ground_height = 0.0f, ground_size = 80.0f;
  int string_points = 0;             // per kept string
  std::vector<BalloonTrack> balloons;
  std::vector<CurtainTrack> curtains;
  std::vector<BirdTrack> birds;
  std::vector<FlightPipe> pipes;
  std::vector<CameraPose> camera;  // per frame
  std::string scene, backend;
  uint64_t seed = 0;
  double start_time = 0.0;  // the simulation's time at frame 0 (0 unless started from a saved state)
  bool diverged = false;
  std::string divergence;
  double diverged_at = 0.0;
};

struct RecordOptions {
  long frames = 2;
  double fps = 30.0;
  int strings = -1;       // strings kept: -1 all, 0 none, N the N "hero" strings nearest the camera
  int max_balloons = -1;  // -1 all, N the N nearest the camera at frame 0 (later ones while room)
  int canopy_every = 1;   // balloons and strings on every this-many frames (and the last)
  int string_points = 8;  // points (tube rings, joints) per string, resampled by arc length
  bool scripted = false;  // compare's flight over the export's length (sim/scripted_controls.hpp)
  std::optional<Vec3> thrust;  // held the whole run (--boost, --motor)
  // Balloons added at the chimney during the flight: {seconds from the start, count}, each
  // given to the step that starts at that time (as the sandbox's Add button does).
  std::vector<std::pair<double, int>> additions;
  std::function<void(long done, long total)> progress;  // after each frame
};

// Steps `sim` from where it is: frame k is the state after round(k / fps / dt) steps. Stops at the
// first frame the backend has diverged at (flight.diverged says so; the frames before are kept).
Flight record_flight(Simulation& sim, const RecordOptions& options);

// The default camera for a snapshot (CameraPose).
CameraPose default_camera(const WorldSnapshot& snapshot);

}  // namespace lahaut::exporter
