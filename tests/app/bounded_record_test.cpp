// The bounded records behind the step and frame medians of long runs (Simulation::step_ms, the
// sandbox's exit stats): never more than 2 keep values, always the latest, in order.
#include <gtest/gtest.h>

#include "sim/bounded_record.hpp"

namespace lahaut {
namespace {

TEST(BoundedRecord, KeepsTheLatestValuesInOrderAndNeverTwiceTheBound) {
  constexpr size_t keep = 8;
  std::vector<double> r;
  for (int i = 0; i < 100; ++i) {
    append_bounded(r, i, keep);
    ASSERT_LT(r.size(), 2 * keep);
    EXPECT_GE(r.size(), std::min<size_t>(i + 1, keep));
    for (size_t k = 0; k < r.size(); ++k) ASSERT_EQ(r[k], i - static_cast<double>(r.size() - 1 - k));
  }
}

}  // namespace
}  // namespace lahaut
