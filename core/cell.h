// The annular Couette cell as data: two rings of equilateral triangles and the grain counts.
#pragma once

namespace ss {

// One ring of equilateral wall triangles. The base of each triangle lies on the circle of
// radius `radius` (its midpoint exactly on it); the apex points into the channel.
struct TriangleRing {
  double radius;
  int count;
  double side;
  bool apex_outward;  // inner ring: apex points away from the centre
};

struct CellDef {
  TriangleRing inner{8.810, 72, 0.682, true};
  TriangleRing outer{22.800, 180, 0.683, false};
  double intruder_orbit_radius = 15.8;  // d
};

// Radii of the circles through the triangle apexes: the free channel lies between them.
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
