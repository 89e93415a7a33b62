// What the two classic time-marching inverse methods share (the baselines
// against which the periodic time elements are compared): their options, their
// result as a Trajectory (so that the reports write the same nodes.csv and
// elements.csv), the start from the trimmed state at t = 0, and the guard
// that stops a march honestly where it diverges.
//
//   differentiation.h  Kato & Sugiura, JGCD 9(2), 1986
//   integration.h      Hess, Gao & Wang, JGCD 14(5), 1991
//
// Both march forward from the trim at t = 0 of the maneuver's reference
// (SteadyConditionOf(maneuver, 0)); neither knows the end of the maneuver,
// so neither is periodic. The grid is uniform, t_k = k T / n, k = 0..n.
//
// Notation (src/core/notation.h): q = q_ib [w, x, y, z] body to inertial,
// v_b, omega_b body components, controls delta = (aileron, elevator,
// rudder [rad], throttle [-]).
#ifndef IFD_BASELINES_MARCHING_H_
#define IFD_BASELINES_MARCHING_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/trim/trim.h"

namespace ifd {

struct MarchingOptions {
  double tolerance = 1e-10;  // per-step scaled residual max-norm
  int max_iterations = 30;   // Newton iterations per step
  // The divergence guard: a march stops (an error, never a clipped or
  // filtered result) when a surface leaves +/- max_surface, the throttle
  // leaves [throttle_min, throttle_max], or the angle of attack or sideslip
  // leaves +/- max_flow_angle. These are far outside any aircraft's range:
  // they only catch a solution that grows without bound.
  double max_surface = 60 * kDegree;           // [rad]
  double throttle_min = -5, throttle_max = 5;  // [-]
  double max_flow_angle = 45 * kDegree;        // [rad]
  // Differentiation method: order of the backward differences of the
  // attitude history (1: two-point rate, three-point acceleration; 2: BDF2
  // rate, four-point second-order acceleration).
  int difference_order = 2;
  // Integration method: RK4 sub-steps per grid step, at most this long [s].
  double max_substep = 0.025;
};

// Where and how a march stopped.
struct MarchingFailure {
  int step = -1;     // k of the grid time t_k that could not be solved
  double time = 0;   // t_k [s]
  std::string what;  // "diverged", "Newton stalled", ...
  // Growth seen over the last steps before the stop: the geometric mean of
  // |d_k| / |d_{k-1}|, d_k = max-norm of the step-to-step change of the
  // surfaces, over the last (up to) 5 steps; and the largest surface
  // deflection reached [rad].
  double growth_per_step = 0;
  double max_surface = 0;
};

struct MarchingSolution {
  std::string method;     // "differentiation" | "integration"
  Trajectory trajectory;  // nodes t_0..t_n, elements with their controls
  // Controls at the nodes (differentiation) or held on the steps
  // (integration; then nodal_controls[k] is the control of step k-1 -> k,
  // and nodal_controls[0] the trim).
  std::vector<Eigen::Vector4d> nodal_controls;
  TrimResult initial_trim;
  std::vector<int> iterations;  // Newton iterations per step
  int total_iterations = 0;
  int max_iterations = 0;
  double max_residual = 0;  // worst accepted per-step residual
  double seconds = 0;
  bool completed = false;
  MarchingFailure failure;  // when !completed
};

// Checks that the maneuver can be marched: a piloting condition (one
// residual on the attitude) at t = 0, and n >= 1, T > 0. False with *error
// naming the maneuver and what is missing.
bool CheckMarchable(const Maneuver& maneuver, int n, const Scales& scales,
                    std::string* error);

// The trim at t = 0 of the maneuver's reference (the marching start).
bool TrimAtStart(const AircraftModel& model, const Maneuver& maneuver,
                 const MarchingOptions& options, TrimResult* trim,
                 std::string* error);

// The start of a march, after CheckMarchable and the method's own checks:
// *solution reset for `method` ("differentiation", "integration"), the trim
// at t = 0 (TrimAtStart), the uniform grid of n steps over the period, node
// 0 at the trim (on the reference's path where it has one, else at the
// origin) and the trim's controls the first nodal controls.
bool StartMarch(const AircraftModel& model, const Maneuver& maneuver, int n,
                const MarchingOptions& options, const std::string& method,
                MarchingSolution* solution, std::string* error);

// The march stopped at step k (time t) for `what`: solution->failure with
// the controls' growth (MeasureGrowth).
void StopMarch(int k, double t, const std::string& what,
               MarchingSolution* solution);

// The divergence guard of MarchingOptions on the controls and flow angles
// of step k; false with the failure filled (growth from the history).
bool WithinGuard(const MarchingOptions& options, int k, double t,
                 const Eigen::Vector4d& delta, const Eigen::Vector3d& v_b,
                 const std::vector<Eigen::Vector4d>& history,
                 MarchingFailure* failure);
// Fills the growth fields of *failure from the control history.
void MeasureGrowth(const std::vector<Eigen::Vector4d>& history,
                   MarchingFailure* failure);

// "the differentiation method stopped at step k (t = ... s): <what>;
// growth ... per step, surfaces up to ... deg".
std::string FailureMessage(const MarchingSolution& solution);

// The maneuver's piloting residual at t evaluated at q (scaled, one entry).
double PilotingResidual(const Maneuver& maneuver, double t,
                        const Scales& scales, const Eigen::Vector4d& q);

// Central difference of the reference velocity,
// (v(t + h) - v(t - h)) / (2 h), h = kAccelerationStep: the prescribed
// inertial acceleration [m/s^2].
inline constexpr double kAccelerationStep = 1e-4;  // [s]
Eigen::Vector3d ReferenceAcceleration(const ReferenceMotion& reference,
                                      double t);

// Builds the element blocks of a marched trajectory whose nodes (q, x, pb)
// are set: v_i the mean of the nodal inertial velocities, omega_i and h_i
// from the attitudes (FillRotationFromAttitudes), delta_i = controls[i].
void FillElements(const RigidBody& body,
                  const std::vector<Eigen::Vector4d>& controls,
                  Trajectory* trajectory);

}  // namespace ifd

#endif  // IFD_BASELINES_MARCHING_H_
