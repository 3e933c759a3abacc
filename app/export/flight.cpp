// record_flight: steps a Simulation frame by frame and keeps what the glTF writer bakes. The
// balloons' identities survive the backends' bookkeeping: both keep their balloons in order,
// append added ones and drop expired ones (released and past their free lifetime) without
// reordering the rest, so after every step the old list is walked against the new one: a balloon
// is the same one when its radius and colour are bit-equal and it moved less than its radius.
#include "export/flight.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

#include "sim/scripted_controls.hpp"

namespace lahaut::exporter {

namespace {

constexpr int kNotExported = -1;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool same_balloon(const BalloonView& a, const BalloonView& b) {
  if (a.radius != b.radius || a.small_radius != b.small_radius || a.color != b.color) return false;
  return glm::length(a.position - b.position) < std::max(a.radius, 1e-3f);
}

// The string of balloon slot i, resampled by arc length to n points (a sleeping string has only
// its two ends; a backend may lay its ropes at another resolution).
void resample_string(const WorldSnapshot& s, size_t i, int n, std::vector<glm::vec3>& out) {
  const bool has = i + 1 < s.string_offsets.size() && s.string_offsets[i + 1] <= s.string_points.size();
  const uint32_t a = has ? s.string_offsets[i] : 0, b = has ? s.string_offsets[i + 1] : 0;
  const glm::vec3* p = s.string_points.data() + a;
  const size_t m = b - a;
  if (m == 0) {
    const glm::vec3 at = s.balloons[i].position;
    for (int k = 0; k < n; ++k) out.push_back(at);
    return;
  }
  if (m == static_cast<size_t>(n)) {
    out.insert(out.end(), p, p + m);
    return;
  }
  std::vector<float> length(m, 0.0f);
  for (size_t k = 1; k < m; ++k) length[k] = length[k - 1] + glm::length(p[k] - p[k - 1]);
  size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const float want = length.back() * static_cast<float>(k) / static_cast<float>(n - 1);
    while (seg + 2 < m && length[seg + 1] < want) ++seg;
    const float span = m > 1 ? length[seg + 1] - length[seg] : 0.0f;
    const float u = span > 0.0f ? std::clamp((want - length[seg]) / span, 0.0f, 1.0f) : 0.0f;
    out.push_back(m > 1 ? glm::mix(p[seg], p[seg + 1], u) : p[0]);
  }
}

// The slots ordered by distance from the camera's eye, nearest first (ties: lower slot first).
std::vector<size_t> nearest_first(const WorldSnapshot& s, const glm::vec3& eye) {
  std::vector<size_t> order(s.balloons.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return glm::length(s.balloons[a].position - eye) < glm::length(s.balloons[b].position - eye);
  });
  return order;
}

class Recorder {
 public:
  Recorder(Simulation& sim, const RecordOptions& o, Flight& f) : sim_(sim), o_(o), f_(f) {
    f_.string_points = std::max(2, o.string_points);
    const WorldSnapshot& s = sim.snapshot();
    const std::vector<size_t> order = nearest_first(s, default_camera(s).eye);
    const size_t cap = o.max_balloons < 0 ? order.size() : std::min(order.size(), size_t(o.max_balloons));
    const size_t heroes = o.strings < 0 ? order.size() : std::min(order.size(), size_t(o.strings));
    ids_.assign(s.balloons.size(), kNotExported);
    std::vector<size_t> chosen(order.begin(), order.begin() + static_cast<long>(cap));
    std::sort(chosen.begin(), chosen.end());  // tracks in slot order: the file lists them so
    std::vector<char> hero(s.balloons.size(), 0);
    for (size_t k = 0; k < heroes; ++k) hero[order[k]] = 1;
    for (size_t slot : chosen) ids_[slot] = new_track(s.balloons[slot], hero[slot] != 0, 0);
    last_ = s.balloons;
  }

  // Steps to `steps`, matching identities after every step; false once diverged.
  // The script counts its steps from the flight's start (a restored state may be far into a run).
  bool step_to(long steps, const ScriptedControls* script, int canopy_frame, long start) {
    while (sim_.steps() < steps) {
      if (sim_.diverged()) return false;
      for (const auto& [t, n] : o_.additions)
        if (std::lround(t / sim_.spec().dt) == sim_.steps() - start) sim_.add_balloons(n);
      if (script != nullptr) {
        const Controls c = script->at(sim_.steps() - start, sim_.stats().balloons_attached);
        sim_.set_thrust(c.thrust);
        if (c.release_balloons > 0) sim_.release_balloons(c.release_balloons);
      }
      sim_.step();
      match(canopy_frame);
    }
    return !sim_.diverged();
  }

