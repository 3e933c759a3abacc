// The uniform grid returns exactly what a brute-force search returns.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "anim/neighbour_grid.hpp"
#include "rng.hpp"

namespace lahaut::anim {
namespace {

std::vector<glm::vec3> random_points(Rng& rng, int n, float half) {
  std::vector<glm::vec3> p(n);
  for (auto& q : p)
    q = {rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-half, half)};
  return p;
}

void expect_same(const NeighbourGrid& grid, const std::vector<glm::vec3>& pts, const glm::vec3& q,
                 float r) {
  std::vector<uint32_t> a, b;
  grid.query(q, r, a);
  brute_force_within(pts, q, r, b);
  std::sort(a.begin(), a.end());
  ASSERT_EQ(a, b) << "query (" << q.x << ", " << q.y << ", " << q.z << ") r " << r;
}

TEST(NeighbourGrid, EqualsBruteForceOnRandomPoints) {
  Rng rng(11);
  for (int n : {1, 2, 50, 2000}) {
    const auto pts = random_points(rng, n, 20.0f);
    for (float cell : {0.5f, 3.0f, 10.0f}) {
      NeighbourGrid grid;
      grid.build(pts, cell);
      ASSERT_EQ(grid.size(), pts.size());
      for (int k = 0; k < 200; ++k) {
        const float r =
            static_cast<float>(rng.uniform(0.1, 12.0));  // smaller and larger than a cell
        const glm::vec3 q =
            k % 2 ? pts[rng.below(n)]
                  : glm::vec3(rng.uniform(-25, 25), rng.uniform(-25, 25), rng.uniform(-25, 25));
        expect_same(grid, pts, q, r);
      }
    }
  }
}

TEST(NeighbourGrid, ExactWhenAFarOutlierForcesBiggerCells) {
  Rng rng(5);
  auto pts = random_points(rng, 1000, 5.0f);
  pts.push_back({1e5f, -3e4f, 2e5f});  // the box would need ~10^15 cells of 0.5
  NeighbourGrid grid;
  grid.build(pts, 0.5f);
  EXPECT_GT(grid.cell_size(), 0.5f);
  EXPECT_LE(grid.cell_count(), 32768);
  for (int k = 0; k < 200; ++k)
    expect_same(grid, pts, pts[rng.below(1000)], static_cast<float>(rng.uniform(0.1, 3.0)));
  expect_same(grid, pts, pts.back(), 1.0f);
}

TEST(NeighbourGrid, RebuildsReuseAndPayloadFollowsItsPoint) {
  Rng rng(9);
  NeighbourGrid grid;
  for (int round = 0; round < 3; ++round) {
    const auto pts = random_points(rng, 500, 8.0f);
    std::vector<glm::vec3> payload(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) payload[i] = glm::vec3(static_cast<float>(i), 0, 0);
    grid.build(pts, 2.0f, payload);
    int visited = 0;
    grid.for_each_within_payload(pts[7], 3.0f,
                                 [&](uint32_t j, float d2, const glm::vec3& p, const glm::vec3& v) {
                                   EXPECT_EQ(p, pts[j]);
                                   EXPECT_EQ(v.x, static_cast<float>(j));
                                   const glm::vec3 d = pts[j] - pts[7];
                                   EXPECT_FLOAT_EQ(d2, d.x * d.x + d.y * d.y + d.z * d.z);
                                   ++visited;
                                 });
    EXPECT_GE(visited, 1);  // itself
    // Every point exactly once in the cell order.
    std::vector<uint32_t> order(grid.order().begin(), grid.order().end());
    std::sort(order.begin(), order.end());
    for (size_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], i);
  }
  grid.build({}, 1.0f);
  std::vector<uint32_t> out{1, 2};
  grid.query({0, 0, 0}, 5.0f, out);
  EXPECT_TRUE(out.empty());
}

TEST(NeighbourGrid, OccupancyMeasuresDensity) {
  // 8 points in one cell: each shares it with 8.
  std::vector<glm::vec3> pts;
  for (int i = 0; i < 8; ++i) pts.push_back({0.1f * i, 0.0f, 0.0f});
  NeighbourGrid grid;
  grid.build(pts, 10.0f);
  EXPECT_DOUBLE_EQ(grid.mean_cell_occupancy(), 8.0);
}

}  // namespace
}  // namespace lahaut::anim
