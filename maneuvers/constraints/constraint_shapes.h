// The shapes of the constraint types (docs/method.md section 5): a
// residual applied over the grid on the attitude of every distinct node, on
// every element block, on the position of every node but the held first
// one, on the attitude and momenta of every distinct node, or once on one
// node's attitude (the phase condition). The rows of the table of
// maneuvers/constraints/constraint_kinds.h make their constraints in these
// shapes; a user's own constraint may too.
#ifndef IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_SHAPES_H_
#define IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_SHAPES_H_

#include <functional>
#include <string>
#include <utility>

#include "ifd/maneuvers/constraints/constraint.h"

namespace ifd {

// Makes one residual for time t (a node) or [t0, t1] (an element).
using NodeResidualFactory =
    std::function<ceres::CostFunction*(double t, const Scales& scales)>;
using ElementResidualFactory = std::function<ceres::CostFunction*(
    double t0, double t1, const Scales& scales)>;
// For a position: t of the node and dt of the element that ends there.
using PositionResidualFactory = std::function<ceres::CostFunction*(
    double t, double dt, const Scales& scales)>;

// On q_j of the distinct nodes j = 0..n-1 (a two-point problem's
// j = 0..n); also the trim's piloting
// condition at any t when `piloting`.
class NodeAttitudeConstraint final : public Constraint {
 public:
  NodeAttitudeConstraint(std::string name, NodeResidualFactory make,
                         bool piloting)
      : name_(std::move(name)), make_(std::move(make)), piloting_(piloting) {}
  std::string name() const override { return name_; }
  void AddTo(ConstraintBuilder* builder) const override;
  ceres::CostFunction* CreatePilotingResidual(
      double t, const Scales& scales) const override;

 private:
  std::string name_;
  NodeResidualFactory make_;
  bool piloting_;
};

// On every element block (velocities, rates, momenta and controls).
class ElementBlockConstraint final : public Constraint {
 public:
  ElementBlockConstraint(std::string name, ElementResidualFactory make)
      : name_(std::move(name)), make_(std::move(make)) {}
  std::string name() const override { return name_; }
  void AddTo(ConstraintBuilder* builder) const override;

 private:
  std::string name_;
  ElementResidualFactory make_;
};

// On x_j of the nodes j = 1..n (node 0 is held at the gauge).
class NodePositionConstraint final : public Constraint {
 public:
  NodePositionConstraint(std::string name, PositionResidualFactory make)
      : name_(std::move(name)), make_(std::move(make)) {}
  std::string name() const override { return name_; }
  void AddTo(ConstraintBuilder* builder) const override;

 private:
  std::string name_;
  PositionResidualFactory make_;
};

// One equation in all, on the attitude of one node: its 3-2-1 heading
// equals psi (HeadingAngleResidual). The phase condition of a problem whose
// period is an unknown: a steady or autonomous periodic motion (a 360 deg
// level turn) is a solution at any shift of the time origin, and fixing the
// heading of one node picks one. Not a piloting condition.
class PhaseConstraint final : public Constraint {
 public:
  // `node`: 0..n-1 (node 1 of the docs is 0); `origin` names where it was
  // stated, for CheckGrid's message ("file.yaml:12: constraints[3].node").
  PhaseConstraint(int node, double psi, std::string origin = "")
      : node_(node), psi_(psi), origin_(std::move(origin)) {}
  std::string name() const override { return "phase"; }
  void AddTo(ConstraintBuilder* builder) const override;
  std::string CheckGrid(int num_elements) const override;
  int node() const { return node_; }
  double psi() const { return psi_; }

 private:
  int node_;
  double psi_;
  std::string origin_;
};

// On the attitude and boundary momenta of every distinct node j = 0..n-1
// (a two-point problem's j = 0..n; a condition on the node's own velocity, such
// as its sideslip); the trims' piloting condition at t from `piloting` (on q
// alone, at the trim's given velocity), if set.
class NodeStateConstraint final : public Constraint {
 public:
  NodeStateConstraint(std::string name, NodeResidualFactory make,
                      NodeResidualFactory piloting)
      : name_(std::move(name)),
        make_(std::move(make)),
        piloting_(std::move(piloting)) {}
  std::string name() const override { return name_; }
  void AddTo(ConstraintBuilder* builder) const override;
  ceres::CostFunction* CreatePilotingResidual(
      double t, const Scales& scales) const override;

 private:
  std::string name_;
  NodeResidualFactory make_;
  NodeResidualFactory piloting_;
};

}  // namespace ifd

#endif  // IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_SHAPES_H_
