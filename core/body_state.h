// The mutable state of one body, as a save point keeps it: plain floats, no Box2D.
#pragma once

namespace ss {

// Floats, as Box2D holds them, so a rebuilt world is exact.
struct BodyState {
  float x = 0, y = 0, angle = 0;
  float vx = 0, vy = 0, omega = 0;
};

}  // namespace ss
