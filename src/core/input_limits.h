// The ranges in which a number a user gives (a flag, a value of an aircraft
// file or of a CSV file) leaves the computation meaningful: beyond them the
// reference scales of src/core/rigid_body.h, the element steps or the residuals
// under- or overflow, or an index overflows. Inputs are checked against these
// at the boundary (src/app/run_common.cc, src/model/aircraft.cc,
// src/report/trajectory_files.cc) with a message naming the input; the
// CHECKs of the residual factories then only guard programmer errors.
#ifndef IFD_CORE_INPUT_LIMITS_H_
#define IFD_CORE_INPUT_LIMITS_H_

namespace ifd::limits {

constexpr double kMinSpeed = 1e-2, kMaxSpeed = 1e4;    // airspeed [m/s]
constexpr double kMinPeriod = 1e-1, kMaxPeriod = 1e4;  // maneuver period [s]
// Length of one time element [s] (grid step of every problem).
constexpr double kMinStep = 1e-6, kMaxStep = 1e3;
constexpr double kMaxAbsTime = 1e9;  // |t| of any node [s]
// Scaled residual max-norm: below 1e-15 round-off alone exceeds it, above
// 1e-2 a "converged" solution is not a solution.
constexpr double kMinTolerance = 1e-15, kMaxTolerance = 1e-2;
constexpr int kMaxIterations = 10000;
constexpr int kMaxThreads = 1024;
// Elements of the periodic problem: Ceres indexes the Jacobian's nonzeros
// (about 1,000 per element) with int, and the problem needs memory in
// proportion (kBytesPerElement, measured; docs/performance.md). Larger
// requests are refused before any work.
constexpr int kMaxElements = 1000001;
constexpr double kBytesPerElement = 40e3;  // peak resident memory per element
// State and control magnitudes of an initial state or a control file.
constexpr double kMaxPosition = 1e8;              // |x| [m]
constexpr double kMaxBodyRate = 1e3;              // |p|, |q|, |r| [rad/s]
constexpr double kMaxControl = 1e3;               // |delta| [rad or fraction]
constexpr double kMaxQuaternionNormError = 1e-6;  // | |q| - 1 |
// Trim flags in degrees.
constexpr double kMaxAngleDeg = 1e6;  // roll angle [deg]
constexpr double kMaxRateDegS = 1e5;  // turn and roll rates [deg/s]

}  // namespace ifd::limits

#endif  // IFD_CORE_INPUT_LIMITS_H_
