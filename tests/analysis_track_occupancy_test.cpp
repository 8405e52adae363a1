// The grains' area fraction in an annulus (the intruder's track), against exact geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/track_occupancy.h"

namespace ss {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(TrackOccupancy, DiskAreaInsideACircleInItsLimitsAndAgainstAGrid) {
  EXPECT_DOUBLE_EQ(DiskAreaInsideCircle(0.5, 3.0, 10.0), kPi * 0.25);    // inside
  EXPECT_DOUBLE_EQ(DiskAreaInsideCircle(0.5, 11.0, 10.0), 0.0);          // outside
  EXPECT_DOUBLE_EQ(DiskAreaInsideCircle(20.0, 1.0, 10.0), kPi * 100.0);  // covers the circle
  // A disk straddling the circle, against a fine grid over the disk.
  const double a = 0.625, c = 15.6, R = 15.8;
  double inside = 0.0;
  const int n = 2000;
  const double h = 2.0 * a / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = c - a + (i + 0.5) * h, y = -a + (j + 0.5) * h;
      if ((x - c) * (x - c) + y * y <= a * a && x * x + y * y <= R * R) inside += h * h;
    }
  }
  EXPECT_NEAR(DiskAreaInsideCircle(a, c, R), inside, 2e-4);
}

TEST(TrackOccupancy, AnnulusFractionIsExactForAGrainOnTheTrackAndForNone) {
  // One grain of the track's own width centred on the track: nearly all of it lies inside.
  const std::vector<double> radius = {0.625};
  const double r_mid = 15.8, w = 0.625;
  const double annulus = kPi * ((r_mid + w) * (r_mid + w) - (r_mid - w) * (r_mid - w));
  const double on_track = AnnulusAreaFraction({15.8f, 0.0f}, radius, r_mid, w);
  const double grain_inside =
      DiskAreaInsideCircle(0.625, 15.8, r_mid + w) - DiskAreaInsideCircle(0.625, 15.8, r_mid - w);
  EXPECT_NEAR(on_track, grain_inside / annulus, 1e-8);  // xy is float
  EXPECT_NEAR(grain_inside / (kPi * 0.625 * 0.625), 1.0, 0.01);
  EXPECT_EQ(AnnulusAreaFraction({0.0f, 5.0f}, radius, r_mid, w), 0.0);
  // A grain larger than the whole cell, at the centre, fills the annulus exactly.
  EXPECT_DOUBLE_EQ(AnnulusAreaFraction({0.0f, 0.0f}, {100.0}, r_mid, w), 1.0);
}

}  // namespace
}  // namespace ss
