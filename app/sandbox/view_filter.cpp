#include "sandbox/view_filter.hpp"

namespace lahaut::sandbox {

void filter_snapshot(const WorldSnapshot& in, const ViewToggles& view, WorldSnapshot& out) {
  out.time = in.time;
  out.house_position = in.house_position;
  out.house_velocity = in.house_velocity;
  out.house_size = in.house_size;
  out.thrust = in.thrust;
  if (view.balloons)
    out.balloons = in.balloons;
  else
    out.balloons.clear();
  if (view.strings) {
    out.string_points = in.string_points;
    out.string_offsets = in.string_offsets;
  } else {
    out.string_points.clear();
    out.string_offsets.assign(1, 0);
  }
  if (view.curtains)
    out.curtains = in.curtains;
  else
    out.curtains.clear();
}

void filter_anim(const AnimSnapshot& in, const ViewToggles& view, AnimSnapshot& out) {
  out.motor_on = in.motor_on;
  out.bell = in.bell;
  if (view.birds)
    out.birds = in.birds;
  else
    out.birds.clear();
  if (view.pipes)
    out.pipes = in.pipes;
  else
    out.pipes.clear();
  out.billboards.clear();
  for (const AnimBillboard& b : in.billboards)
    if (b.glow > 0.0f ? view.flames : view.smoke) out.billboards.push_back(b);
}

}  // namespace lahaut::sandbox
