// BalloonSolver's part of a saved state: the slots (in their spatial order), the Verlet list's
// pairs and what it was built from. The order decides the order of the Gauss-Seidel sweeps, so a
// restored solver must have the very same one for the run to continue bit for bit; the contact
// list itself is made again from its pairs (assign is a stable sort of them).
#include "custom/balloon_solver.hpp"

namespace lahaut::custom {

void BalloonSolver::save(StateWriter& w) const {
  w.tag("SOLV");
  w.put<int32_t>(n_);
  w.put<uint8_t>(layout_valid_), w.put<uint8_t>(list_valid_);
  w.put(p_), w.put(v_), w.put(u_), w.put(p0_), w.put(anchor_);
  w.put(reach_), w.put(offset_), w.put(length_), w.put(knot_);
  w.put(attached_), w.put(balloon_), w.put(ls_), w.put(big_), w.put(small_);
  w.put(built_), w.put(centroid_), w.put(mean_v_);
  w.put(allowed_), w.put(r_max_), w.put(offset_max_), w.put(rebuilds_);
  w.put(found_);  // the list's pairs in slot numbering, as the last rebuild left them
}

void BalloonSolver::load(StateReader& r) {
  r.expect("SOLV");
  n_ = r.get<int32_t>();
  layout_valid_ = r.get<uint8_t>() != 0;
  list_valid_ = r.get<uint8_t>() != 0;
  r.get(p_), r.get(v_), r.get(u_), r.get(p0_), r.get(anchor_);
  r.get(reach_), r.get(offset_), r.get(length_), r.get(knot_);
  r.get(attached_), r.get(balloon_), r.get(ls_), r.get(big_), r.get(small_);
  r.get(built_), r.get(centroid_), r.get(mean_v_);
  r.get(allowed_), r.get(r_max_), r.get(offset_max_), r.get(rebuilds_);
  r.get(found_);
  const size_t n = static_cast<size_t>(n_);
  const bool sized = n_ >= 0 && p_.size() == n && v_.size() == n && u_.size() == n &&
                     p0_.size() == n && anchor_.size() == n && reach_.size() == n &&
                     offset_.size() == n && length_.size() == n && knot_.size() == n &&
                     attached_.size() == n && balloon_.size() == n && ls_.size() == n &&
                     big_.size() == n && small_.size() == n;
  if (!sized) throw StateError("state malformed: the solver's slot arrays differ in length");
  for (int32_t i : balloon_)
    if (i < 0 || i >= n_) throw StateError("state malformed: a slot names a balloon that does not exist");
  for (const SpherePair& q : found_)
    if (q.a < 0 || q.b < 0 || q.a >= 2 * n_ || q.b >= 2 * n_)
      throw StateError("state malformed: a contact pair names a slot that does not exist");
  if (list_valid_) {
    if (built_.size() != 2 * n) throw StateError("state malformed: the contact list's positions");
    contacts_.assign(n_, n_ / 2, found_, big_.data(), small_.data());
  } else {
    contacts_.clear();
  }
}

}  // namespace lahaut::custom
