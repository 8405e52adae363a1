// The soft torsion spring that drags the intruder: its far end turns at omega, it only pulls.
#pragma once

namespace ss {

// Drive angle from the step count, never accumulated, so it carries no round-off drift.
inline double DriveAngle(double omega, double dt, long long step) { return omega * dt * step; }

// Torque K (theta_drive - theta_intruder) when positive, else 0: the spring cannot push.
inline double SpringTorque(double K, double theta_drive, double theta_intruder) {
  const double torque = K * (theta_drive - theta_intruder);
  return torque > 0.0 ? torque : 0.0;
}

}  // namespace ss
