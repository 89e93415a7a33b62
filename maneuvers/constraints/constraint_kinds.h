// The library of constraint types (docs/method.md section 5). Each type is
// one residual header of residuals/ applied over the grid in one of three
// shapes: on the attitude of every distinct node, on every element block, or
// on the position of every node but the held first one. The explicit table
// ConstraintKinds() names them (no self-registration); maneuvers and
// maneuver files make them by name.
#ifndef IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_KINDS_H_
#define IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_KINDS_H_

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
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

// On q_j of the distinct nodes j = 0..n-1; also the trim's piloting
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
// (a condition on the node's own velocity, such as its sideslip); the trims'
// piloting condition at t from `piloting` (on q alone, at the trim's given
// velocity), if set.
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

// The time laws a constraint type is made from (those it needs).
struct ConstraintLaws {
  std::function<double(double)> scalar;           // e.g. phi(t) [rad]
  std::function<Eigen::Vector3d(double)> vector;  // e.g. x(t), v(t), e_0(t)
  // fixed_control: the control (0..kNumControls-1); phase: the node
  // (0..n-1, default 0).
  int index = -1;
  std::string origin;  // where it was stated, for messages (may be empty)
};

struct ConstraintKind {
  std::string name;
  std::string summary;  // the equation and its count
  std::unique_ptr<Constraint> (*make)(const ConstraintLaws& laws);
};

// roll_angle (scalar phi(t)), wing_axis (vector e_0(t)), element_velocity
// (vector v(t), at mid-element), path (vector x(t)), heading (scalar psi(t)),
// symmetric_flight (vector v(t) at the node), altitude (scalar h(t)),
// fixed_control (index, scalar value: a constant), airspeed (scalar V(t)
// [m/s], at mid-element), flight_path_angle (scalar gamma(t) [rad], at
// mid-element), phase (index: the node, default 0; scalar psi: a constant
// [rad], default 0).
const std::vector<ConstraintKind>& ConstraintKinds();
const ConstraintKind* FindConstraintKind(const std::string& name);

}  // namespace ifd

#endif  // IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_KINDS_H_
