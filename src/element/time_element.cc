#include "ifd/element/time_element.h"

#include <cmath>
#include <set>

#include "Eigen/Dense"
#include "ceres/manifold.h"
#include "glog/logging.h"
#include "ifd/core/rotation.h"
#include "ifd/residuals/dynamics/angular_momentum_residual.h"
#include "ifd/residuals/dynamics/momentum_balance_residual.h"
#include "ifd/residuals/dynamics/position_kinematics_residual.h"
#include "ifd/residuals/dynamics/rotation_kinematics_residual.h"

namespace ifd {

ElementBlocks BlocksOfElement(Trajectory* trajectory, int i, bool periodic) {
  const int n = trajectory->num_elements();
  CHECK_GE(i, 0);
  CHECK_LT(i, n);
  const int next = (periodic && i + 1 == n) ? 0 : i + 1;
  std::vector<NodeState>& nodes = trajectory->nodes;
  ElementBlocks b;
  b.element = trajectory->elements[i].data();
  b.q_i = nodes[i].q.data();
  b.q_next = nodes[next].q.data();
  b.x_i = nodes[i].x.data();
  b.x_next = nodes[i + 1].x.data();
  b.pb_i = nodes[i].pb.data();
  b.pb_next = nodes[next].pb.data();
  return b;
}

void AddTrajectoryBlocks(Trajectory* trajectory, bool periodic,
                         ceres::Manifold* element_manifold,
                         ceres::Problem* problem) {
  const int n = trajectory->num_elements();
  CHECK_EQ(static_cast<int>(trajectory->nodes.size()), n + 1);
  for (int i = 0; i < n; ++i) {
    problem->AddParameterBlock(trajectory->elements[i].data(),
                               ElementLayout::kSize, element_manifold);
  }
  ceres::Manifold* quaternion_manifold = new ceres::QuaternionManifold;
  const int distinct = periodic ? n : n + 1;
  for (int j = 0; j < distinct; ++j) {
    problem->AddParameterBlock(trajectory->nodes[j].q.data(), 4,
                               quaternion_manifold);
    problem->AddParameterBlock(trajectory->nodes[j].pb.data(),
                               MomentumLayout::kSize);
  }
  for (int j = 0; j <= n; ++j) {
    problem->AddParameterBlock(trajectory->nodes[j].x.data(), 3);
  }
}

ElementEquationIds AddElementEquations(const AircraftModel& model, double dt,
                                       const ElementBlocks& b,
                                       ceres::Problem* problem, double* period,
                                       const ResidualAdder& add) {
  const Scales& scales = model.scales();
  auto add_block = [&](ceres::CostFunction* cost,
                       const std::vector<double*>& blocks) {
    return add ? add(cost, blocks)
               : problem->AddResidualBlock(cost, nullptr, blocks);
  };
  ElementEquationIds ids;
  if (period == nullptr) {
    ids.momentum = add_block(model.CreateMomentumBalance(dt),
                             {b.element, b.q_i, b.pb_i, b.pb_next});
    ids.position = add_block(PositionKinematicsResidual::Create(dt, scales),
                             {b.element, b.x_i, b.x_next});
    ids.rotation = add_block(RotationKinematicsResidual::Create(dt, scales),
                             {b.element, b.q_i, b.q_next});
  } else {
    CHECK_GT(*period, 0.0);
    const double fraction = dt / *period;
    ids.momentum = add_block(model.CreateMomentumBalanceWithPeriod(fraction),
                             {b.element, b.q_i, b.pb_i, b.pb_next, period});
    ids.position = add_block(
        PositionKinematicsPeriodResidual::Create(fraction, dt, scales),
        {b.element, b.x_i, b.x_next, period});
    ids.rotation =
        add_block(RotationKinematicsPeriodResidual::Create(fraction, scales),
                  {b.element, b.q_i, b.q_next, period});
  }
  ids.angular =
      add_block(AngularMomentumResidual::Create(model.body().inertia, scales),
                {b.element, b.q_i, b.q_next});
  return ids;
}

std::vector<ElementEquationIds> AddAllElementEquations(
    const AircraftModel& model, Trajectory* trajectory, bool periodic,
    ceres::Problem* problem, double* period, const ResidualAdder& add) {
  std::vector<ElementEquationIds> ids;
  ids.reserve(trajectory->num_elements());
  for (int i = 0; i < trajectory->num_elements(); ++i) {
    ids.push_back(AddElementEquations(model, trajectory->dt(i),
                                      BlocksOfElement(trajectory, i, periodic),
                                      problem, period, add));
  }
  return ids;
}

std::shared_ptr<ceres::ParameterBlockOrdering> MakeSchurOrdering(
    const Trajectory& trajectory, const ceres::Problem& problem) {
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  std::set<const double*> elements;
  for (const ElementVector& e : trajectory.elements) {
    elements.insert(e.data());
    ordering->AddElementToGroup(const_cast<double*>(e.data()), 0);
  }
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  for (double* block : blocks) {
    if (elements.count(block) == 0) ordering->AddElementToGroup(block, 1);
  }
  return ordering;
}

Eigen::Vector3d NodeBodyVelocity(const RigidBody& body, const NodeState& node) {
  const Eigen::Matrix3d alpha = QuaternionToMatrix(node.q.data());
  return alpha.transpose() * node.pb.segment<3>(MomentumLayout::kLinear) /
         body.mass;
}

Eigen::Vector3d NodeBodyRates(const RigidBody& body, const NodeState& node) {
  const Eigen::Matrix3d alpha = QuaternionToMatrix(node.q.data());
  return body.inertia.ldlt().solve(
      alpha.transpose() * node.pb.segment<3>(MomentumLayout::kAngular));
}

NodeState MakeNodeState(const RigidBody& body, const Eigen::Vector4d& q_ib,
                        const Eigen::Vector3d& x, const Eigen::Vector3d& v_b,
                        const Eigen::Vector3d& omega_b) {
  NodeState node;
  node.q = q_ib.normalized();
  node.x = x;
  const Eigen::Matrix3d alpha = QuaternionToMatrix(node.q.data());
  node.pb.segment<3>(MomentumLayout::kLinear) = body.mass * (alpha * v_b);
  node.pb.segment<3>(MomentumLayout::kAngular) =
      alpha * (body.inertia * omega_b);
  return node;
}

ElementKinematics ElementBodyKinematics(const Trajectory& trajectory, int i) {
  const ElementVector& e = trajectory.elements[i];
  const Eigen::Vector3d omega = e.segment<3>(ElementLayout::kOmega);
  const Eigen::Matrix3d alpha_mid = MidElementAttitude(
      omega.data(), trajectory.dt(i), trajectory.nodes[i].q.data());
  ElementKinematics k;
  k.v_b = alpha_mid.transpose() * e.segment<3>(ElementLayout::kVelocity);
  k.omega_b = alpha_mid.transpose() * omega;
  k.alpha_aoa = std::atan2(k.v_b[2], k.v_b[0]);
  k.beta = std::asin(k.v_b[1] / k.v_b.norm());
  return k;
}

void FillRotationFromAttitudes(const Eigen::Vector4d& q_i,
                               const Eigen::Vector4d& q_next, double dt,
                               const Eigen::Matrix3d& inertia,
                               ElementVector* element) {
  Eigen::Vector4d dq;
  const Eigen::Vector4d q_i_conj(q_i[0], -q_i[1], -q_i[2], -q_i[3]);
  ComposeQuaternions(q_next.data(), q_i_conj.data(), dq.data());
  const Eigen::Vector3d omega = LogQuaternion(dq) / dt;
  const Eigen::Matrix3d a_i = QuaternionToMatrix(q_i.data());
  const Eigen::Matrix3d a_n = QuaternionToMatrix(q_next.data());
  const Eigen::Matrix3d mean_t = 0.5 * (a_i.transpose() + a_n.transpose());
  element->segment<3>(ElementLayout::kOmega) = omega;
  element->segment<3>(ElementLayout::kH) =
      mean_t.partialPivLu().solve(inertia * (a_i.transpose() * omega));
}

void MakeQuaternionsContinuous(Trajectory* trajectory) {
  for (size_t j = 0; j < trajectory->nodes.size(); ++j) {
    Eigen::Vector4d& q = trajectory->nodes[j].q;
    q.normalize();
    if (j > 0 && q.dot(trajectory->nodes[j - 1].q) < 0.0) q = -q;
  }
}

}  // namespace ifd
