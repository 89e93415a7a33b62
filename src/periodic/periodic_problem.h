// The assembled periodic problem (docs/method.md sections 2-5): the time
// elements over the maneuver period, node n+1 identified with node 1 for
// attitude and boundary momenta, x_1 held, and the maneuver's constraints
// added, as equations (the nominal form) or weighted residuals (the soft
// form, docs/method.md section 10), in one of three layouts of the
// unknowns. Solved by the solvers of src/inverse/periodic_solvers.h.
#ifndef IFD_PERIODIC_PERIODIC_PROBLEM_H_
#define IFD_PERIODIC_PERIODIC_PROBLEM_H_

#include <memory>
#include <string>
#include <vector>

#include "ceres/manifold.h"
#include "ceres/ordered_groups.h"
#include "ceres/problem.h"
#include "ifd/core/trajectory.h"
#include "ifd/element/time_element.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/periodic/boundary_conditions.h"
#include "ifd/periodic/least_squares.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

// How the periodic problem's unknowns are laid out: the trajectory's own
// blocks (attitude, momenta, position per node) in a ceres::Problem; one
// block per node on a product manifold (src/periodic/node_blocks.h; the Ceres
// solve of the nominal form); or the trajectory's own blocks with the residual
// blocks in a ResidualList and no ceres::Problem (the element-block
// Newton's path, src/solvers/newton_block.h: the attitudes on the quaternion
// manifold and x_0 held by construction).
enum class ProblemLayout { kTrajectory, kNodeBlocks, kListed };

// The assembled periodic problem over a trajectory (n elements, n+1 nodes)
// whose values are the unknowns, updated in place by a solve. Node n shares
// its attitude and momenta blocks with node 0; x_0 is held constant.
class PeriodicProblem {
 public:
  // The blocks and equations (a)-(e) of src/element/time_element.h with the
  // cycle closed, x_1 held, and the maneuver's constraints added through a
  // ConstraintBuilder. Returns nullptr with *error if the constraints do not
  // add exactly kNumControls equations per element and node (and one more,
  // the phase condition, when the maneuver's period is unknown: then the
  // period is a parameter block of its own, docs/method.md section 4.3).
  // soft: the maneuver's constraints as weighted residuals (its
  // specification's references and any count), and its regularization
  // towards the controls of `regularization_start` (the trims; nullptr:
  // the trajectory's own).
  // layout: see ProblemLayout (kListed: nominal form and known period
  // only, CHECKed).
  // A two-point maneuver (Maneuver::boundary, docs/method.md section 11):
  // n+1 distinct nodes, the node constraints at all of them, and the
  // boundary conditions of src/periodic/boundary_conditions.h towards the
  // end trims of `regularization_start` (the tentative solution; nullptr:
  // the trajectory's own ends), in the form of `two_point` (nullptr: the
  // maneuver's, the split's end directions all the free ones); the
  // trajectory layout only (CHECKed), a known period, and the count 4 per
  // element and node plus 9.
  static std::unique_ptr<PeriodicProblem> Create(
      const AircraftModel& model, const Maneuver& maneuver,
      Trajectory* trajectory, std::string* error, bool soft = false,
      const Trajectory* regularization_start = nullptr,
      ProblemLayout layout = ProblemLayout::kTrajectory,
      const TwoPointForm* two_point = nullptr);

  // The Ceres problem (not of the listed layout, CHECKed).
  ceres::Problem& problem();
  // The residual blocks of the listed layout (nullptr otherwise).
  const ResidualList* listed() const {
    return layout_ == ProblemLayout::kListed ? &listed_ : nullptr;
  }
  // The residual blocks' cost functions and parameters by id, either layout.
  ResidualLookup lookup() const;
  // The parameter blocks (the listed layout's, from the trajectory: for the
  // step test of a monitor on listed blocks).
  std::vector<ParameterBlockInfo> ListedParameterBlocks() const;
  Trajectory* trajectory() { return trajectory_; }
  // The residual blocks of (a)-(e), by element.
  const std::vector<ElementEquationIds>& element_equations() const {
    return element_equations_;
  }
  // The constraints' residual blocks, per constraint.
  const std::vector<OutputBlocks>& outputs() const { return outputs_; }
  // Max-norm of (a)-(e) at the current values.
  double DynamicsResidualMaxNorm() const;
  // The residual blocks of (a)-(e), element by element, and a two-point
  // problem's boundary conditions; those of the constraints (and the soft
  // form's regularization), as added.
  std::vector<ceres::ResidualBlockId> HardBlocks() const;
  const std::vector<ceres::ResidualBlockId>& soft_blocks() const {
    return soft_blocks_;
  }
  // The step test's scales of the problem's layout (PeriodicStepScales or
  // NodeBlockStepScales).
  std::vector<BlockScales> StepScales(const AircraftModel& model) const;
  // MakeSchurOrdering: group 0 all element blocks, group 1 the rest.
  std::shared_ptr<ceres::ParameterBlockOrdering> MakeOrdering() const;
  // After a solve: node n copies node 0 (periodic), quaternions made
  // continuous, and
  // with an unknown period the grid scaled to the period found.
  void FinishSolution();

  // The period's parameter block (1 value, T [s], started at the span of
  // the trajectory's grid) when the maneuver's period is unknown; nullptr
  // when it is known.
  double* period_block() { return period_unknown_ ? &period_ : nullptr; }
  // The period: the unknown's current value, or the grid's span.
  double period() const { return period_; }

 private:
  explicit PeriodicProblem(Trajectory* trajectory);
  // Create's steps: the parameter blocks of `layout` and how residual
  // blocks are added to them; the period's block where it is unknown; the
  // maneuver's constraints (as equations, or weighted with the
  // regularization), *equations their count; the message of a count that
  // does not match the unknowns.
  ResidualAdder AddBlocks(ProblemLayout layout);
  void AddPeriodBlock(bool unknown);
  bool AddConstraints(const AircraftModel& model, const Maneuver& maneuver,
                      bool soft, const Trajectory* regularization_start,
                      const ResidualAdder& add, int* equations,
                      std::string* names, std::string* error);
  std::string CountMessage(const Maneuver& maneuver, int equations,
                           const std::string& names) const;
  Trajectory* trajectory_;
  ProblemLayout layout_ = ProblemLayout::kTrajectory;
  bool periodic_ = true;        // the maneuver's boundary is periodic
  bool shared_closure_ = true;  // node n is node 0's blocks (no heading change)
  bool period_unknown_ = false;
  std::vector<ceres::ResidualBlockId> boundary_blocks_;
  int boundary_rows_ = 0;
  BoundaryForm boundary_form_ = BoundaryForm::kPeriodic;
  double period_ = 0;
  ceres::Problem problem_;
  ResidualList listed_;
  ceres::QuaternionManifold quaternion_;  // the listed layout's attitudes
  std::vector<ElementEquationIds> element_equations_;
  std::vector<OutputBlocks> outputs_;
  std::vector<ceres::ResidualBlockId> soft_blocks_;
};

}  // namespace ifd

#endif  // IFD_PERIODIC_PERIODIC_PROBLEM_H_
