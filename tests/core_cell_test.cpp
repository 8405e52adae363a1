#include <gtest/gtest.h>

#include "core/cell.h"

namespace ss {
namespace {

struct Row {
  double phi;
  int large, small;
};
const Row kTableI[] = {{0.6480, 245, 676}, {0.6589, 250, 685}, {0.6691, 253, 697},
                       {0.6797, 257, 708}, {0.6899, 260, 720}, {0.6998, 264, 730},
                       {0.7104, 268, 741}, {0.7203, 272, 751}, {0.7308, 276, 762},
                       {0.7414, 280, 773}, {0.7513, 284, 783}, {0.7619, 288, 794},
                       {0.7724, 292, 805}, {0.7824, 296, 815}};

TEST(Cell, EveryTableIRowIsWithinOnePercentOfItsPhi) {
  const CellDef cell;
  for (const Row& row : kTableI) {
    const GrainCounts counts = CountsForPhi(cell, row.phi);
    EXPECT_EQ(counts.large, row.large) << row.phi;
    EXPECT_EQ(counts.small, row.small) << row.phi;
    EXPECT_NEAR(PackingFraction(cell, counts) / row.phi, 1.0, 0.01) << row.phi;
  }
}

TEST(Cell, ChannelIsTheAnnulusBetweenTheApexes) {
  const CellDef cell;
  EXPECT_NEAR(ApexRadius(cell.inner), 8.810 + 0.682 * 0.8660254, 1e-6);
  EXPECT_NEAR(ApexRadius(cell.outer), 22.800 - 0.683 * 0.8660254, 1e-6);
  EXPECT_NEAR(ChannelArea(cell), 1271.86, 0.01);
}

TEST(Cell, OtherPhiUsesTheNumberRatioAndHitsPhi) {
  const CellDef cell;
  for (double phi : {0.60, 0.7000, 0.775}) {
    const GrainCounts counts = CountsForPhi(cell, phi);
    EXPECT_NEAR(static_cast<double>(counts.small) / counts.large, 2.75, 0.02) << phi;
    EXPECT_NEAR(PackingFraction(cell, counts), phi, 0.001) << phi;
  }
}

}  // namespace
}  // namespace ss
