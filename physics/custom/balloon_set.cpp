// The balloons' arrays: adding, releasing, compacting.
#include "custom/balloon_set.hpp"

#include "forces.hpp"

#include <cmath>


namespace lahaut::custom {
namespace {

template <class T>
void compact_vector(std::vector<T>& a, const std::vector<uint8_t>& keep) {
  size_t w = 0;
  for (size_t r = 0; r < a.size(); ++r)
    if (keep[r]) a[w++] = a[r];
  a.resize(w);
}

}  // namespace

void BalloonSet::reset(int capacity) {
  capacity_ = capacity;
  auto prep = [&](auto& a) {
    a.clear();
    a.reserve(capacity);
  };
  prep(p), prep(v), prep(u), prep(anchor), prep(color);
  prep(radius), prep(small_radius), prep(offset), prep(length), prep(reach), prep(free_age);
  prep(attached);
}

bool BalloonSet::add(const BalloonInit& b, const Vec3& house_p) {
  if (size() >= capacity_) return false;
  p.push_back(b.position);
  v.push_back(b.velocity);
  u.push_back(Vec3{0.0, 1.0, 0.0});
  anchor.push_back(b.anchor);
  color.push_back(b.color);
  radius.push_back(b.radius);
  small_radius.push_back(b.small_radius);
  offset.push_back(b.offset);
  length.push_back(b.string_length);
  reach.push_back(b.reach());
  free_age.push_back(0.0);
  attached.push_back(1);
  const Vec3 d = b.position - anchor_world(size() - 1, house_p);
  const double l = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (l > 1e-12) u.back() = d / l;
  return true;
}

void BalloonSet::release(int i) {
  attached[i] = 0;
  free_age[i] = 0.0;
}

void BalloonSet::compact(const std::vector<uint8_t>& keep) {
  compact_vector(p, keep), compact_vector(v, keep), compact_vector(u, keep);
  compact_vector(anchor, keep), compact_vector(color, keep);
  compact_vector(radius, keep), compact_vector(small_radius, keep), compact_vector(offset, keep);
  compact_vector(length, keep), compact_vector(reach, keep), compact_vector(free_age, keep);
  compact_vector(attached, keep);
}

int BalloonSet::attached_count() const {
  int n = 0;
  for (uint8_t a : attached) n += a;
  return n;
}

double BalloonSet::attached_lift_units(const SceneSpec& spec) const {
  double units = 0.0;
  for (size_t i = 0; i < attached.size(); ++i)
    if (attached[i]) units += forces::balloon_lift_factor(spec, radius[i]);
  return units;
}

int BalloonSet::last_attached() const {
  for (int i = size() - 1; i >= 0; --i)
    if (attached[i]) return i;
  return -1;
}

}  // namespace lahaut::custom