  void record(bool canopy) {
    const WorldSnapshot& s = sim_.snapshot();
    f_.house.push_back(s.house_position);
    f_.camera.push_back(default_camera(s));
    if (canopy) record_canopy(s);
    record_curtains(s);
    record_birds(sim_.anim_snapshot());
  }

  void finish() {
    const size_t n = f_.canopy_frames.size();
    for (BalloonTrack& t : f_.balloons) {
      hold(t.position, n);
      hold(t.orientation, n);
      if (t.keep_string) hold(t.string, n * f_.string_points);
    }
  }

 private:
  template <class T>
  static void hold(std::vector<T>& v, size_t n) {
    if (!v.empty() && v.size() < n) v.resize(n, v.back());
  }

  int new_track(const BalloonView& b, bool string, int canopy_frame) {
    BalloonTrack t;
    t.first = canopy_frame;
    t.radius = b.radius;
    t.color = b.color;
    t.keep_string = string;
    f_.balloons.push_back(std::move(t));
    ++exported_;
    return static_cast<int>(f_.balloons.size()) - 1;
  }

  // The old slots walked against the new: same balloon, or an expired one dropped (released
  // ones only); what is left of the new list was added. A track whose balloon is gone keeps its
  // last canopy frame as `last`.
  void match(int canopy_frame) {
    const std::vector<BalloonView>& now = sim_.snapshot().balloons;
    std::vector<int> ids(now.size(), kNotExported);
    size_t i = 0, j = 0;
    while (i < last_.size() && j < now.size()) {
      if (same_balloon(last_[i], now[j])) {
        ids[j++] = ids_[i++];
      } else {
        ++i;  // gone (expired)
      }
    }
    for (; j < now.size(); ++j) {
      const bool room = o_.max_balloons < 0 || exported_ < o_.max_balloons;
      ids[j] = room ? new_track(now[j], o_.strings < 0, canopy_frame) : kNotExported;
    }
    ids_ = std::move(ids);
    last_ = now;
  }

  void record_canopy(const WorldSnapshot& s) {
    const int frame = static_cast<int>(f_.canopy_frames.size());
    f_.canopy_frames.push_back(static_cast<int>(f_.house.size()) - 1);
    for (size_t slot = 0; slot < ids_.size(); ++slot) {
      if (ids_[slot] == kNotExported) continue;
      BalloonTrack& t = f_.balloons[static_cast<size_t>(ids_[slot])];
      const BalloonView& b = s.balloons[slot];
      const size_t before = static_cast<size_t>(frame);
      glm::quat q = b.orientation;
      const float qn = glm::length(q);
      q = qn > 1e-6f && std::isfinite(qn) ? q / qn : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
      if (t.position.size() < before) {  // added after frame 0: hold its first pose before it
        t.position.resize(before, b.position);
        t.orientation.resize(before, q);
      }
      t.position.push_back(finite(b.position) ? b.position : glm::vec3(0.0f));
      t.orientation.push_back(q);
      if (t.keep_string) {
        std::vector<glm::vec3> pts;
        resample_string(s, slot, f_.string_points, pts);
        if (t.string.size() < before * f_.string_points)
          for (size_t k = t.string.size() / f_.string_points; k < before; ++k)
            t.string.insert(t.string.end(), pts.begin(), pts.end());
        t.string.insert(t.string.end(), pts.begin(), pts.end());
      }
      t.last = frame;
    }
  }

  void record_curtains(const WorldSnapshot& s) {
    if (f_.curtains.empty())
      for (const CurtainView& c : s.curtains) f_.curtains.push_back({c.rows, c.cols, {}});
    for (size_t c = 0; c < f_.curtains.size() && c < s.curtains.size(); ++c) {
      const CurtainView& v = s.curtains[c];
      const size_t n = static_cast<size_t>(f_.curtains[c].rows) * f_.curtains[c].cols;
      std::vector<glm::vec3>& out = f_.curtains[c].points;
      out.insert(out.end(), v.points.begin(), v.points.begin() + static_cast<long>(std::min(n, v.points.size())));
      out.resize(out.size() + (n - std::min(n, v.points.size())), glm::vec3(0.0f));  // a short grid: padded
    }
  }

