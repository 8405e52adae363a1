// The annular Couette cell as data: two rings of equilateral triangles and the grain counts.
#pragma once

namespace ss {

// Which point of each wall triangle lies on its ring's circle. The paper gives the rings' radii
// (8.810 d, 22.800 d) without saying; only the inner ring's centre reading gives its free area
// (ChannelArea: README, "Packing fraction").
enum class RingPlacement {
  kBase,    // the midpoint of the triangle's base (the default)
  kCentre,  // the triangle's centre (centroid): the base lies a third of the height further out
};

// One ring of equilateral wall triangles, on the circle of radius `radius` as `placement` says;
// the apex points into the channel.
struct TriangleRing {
  double radius;
  int count;
  double side;
  bool apex_outward;  // inner ring: apex points away from the centre
  RingPlacement placement = RingPlacement::kBase;
};

struct CellDef {
  TriangleRing inner{8.810, 72, 0.682, true};
  TriangleRing outer{22.800, 180, 0.683, false};
  double intruder_orbit_radius = 15.8;  // d
};

const char* ToString(RingPlacement placement);

// Radii of the circles through the triangles' base midpoints and through their apexes: the free
// channel lies between the rings' apex circles.
double BaseRadius(const TriangleRing& ring);
double ApexRadius(const TriangleRing& ring);
double ChannelArea(const CellDef& cell);

struct GrainCounts {
  int large = 0;
  int small = 0;
  int total() const { return large + small; }
};

double GrainArea(const GrainCounts& counts);
double PackingFraction(const CellDef& cell, const GrainCounts& counts);

// Table I's counts when phi matches one of its rows (to 1e-4), otherwise the counts at the 1:2.75
// ratio whose packing fraction by ChannelArea is closest to phi.
GrainCounts CountsForPhi(const CellDef& cell, double phi);

}  // namespace ss
