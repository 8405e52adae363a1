// How full the intruder's track is: the grains' area inside the annulus |r - r_mid| < half_width
// over the annulus's area, from one snapshot. The "how empty the intruder's track is":
// r_mid 15.8 d (the intruder's orbit), half_width 0.625 d (its radius).
#pragma once

#include <vector>

namespace ss {

// The area of the disk of radius `a` at distance `c` from the origin that lies inside the
// circle of radius R about the origin (exact: the two circles' lens, or either whole disk).
double DiskAreaInsideCircle(double a, double c, double R);

// xy holds x0, y0, x1, y1, ... (d), radius one value per grain (d). Each grain's area inside the
// annulus is exact; overlaps between grains (at most Box2D's slop) are counted twice.
double AnnulusAreaFraction(const std::vector<float>& xy, const std::vector<double>& radius, double r_mid,
                           double half_width);

}  // namespace ss
