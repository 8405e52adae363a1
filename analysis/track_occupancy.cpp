#include "analysis/track_occupancy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ss {

namespace {

constexpr double kPi = 3.141592653589793;

// The circular segment of a circle of radius r cut by a chord at distance d from its centre.
double Segment(double r, double d) { return r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d); }

}  // namespace

double DiskAreaInsideCircle(double a, double c, double R) {
  if (c + a <= R) return kPi * a * a;  // the disk lies inside
  if (c >= R + a) return 0.0;          // outside
  if (c + R <= a) return kPi * R * R;  // the circle lies inside the disk
  // The radical line lies at x from the origin along the line of centres.
  const double x = (c * c + R * R - a * a) / (2.0 * c);
  return Segment(R, x) + Segment(a, c - x);
}

double AnnulusAreaFraction(const std::vector<float>& xy, const std::vector<double>& radius, double r_mid,
                           double half_width) {
  if (xy.size() != 2 * radius.size())
    throw std::invalid_argument("AnnulusAreaFraction: xy must hold 2 values per grain");
  if (!(half_width > 0.0) || !(r_mid > half_width))
    throw std::invalid_argument("AnnulusAreaFraction: need r_mid > half_width > 0");
  const double r_in = r_mid - half_width, r_out = r_mid + half_width;
  double area = 0.0;
  for (std::size_t i = 0; i < radius.size(); ++i) {
    const double c = std::hypot(static_cast<double>(xy[2 * i]), static_cast<double>(xy[2 * i + 1]));
    const double a = radius[i];
    if (c + a <= r_in || c - a >= r_out) continue;
    area += DiskAreaInsideCircle(a, c, r_out) - DiskAreaInsideCircle(a, c, r_in);
  }
  return area / (kPi * (r_out * r_out - r_in * r_in));
}

}  // namespace ss
