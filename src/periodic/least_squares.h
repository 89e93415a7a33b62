// Beyond the nominal case (docs/method.md section 10): control limits as
// bounds on the control entries of the element blocks, the soft form of a
// maneuver's constraints (weighted least-squares residuals against the
// element equations kept by a large relative weight), and what the report
// shows of them (deviation of every prescribed output, time on a limit).
#ifndef IFD_PERIODIC_LEAST_SQUARES_H_
#define IFD_PERIODIC_LEAST_SQUARES_H_

#include <array>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "ceres/problem.h"
#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"
#include "ifd/maneuvers/constraints/specification.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

// The residual blocks of one constraint in the assembled problem and how to
// read them: deviation [SI] = |r| * si_per_residual (r as evaluated,
// weighted in the soft form).
struct OutputBlocks {
  std::string name;  // the constraint type
  // Its soft-form unit (maneuvers/constraints/constraint_kinds.h); nullptr
  // for a type without one.
  const SoftFormUnit* unit = nullptr;
  double reference = 0;  // [SI] (the soft form's weight is 1/reference)
  double si_per_residual = 1;
  std::vector<ceres::ResidualBlockId> blocks;
};

// Adds the maneuver's constraints through *builder: as they are (soft ==
// nullptr), or each multiplied by residual_unit / reference. Fills
// *outputs. False with *error for a constraint type without a soft form or
// a reference that is not positive.
bool AddSpecifiedConstraints(const std::vector<const Constraint*>& constraints,
                             const Specification* soft, const Scales& scales,
                             double dt, ConstraintBuilder* builder,
                             std::vector<OutputBlocks>* outputs,
                             std::string* error);

// The soft form's regularization: on every element, for each control with
// a reference, (delta_i,k - start_i,k) / ref_k with the start's
// controls (the trims); and for each control with a reference rate, on
// every pair of consecutive elements (the last and the first too: the
// grid is periodic) ControlRateResidual. Adds to *builder (counted as its
// equations).
void AddControlRegularization(const Specification& soft,
                              const Trajectory& start,
                              ConstraintBuilder* builder);

// The active set of the control limits (docs/method.md section 10): per
// element and control, 0 free, -1 held on its lower limit, +1 on its
// upper one.
using ControlHolds = std::vector<std::array<int, kNumControls>>;

// Holds the held controls constant in the problem (a SubsetManifold on
// their element blocks) and removes their entries from the step-test
// scales *scales (which must then match the blocks' tangent sizes).
void HoldControls(const ControlHolds& holds, Trajectory* trajectory,
                  ceres::Problem* problem, std::vector<BlockScales>* scales);

// The limits the active set works with: per control whether it is
// limited, and the (possibly relaxed, see SolvePeriodicFrom) limits [SI].
struct ControlBounds {
  std::array<bool, kNumControls> on{};
  std::array<double, kNumControls> lower{}, upper{};
};
ControlBounds BoundsOf(const AircraftModel& model,
                       const std::array<bool, kNumControls>& limits);

// Moves every free control of `bounds` that is outside them onto the limit
// and holds it there, and every held one onto its (possibly moved) limit;
// returns how many free controls became held.
int HoldViolations(const ControlBounds& bounds, Trajectory* trajectory,
                   ControlHolds* holds);

// Releases the held controls whose multiplier has the wrong sign: the
// cost's gradient g = d(1/2 |r|^2)/d delta pointing out of the limit
// (g > 0 on an upper limit, g < 0 on a lower one: moving inside lowers the
// cost). Returns how many. `gradient` per element.
int ReleaseHolds(const std::vector<Eigen::Vector4d>& gradient,
                 ControlHolds* holds);

// The deviation of one prescribed output over the maneuver.
struct OutputDeviation {
  std::string name;
  std::string display_unit;
  double display_scale = 1;
  double reference = 0;       // [SI]
  std::vector<double> t;      // of each residual block (node, or mid-element)
  std::vector<double> value;  // |deviation| [SI]
  double max = 0, rms = 0;    // [SI]
};
std::vector<OutputDeviation> EvaluateOutputDeviations(
    const ResidualLookup& lookup, const Trajectory& trajectory,
    const std::vector<OutputBlocks>& outputs);

// Per control: its limits, whether applied, and the time spent on each.
struct ControlLimitUse {
  bool applied = false;
  double lower = 0, upper = 0;  // [SI], infinite where none
  double seconds_on_lower = 0, seconds_on_upper = 0;
  std::vector<bool> on_limit;  // per element
};
// An element's control is on a limit within 1e-9 of the limit's span (or
// of 1 for a one-sided limit).
std::vector<ControlLimitUse> FindControlLimitUse(
    const AircraftModel& model, const std::array<bool, kNumControls>& limits,
    const Trajectory& trajectory);

// Max-norm of the element equations' residuals (a)-(e), scaled.
double DynamicsResidualMaxNorm(
    const ResidualLookup& lookup,
    const std::vector<ceres::ResidualBlockId>& element_blocks);

}  // namespace ifd

#endif  // IFD_PERIODIC_LEAST_SQUARES_H_
