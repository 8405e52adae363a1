// Simulation units and the paper's fixed numbers (Carlevaro et al., PRE 101, 012909 (2020)).
// Length: small-grain diameter d = 1. Mass: small-grain mass m = 1. g = 1. Time: sqrt(d/g).
#pragma once

#include <cmath>

namespace ss {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 1.0;  // g, perpendicular to the plane; enters only basal friction

constexpr double kSmallDiameter = 1.0;   // d
constexpr double kLargeDiameter = 1.25;  // d_l = 1.25 d
constexpr double kLargeToSmallNumberRatio = 1.0 / 2.75;
constexpr double kGrainDensity = 4.0 / kPi;  // m per d^2: a small disk has mass 1

constexpr double kIntruderDiameter = 1.25;                   // d, the size of a large grain
constexpr double kIntruderMass = 380.0;                      // m
constexpr double kSpringConstant = 3591.98;                  // torsion spring K, m g d / rad
constexpr double kDriveOmega = 0.00432;                      // rad per time unit
constexpr double kRevolutionTime = 2.0 * kPi / kDriveOmega;  // time units per drive revolution

// Table II. Box2D mixes friction as sqrt(fA fB), so per-fixture values are chosen to give exactly
// the pair values: grain 1.2 with itself 1.20, with a wall 0.77, with the intruder 0.41.
constexpr double kFrictionGrainGrain = 1.20;
constexpr double kFrictionGrainWall = 0.77;
constexpr double kFrictionGrainIntruder = 0.41;
constexpr double kRestitution = 0.05;

// The experiment's calibration (Kozlowski et al. 2019), for converting to lab units.
constexpr double kLabSmallDiameterCm = 1.28;
constexpr double kLabSmallDiameter = 0.0128;                                    // m, d
constexpr double kLabGravity = 9.81;                                            // m / s^2
constexpr double kLabTorsionConstant = 0.431;                                   // N m / rad, the spring K stands for
inline const double kLabTimeUnit = std::sqrt(kLabSmallDiameter / kLabGravity);  // s per sqrt(d/g)
constexpr double kLabForceUnit = kLabTorsionConstant / (kSpringConstant * kLabSmallDiameter);  // N per m g
inline const double kLabDriveOmega = kDriveOmega / kLabTimeUnit;                               // rad / s

}  // namespace ss