  void record_birds(const AnimSnapshot& a) {
    if (f_.birds.empty())
      for (const AnimBird& b : a.birds) f_.birds.push_back({b.scale, {}, {}, {}});
    for (size_t k = 0; k < f_.birds.size(); ++k) {
      BirdTrack& t = f_.birds[k];
      const AnimBird b = k < a.birds.size() ? a.birds[k] : AnimBird{};
      glm::quat q = b.orientation;
      const float qn = glm::length(q);
      t.position.push_back(b.position);
      t.orientation.push_back(qn > 1e-6f ? q / qn : glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
      t.flap.push_back(b.flap);
    }
  }

  Simulation& sim_;
  const RecordOptions& o_;
  Flight& f_;
  std::vector<int> ids_;  // slot -> track, or kNotExported
  std::vector<BalloonView> last_;
  int exported_ = 0;
};

}  // namespace

CameraPose default_camera(const WorldSnapshot& s) {
  // The house's box (with the roof and porch margins the renderer's framing adds) and the
  // attached balloons, seen from yaw 35, pitch -8 (render/camera.cpp's "default" preset).
  struct Sphere {
    glm::vec3 c;
    float r;
  };
  std::vector<Sphere> spheres;
  const glm::vec3 p = s.house_position, half{s.house_size.x * 0.5f + 0.3f, 0.0f, s.house_size.z * 0.5f + 0.3f};
  const glm::vec3 lo = p - glm::vec3(half.x, 0.0f, half.z), hi = p + glm::vec3(half.x, s.house_size.y + 1.0f, half.z + 0.6f);
  for (int i = 0; i < 8; ++i) spheres.push_back({{(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z}, 0.0f});
  for (const BalloonView& b : s.balloons)
    if (b.attached && finite(b.position)) spheres.push_back({b.position, b.radius});
  glm::vec3 bmin = spheres[0].c, bmax = spheres[0].c;
  for (const Sphere& sp : spheres) {
    bmin = glm::min(bmin, sp.c - glm::vec3(sp.r));
    bmax = glm::max(bmax, sp.c + glm::vec3(sp.r));
  }
  CameraPose cam;
  const glm::vec3 target = 0.5f * (bmin + bmax);
  const float yaw = glm::radians(35.0f), pitch = glm::radians(-8.0f), margin = 0.04f;
  const glm::vec3 d{std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
  const glm::vec3 right = glm::normalize(glm::cross(-d, glm::vec3(0, 1, 0))), up = glm::cross(right, -d);
  const float tv = std::tan(glm::radians(cam.fov_y_deg) * 0.5f) * (1.0f - 2.0f * margin), th = tv * cam.aspect;
  float distance = 1.0f;
  for (const Sphere& sp : spheres) {
    const glm::vec3 c = sp.c - target;
    distance = std::max(distance, (std::abs(glm::dot(c, right)) + sp.r) / th + glm::dot(c, d) + sp.r);
    distance = std::max(distance, (std::abs(glm::dot(c, up)) + sp.r) / tv + glm::dot(c, d) + sp.r);
  }
  cam.target = target;
  cam.eye = target + distance * d;
  cam.near_plane = std::max(0.05f, distance * 0.01f);
  cam.far_plane = distance * 4.0f + 600.0f;
  return cam;
}

Flight record_flight(Simulation& sim, const RecordOptions& o) {
  Flight f;
  f.scene = sim.spec().name;
  f.backend = sim.backend_name();
  f.seed = sim.spec().seed;
  f.house_size = sim.snapshot().house_size;
  f.start_time = sim.time();
  f.ground_height = static_cast<float>(sim.spec().ground.height);
  f.ground_size = static_cast<float>(sim.spec().ground.size);
  for (const AnimPipe& p : sim.anim_snapshot().pipes)
    f.pipes.push_back({p.base - sim.snapshot().house_position, p.axis, p.radius, p.length});
  if (o.thrust) sim.set_thrust(*o.thrust);
  const double dt = sim.spec().dt;
  std::optional<ScriptedControls> script;
  if (o.scripted) script.emplace(static_cast<double>(o.frames - 1) / o.fps, dt, sim.spec().thrust);
  Recorder rec(sim, o, f);
  const long start = sim.steps();
  for (long k = 0; k < o.frames; ++k) {
    const double t = static_cast<double>(k) / o.fps;
    const bool canopy = k % o.canopy_every == 0 || k == o.frames - 1;
    const int canopy_frame = static_cast<int>(f.canopy_frames.size());
    if (!rec.step_to(start + std::lround(t / dt), script ? &*script : nullptr, canopy_frame, start)) {
      f.diverged = true;
      f.divergence = sim.stats().divergence;
      f.diverged_at = sim.time();
      break;
    }
    f.times.push_back(t);
    rec.record(canopy);
    if (o.progress) o.progress(k + 1, o.frames);
  }
  rec.finish();
  return f;
}

}  // namespace lahaut::exporter
