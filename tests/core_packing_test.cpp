#include <gtest/gtest.h>

#include <cmath>

#include "core/packing.h"
#include "core/units.h"
#include "test_scenes.h"

namespace ss {
namespace {

void ExpectValid(const CellDef& cell, const std::vector<GrainPlacement>& grains) {
  EXPECT_LT(LargestPackingOverlap(cell, grains), 0.01);
  const double r_in = ApexRadius(cell.inner), r_out = ApexRadius(cell.outer);
  for (const auto& g : grains) {
    const double r = std::hypot(g.x, g.y);
    ASSERT_GE(r - g.radius, r_in - 1e-3);
    ASSERT_LE(r + g.radius, r_out + 1e-3);
    ASSERT_GE(std::hypot(g.x - cell.intruder_orbit_radius, g.y), g.radius + 0.5 * kIntruderDiameter - 1e-3);
  }
}

TEST(Packing, DensestTableIRowIsValid) {
  const CellDef cell;
  const GrainCounts counts = CountsForPhi(cell, 0.7824);
  const auto grains = RandomPacking(cell, counts, 7);
  ASSERT_EQ(static_cast<int>(grains.size()), counts.total());
  ExpectValid(cell, grains);
  int large = 0;
  for (const auto& g : grains) large += g.radius == 0.5 * kLargeDiameter;
  EXPECT_EQ(large, counts.large);
}

TEST(Packing, SameSeedSamePackingOtherSeedAnother) {
  const CellDef cell = test::SmallCell();
  const GrainCounts counts = CountsForPhi(cell, 0.78);
  const auto a = RandomPacking(cell, counts, 3), b = RandomPacking(cell, counts, 3);
  const auto c = RandomPacking(cell, counts, 4);
  ExpectValid(cell, a);
  ExpectValid(cell, c);
  ASSERT_EQ(a.size(), b.size());
  bool all_same = true, any_differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    all_same = all_same && a[i].x == b[i].x && a[i].y == b[i].y;
    any_differs = any_differs || a[i].x != c[i].x;
  }
  EXPECT_TRUE(all_same);
  EXPECT_TRUE(any_differs);
}

TEST(Packing, ImpossiblePhiThrows) {
  const CellDef cell = test::SmallCell();
  EXPECT_THROW(RandomPacking(cell, CountsForPhi(cell, 0.95), 1), std::runtime_error);
}

}  // namespace
}  // namespace ss
