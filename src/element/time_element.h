// The time element (docs/method.md sections 2-3): the one place where the
// unknowns of an element and its two nodes are laid out as Ceres parameter
// blocks, where the element equations (a)-(e) are added to a problem, where
// the Schur ordering is made, and where nodal and element kinematics are
// computed from the unknowns. The periodic inverse problem, both direct
// solvers and the reports all use these functions.
//
//   (a) l_i - lb_i - dt/2 f_i = 0,      h_i - hb_i - dt/2 m_i = 0
//   (b) lb_{i+1} - l_i - dt/2 f_i = 0,  hb_{i+1} - h_i - dt/2 m_i = 0
//   (c) x_{i+1} - x_i - dt v_i = 0
//   (d) alpha_{i+1} = R(omega_i dt) alpha_i            (SO(3) defect)
//   (e) J_bar alpha_i^T omega_i - 1/2 (alpha_i^T + alpha_{i+1}^T) h_i = 0
#ifndef IFD_ELEMENT_TIME_ELEMENT_H_
#define IFD_ELEMENT_TIME_ELEMENT_H_

#include <functional>
#include <memory>
#include <vector>

#include "Eigen/Core"
#include "ceres/ordered_groups.h"
#include "ceres/problem.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/trajectory.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// The parameter blocks of element i and its nodes i, i+1 (layouts of
// src/core/notation.h): the element block [v, omega, h, delta] (13), the node
// quaternions (4, on the SO(3) manifold), positions (3) and boundary momenta
// [lb, hb] (6).
struct ElementBlocks {
  double* element = nullptr;
  double* q_i = nullptr;
  double* q_next = nullptr;
  double* x_i = nullptr;
  double* x_next = nullptr;
  double* pb_i = nullptr;
  double* pb_next = nullptr;
};

// The blocks of element i of `trajectory`. Periodic: node n is node 0 for
// attitude and boundary momenta (the same memory), so the cycle closes
// (docs/method.md section 4); positions stay n+1 distinct blocks.
ElementBlocks BlocksOfElement(Trajectory* trajectory, int i, bool periodic);

// Adds the trajectory's parameter blocks to `problem`, in this order: the
// elements (all with `element_manifold`, which may be nullptr; the problem
// takes ownership), then attitudes (on one QuaternionManifold) and boundary
// momenta node by node, then positions. Periodic: n distinct attitude and
// momentum blocks, n+1 positions.
void AddTrajectoryBlocks(Trajectory* trajectory, bool periodic,
                         ceres::Manifold* element_manifold,
                         ceres::Problem* problem);

// Puts a cost function written on the trajectory's own blocks into a
// problem: ceres::Problem::AddResidualBlock (the default, when empty), or
// a translation to another block layout (AddOnNodeBlocks of
// src/periodic/node_blocks.h).
using ResidualAdder = std::function<ceres::ResidualBlockId(
    ceres::CostFunction*, const std::vector<double*>&)>;

// The residual blocks of one element's equations, as added.
struct ElementEquationIds {
  ceres::ResidualBlockId momentum = nullptr;  // (a)+(b), 12 rows
  ceres::ResidualBlockId position = nullptr;  // (c), 3
  ceres::ResidualBlockId rotation = nullptr;  // (d), 3
  ceres::ResidualBlockId angular = nullptr;   // (e), 3
};

// Adds equations (a)-(e) of one element of length dt (4 residual blocks:
// (a)+(b) with the model's force law, (c), (d), (e), in this order).
// With `period` (a parameter block of size 1 holding the period T, whose
// value now is the T of this dt) the element length is an unknown,
// dt = (dt / T) T: (a)-(d) also depend on the period block
// (docs/method.md section 4.3).
// `add`: how the blocks go into the problem (empty: as they are).
ElementEquationIds AddElementEquations(const AircraftModel& model, double dt,
                                       const ElementBlocks& blocks,
                                       ceres::Problem* problem,
                                       double* period = nullptr,
                                       const ResidualAdder& add = {});

// Adds (a)-(e) of every element of the trajectory; their ids by element.
// `period` and `add` as above (the trajectory's grid spans the period's
// value).
std::vector<ElementEquationIds> AddAllElementEquations(
    const AircraftModel& model, Trajectory* trajectory, bool periodic,
    ceres::Problem* problem, double* period = nullptr,
    const ResidualAdder& add = {});

// Schur ordering: group 0 all element blocks (an independent set: no
// residual joins two elements), group 1 every other parameter block of
// `problem` (nodes, and any global block such as an unknown period).
std::shared_ptr<ceres::ParameterBlockOrdering> MakeSchurOrdering(
    const Trajectory& trajectory, const ceres::Problem& problem);

// Nodal kinematics: body velocity v_bar = alpha^T lb / m [m/s] and body
// rates omega_bar = J_bar^{-1} alpha^T hb [rad/s].
Eigen::Vector3d NodeBodyVelocity(const RigidBody& body, const NodeState& node);
Eigen::Vector3d NodeBodyRates(const RigidBody& body, const NodeState& node);
// The inverse: a node state from physical quantities, lb = m alpha v_b,
// hb = alpha J_bar omega_b (q normalized).
NodeState MakeNodeState(const RigidBody& body, const Eigen::Vector4d& q_ib,
                        const Eigen::Vector3d& x, const Eigen::Vector3d& v_b,
                        const Eigen::Vector3d& omega_b);

// Element kinematics as reported (elements.csv): body velocity
// v_bar = alpha_mid^T v_i and rates alpha_i^T omega_i, aerodynamic angles.
struct ElementKinematics {
  Eigen::Vector3d v_b, omega_b;
  double alpha_aoa = 0, beta = 0;  // [rad]
};
ElementKinematics ElementBodyKinematics(const Trajectory& trajectory, int i);

// omega_i from the attitudes by the log map (so that (d) holds exactly) and
// h_i from (e): 1/2 (alpha_i^T + alpha_{i+1}^T) h = J_bar alpha_i^T omega.
void FillRotationFromAttitudes(const Eigen::Vector4d& q_i,
                               const Eigen::Vector4d& q_next, double dt,
                               const Eigen::Matrix3d& inertia,
                               ElementVector* element);

// Makes the stored quaternions continuous along the grid (q_j . q_{j-1} >= 0)
// and normalizes them; rotations are unchanged.
void MakeQuaternionsContinuous(Trajectory* trajectory);

}  // namespace ifd

#endif  // IFD_ELEMENT_TIME_ELEMENT_H_
