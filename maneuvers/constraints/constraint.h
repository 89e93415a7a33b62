// The constraint seam of the periodic problem (docs/method.md section 5).
// A maneuver poses its problem by constraint equations C = 0 on the
// unknowns; each Constraint adds its residual blocks through a
// ConstraintBuilder, which knows the element and node blocks of the grid, and
// the builder counts the equations, so that the count check (kNumControls
// equations per element and node in the nominal case) is generic.
//
// A new constraint type: a residual header in residuals/ and a row in the
// table of maneuvers/constraints/constraint_kinds.cc (or, in a user's own
// project, any class derived from Constraint); the problem assembly does not
// change.
#ifndef IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_H_
#define IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_H_

#include <string>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/problem.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/trajectory.h"
#include "ifd/element/time_element.h"

namespace ifd {

// The blocks of a periodic problem on the grid t_1 < ... < t_{n+1}
// (indices from 0 here: elements i = 0..n-1, nodes j = 0..n). Attitude and
// momenta of node n are those of node 0; node 0's position is held (the
// translation gauge). In a two-point problem (periodic false) the n+1
// nodes are distinct, and the constraints on node attitudes and states are
// posed at all of them (docs/method.md section 11).
class ConstraintBuilder {
 public:
  // `law_period` > 0: the times t() at which the constraints evaluate their
  // laws are the grid's scaled to span [t_0, t_0 + law_period] (the phase
  // of an unknown period, see Maneuver::period_unknown); 0: the grid's.
  ConstraintBuilder(Trajectory* trajectory, const Scales& scales,
                    ceres::Problem* problem, double law_period = 0,
                    bool periodic = true);

  // The times of the nodes for the constraints' laws (see above).
  const std::vector<double>& t() const { return t_; }
  int num_elements() const { return trajectory_->num_elements(); }
  // The nodes with attitudes and momenta of their own: n (periodic) or n+1.
  int num_state_nodes() const { return num_elements() + (periodic_ ? 0 : 1); }
  const Scales& scales() const { return scales_; }

  // The parameter blocks (see src/element/time_element.h for their layouts).
  double* element(int i);   // [v, omega, h, delta], i = 0..n-1
  double* attitude(int j);  // q, j = 0..n (periodic: n is 0)
  double* position(int j);  // x, j = 0..n
  double* momenta(int j);   // [lb, hb], j = 0..n (periodic: n is 0)

  // Adds `cost` (the builder's problem takes ownership) on the blocks it
  // names, in order, and counts its residuals as constraint equations.
  void Add(ceres::CostFunction* cost, const std::vector<double*>& blocks);
  // Shorthands for the common kinds.
  void AddOnElement(int i, ceres::CostFunction* cost);  // incl. controls
  void AddOnAttitude(int j, ceres::CostFunction* cost);
  void AddOnPosition(int j, ceres::CostFunction* cost);

  int equations() const { return equations_; }

  // The soft form (docs/method.md section 10): residuals added from now on
  // are multiplied by `weight` (a WeightedResidual); 1 adds them as they
  // are (the nominal form).
  void set_weight(double weight) { weight_ = weight; }
  // Every residual block added, in order.
  const std::vector<ceres::ResidualBlockId>& blocks() const { return blocks_; }
  // How Add puts a cost function on its blocks into the problem (set for a
  // problem in another block layout, src/periodic/node_blocks.h); unset: as it
  // is.
  void set_adder(ResidualAdder adder) { adder_ = std::move(adder); }

 private:
  Trajectory* trajectory_;
  std::vector<double> t_;
  Scales scales_;
  ceres::Problem* problem_;
  bool periodic_ = true;
  int equations_ = 0;
  double weight_ = 1.0;
  std::vector<ceres::ResidualBlockId> blocks_;
  ResidualAdder adder_;
};

class Constraint {
 public:
  virtual ~Constraint() = default;

  // The constraint's type name, for messages ("roll_angle").
  virtual std::string name() const = 0;

  // Adds the constraint's equations over the whole grid.
  virtual void AddTo(ConstraintBuilder* builder) const = 0;

  // The same condition as a trim's piloting condition on the attitude at
  // time t (one residual on q), or nullptr where the constraint is not a
  // piloting condition (velocities and paths enter the trim through the
  // reference motion instead).
  virtual ceres::CostFunction* CreatePilotingResidual(
      double /*t*/, const Scales& /*scales*/) const {
    return nullptr;
  }

  // Whether the constraint can be posed on a grid of `num_elements`
  // elements: "" if so, else why not (a constraint on one node needs that
  // node). Checked by the runners before any solve; AddTo may assume it.
  virtual std::string CheckGrid(int /*num_elements*/) const { return ""; }
};

}  // namespace ifd

#endif  // IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_H_
