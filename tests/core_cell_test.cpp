#include <gtest/gtest.h>

#include <cmath>

#include "core/cell.h"

namespace ss {
namespace {

struct Row {
  double phi;
  int large, small;
};
const Row kTableI[] = {{0.6480, 245, 676}, {0.6589, 250, 685}, {0.6691, 253, 697}, {0.6797, 257, 708},
                       {0.6899, 260, 720}, {0.6998, 264, 730}, {0.7104, 268, 741}, {0.7203, 272, 751},
                       {0.7308, 276, 762}, {0.7414, 280, 773}, {0.7513, 284, 783}, {0.7619, 288, 794},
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

// Table I's counts over its phi give one free area, 1282.1-1282.5 d^2 on 13 of 14 rows (0.648:
// 1283.3). With the inner ring's triangles centred on r = 8.810 (apexes at 9.204 d) and the outer
// ring's bases on r = 22.800 (apexes at 22.209 d), the channel is 1283.4 d^2; its apex radii as
// the paper rounds numbers, 9.2 and 22.2 d, give 1282.40, Table I's own.
TEST(Cell, InnerRingCentredOnItsRadiusGivesTheTableIFreeArea) {
  CellDef cell;
  cell.inner.placement = RingPlacement::kCentre;
  EXPECT_NEAR(BaseRadius(cell.inner), 8.810 - 0.682 * 0.8660254 / 3.0, 1e-6);
  EXPECT_NEAR(ApexRadius(cell.inner), 8.810 + 2.0 * 0.682 * 0.8660254 / 3.0, 1e-6);
  EXPECT_NEAR(ChannelArea(cell), 1283.4, 0.05);
  const double r_in = std::round(ApexRadius(cell.inner) * 10.0) / 10.0;
  const double r_out = std::round(ApexRadius(cell.outer) * 10.0) / 10.0;
  EXPECT_NEAR(3.14159265358979 * (r_out * r_out - r_in * r_in), 1282.40, 0.005);
  for (const Row& row : kTableI) {
    const GrainCounts counts = CountsForPhi(cell, row.phi);  // still the paper's cell: Table I's counts
    EXPECT_EQ(counts.large, row.large) << row.phi;
    EXPECT_NEAR(PackingFraction(cell, counts) / row.phi, 1.0, 0.001) << row.phi;
  }
  CellDef outer_centred;
  outer_centred.outer.placement = RingPlacement::kCentre;  // the outer ring's apexes move in by h/3
  EXPECT_NEAR(ApexRadius(outer_centred.outer), 22.800 - 2.0 * 0.683 * 0.8660254 / 3.0, 1e-6);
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
