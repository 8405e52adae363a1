// What a run records: one sample every MethodDef::record_interval steps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ss {

struct Series {
  std::vector<std::int64_t> step;
  std::vector<double> time;             // sqrt(d/g)
  std::vector<double> theta_drive;      // rad, omega * t
  std::vector<double> theta_intruder;   // rad, unwrapped
  std::vector<double> omega_intruder;   // rad per time unit, about the cell centre
  std::vector<double> spring_force;     // m g, tangential pull of the torsion spring
  std::vector<double> max_overlap;      // d, largest overlap among touching contacts
  std::vector<std::int32_t> contacts;   // touching contacts
  std::vector<double> kinetic_energy;   // m g d, grains only, translational + rotational
  std::vector<double> intruder_radius;  // d

  std::size_t size() const { return step.size(); }
};

// Grain positions at a coarser interval, for pictures. xy holds x0, y0, x1, y1, ... per snapshot.
struct Snapshots {
  std::vector<std::int64_t> step;
  std::vector<double> radius;          // d, per grain, once
  std::vector<std::vector<float>> xy;  // d
};

enum class RunStatus { kDone, kFailed, kUnstable };
const char* ToString(RunStatus status);

}  // namespace ss
