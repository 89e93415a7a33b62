#include "ifd/periodic/boundary_conditions.h"

#include <algorithm>
#include <cmath>

#include "Eigen/Geometry"
#include "Eigen/SVD"
#include "Eigen/Sparse"
#include "Eigen/SparseLU"
#include "ceres/crs_matrix.h"
#include "ceres/manifold.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rotation.h"
#include "ifd/element/time_element.h"

namespace ifd {
namespace {

// The constraint blocks' rows on the attitude block `q_block`, evaluated
// with the attitude at q, as tangent-space gradients (rows x 3).
Eigen::MatrixXd AttitudeRows(
    const ceres::Problem& problem,
    const std::vector<ceres::ResidualBlockId>& constraints, double* q_block,
    const Eigen::Vector4d& q) {
  const ceres::QuaternionManifold manifold;
  Eigen::Matrix<double, 4, 3, Eigen::RowMajor> plus;
  manifold.PlusJacobian(q.data(), plus.data());
  Eigen::MatrixXd rows(0, 3);
  for (ceres::ResidualBlockId id : constraints) {
    std::vector<double*> blocks;
    problem.GetParameterBlocksForResidualBlock(id, &blocks);
    const auto it = std::find(blocks.begin(), blocks.end(), q_block);
    if (it == blocks.end()) continue;
    const ceres::CostFunction* cost =
        problem.GetCostFunctionForResidualBlock(id);
    const int m = cost->num_residuals();
    std::vector<const double*> values(blocks.begin(), blocks.end());
    const size_t at = static_cast<size_t>(it - blocks.begin());
    values[at] = q.data();
    std::vector<double> residual(m);
    Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> jq(m, 4);
    std::vector<double*> jacobians(blocks.size(), nullptr);
    jacobians[at] = jq.data();
    CHECK(cost->Evaluate(values.data(), residual.data(), jacobians.data()));
    rows.conservativeResize(rows.rows() + m, 3);
    rows.bottomRows(m) = jq * plus;
  }
  return rows;
}

}  // namespace

AttitudeDirections ConstrainedAttitude(
    const ceres::Problem& problem,
    const std::vector<ceres::ResidualBlockId>& constraints, double* q_block,
    const Eigen::Vector4d& q) {
  const Eigen::MatrixXd rows = AttitudeRows(problem, constraints, q_block, q);
  AttitudeDirections d;
  if (rows.rows() == 0) {
    d.constrained.resize(0, 3);
    d.free = Eigen::Matrix3d::Identity();
    return d;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  int k = 0;
  while (k < s.size() && k < 3 && s[k] > 1e-8 * s[0]) ++k;
  const Eigen::Matrix3d v = svd.matrixV();
  d.constrained = v.leftCols(k).transpose();
  d.free = v.rightCols(3 - k).transpose();
  return d;
}

namespace {

// U projected onto the free directions F and made orthonormal: the rows
// that keep at least half their length in F.
Eigen::MatrixXd ProjectOnto(const Eigen::MatrixXd& u,
                            const Eigen::MatrixXd& f) {
  if (u.rows() == 0 || f.rows() == 0) return Eigen::MatrixXd(0, 3);
  const Eigen::MatrixXd projected = u * f.transpose() * f;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(projected, Eigen::ComputeFullV);
  int m = 0;
  while (m < svd.singularValues().size() && svd.singularValues()[m] > 0.5) ++m;
  return svd.matrixV().leftCols(m).transpose();
}

// The orthonormal complement of the rows of u in R^3.
Eigen::MatrixXd Complement(const Eigen::MatrixXd& u) {
  if (u.rows() == 0) return Eigen::Matrix3d::Identity();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(u, Eigen::ComputeFullV);
  return svd.matrixV().rightCols(3 - u.rows()).transpose();
}

}  // namespace

BoundaryRows MakeBoundaryRows(BoundaryForm form, bool soft,
                              const AttitudeDirections& start,
                              const AttitudeDirections& end,
                              const Eigen::MatrixXd* u_start,
                              const Eigen::MatrixXd* u_end,
                              const Eigen::Matrix3d& rates_per_hb) {
  CHECK(form != BoundaryForm::kPeriodic);
  using Rows = BoundaryStateResidual::Rows;
  BoundaryRows b;
  const Eigen::Matrix<double, 9, 9> whole =
      Eigen::Matrix<double, 9, 9>::Identity();
  if (soft) {
    b.start = whole;
    b.end = whole;
    return b;
  }
  // The directions conditioned at the end: none (initial value), U, or
  // every free one; the same directions at the start, whose rates are left
  // free there.
  Eigen::MatrixXd u(0, 3), u0(0, 3);
  if (form == BoundaryForm::kSplit) {
    u = u_end != nullptr ? ProjectOnto(*u_end, end.free) : end.free;
    u0 = u_start != nullptr ? ProjectOnto(*u_start, start.free) : start.free;
    // (Should U project onto the two ends' free directions with different
    // ranks, the rows do not balance and PeriodicProblem::Create says so.)
  }
  const int m = static_cast<int>(u.rows());
  const int k = static_cast<int>(start.constrained.rows());
  // Start: lb whole, the free attitude directions, and the rates
  // orthogonal to U (each row of unit norm).
  const Eigen::MatrixXd rates = Complement(u0);
  const int rate_rows = static_cast<int>(rates.rows());
  b.start = Rows::Zero(3 + (3 - k) + rate_rows, 9);
  b.start.block<3, 3>(0, 3).setIdentity();
  b.start.block(3, 0, 3 - k, 3) = start.free;
  for (int r = 0; r < rate_rows; ++r) {
    const Eigen::RowVector3d row = rates.row(r) * rates_per_hb;
    b.start.block<1, 3>(6 - k + r, 6) = row / row.norm();
  }
  // End: the attitude along U.
  b.end = Rows::Zero(m, 9);
  if (m > 0) b.end.leftCols<3>() = u;
  return b;
}

std::vector<ceres::ResidualBlockId> AddBoundaryConditions(
    const AircraftModel& model, const TwoPointForm& form, bool soft,
    const Trajectory& ends,
    const std::vector<ceres::ResidualBlockId>& constraints,
    Trajectory* trajectory, ceres::Problem* problem, int* rows) {
  const int n = trajectory->num_elements();
  CHECK_EQ(ends.num_elements(), n);
  const NodeState& a = ends.nodes[0];
  const NodeState& b = ends.nodes[n];
  NodeState& first = trajectory->nodes[0];
  NodeState& last = trajectory->nodes[n];
  const AttitudeDirections start =
      ConstrainedAttitude(*problem, constraints, first.q.data(), a.q);
  const AttitudeDirections end =
      ConstrainedAttitude(*problem, constraints, last.q.data(), b.q);
  // hb -> the inertial angular velocity at trim A, alpha J_bar^-1 alpha^T,
  // on the scaled hb (the residual's columns 6..8).
  const Eigen::Matrix3d alpha = QuaternionToMatrix(a.q.data());
  const Eigen::Matrix3d rates_per_hb = alpha * model.body().inertia.inverse() *
                                       alpha.transpose() *
                                       model.scales().angular_momentum;
  // U in the body axes, to the inertial frame at trim A and at trim B.
  Eigen::MatrixXd u_start, u_end;
  if (form.unstable != nullptr) {
    u_start = *form.unstable * alpha.transpose();
    u_end = *form.unstable * QuaternionToMatrix(b.q.data()).transpose();
  }
  const bool given = form.unstable != nullptr;
  const BoundaryRows p =
      MakeBoundaryRows(form.form, soft, start, end, given ? &u_start : nullptr,
                       given ? &u_end : nullptr, rates_per_hb);
  std::vector<ceres::ResidualBlockId> ids;
  *rows = 0;
  const struct {
    const BoundaryStateResidual::Rows& rows;
    const NodeState& trim;
    NodeState& node;
  } sides[] = {{p.start, a, first}, {p.end, b, last}};
  for (const auto& side : sides) {
    if (side.rows.rows() == 0) continue;
    ids.push_back(problem->AddResidualBlock(
        BoundaryStateResidual::Create(side.trim.q, side.trim.pb, side.rows,
                                      model.scales()),
        nullptr, side.node.q.data(), side.node.pb.data()));
    *rows += static_cast<int>(side.rows.rows());
  }
  return ids;
}

EndDeviation EndStateDeviation(const RigidBody& body, const NodeState& node,
                               const NodeState& trim) {
  EndDeviation d;
  const Eigen::Quaterniond a(node.q[0], node.q[1], node.q[2], node.q[3]);
  const Eigen::Quaterniond b(trim.q[0], trim.q[1], trim.q[2], trim.q[3]);
  const Eigen::Quaterniond e = a.normalized() * b.normalized().conjugate();
  d.attitude_deg = 2.0 * std::atan2(e.vec().norm(), std::abs(e.w())) / kDegree;
  // Inertial components of the nodal kinematics of src/element/.
  auto velocity = [&](const NodeState& s) -> Eigen::Vector3d {
    return QuaternionToMatrix(s.q.data()) * NodeBodyVelocity(body, s);
  };
  auto rate = [&](const NodeState& s) -> Eigen::Vector3d {
    return QuaternionToMatrix(s.q.data()) * NodeBodyRates(body, s);
  };
  d.velocity_m_s = (velocity(node) - velocity(trim)).norm();
  d.rate_deg_s = (rate(node) - rate(trim)).norm() / kDegree;
  return d;
}

namespace {

// MeasureBoundaryGrowth's steps. The attitude parts (3 x rows) of the
// responses J^-1 e_r to a unit defect in each row r of element 1's (a)-(b),
// node by node; empty if J cannot be factored. Columns: the node attitudes
// first (3 each), then every other free block; rows: element 1's (a)-(b)
// first.
std::vector<Eigen::MatrixXd> AttitudeResponses(
    ceres::Problem* problem, const Trajectory& trajectory,
    ceres::ResidualBlockId first_element_momentum) {
  const int n = trajectory.num_elements();
  ceres::Problem::EvaluateOptions options;
  std::vector<double*> all;
  problem->GetParameterBlocks(&all);
  for (int j = 0; j <= n; ++j) {
    options.parameter_blocks.push_back(
        const_cast<double*>(trajectory.nodes[j].q.data()));
  }
  for (double* block : all) {
    if (problem->IsParameterBlockConstant(block) ||
        std::find(options.parameter_blocks.begin(),
                  options.parameter_blocks.end(),
                  block) != options.parameter_blocks.end()) {
      continue;
    }
    options.parameter_blocks.push_back(block);
  }
  std::vector<ceres::ResidualBlockId> rows;
  problem->GetResidualBlocks(&rows);
  options.residual_blocks.push_back(first_element_momentum);
  for (ceres::ResidualBlockId id : rows) {
    if (id != first_element_momentum) options.residual_blocks.push_back(id);
  }
  options.num_threads = 1;
  ceres::CRSMatrix crs;
  if (!problem->Evaluate(options, nullptr, nullptr, nullptr, &crs) ||
      crs.num_rows != crs.num_cols) {
    return {};
  }
  using Sparse = Eigen::SparseMatrix<double>;
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> map(
      crs.num_rows, crs.num_cols, static_cast<int>(crs.values.size()),
      crs.rows.data(), crs.cols.data(), crs.values.data());
  const Sparse jacobian = map;
  Eigen::SparseLU<Sparse> lu;
  lu.compute(jacobian);
  if (lu.info() != Eigen::Success) return {};
  const int defect_rows =
      problem->GetCostFunctionForResidualBlock(first_element_momentum)
          ->num_residuals();
  std::vector<Eigen::MatrixXd> response(n + 1,
                                        Eigen::MatrixXd::Zero(3, defect_rows));
  for (int r = 0; r < defect_rows; ++r) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(crs.num_rows);
    e[r] = 1.0;
    const Eigen::VectorXd dx = lu.solve(e);
    for (int j = 0; j <= n; ++j) {
      const Eigen::Vector3d d = dx.segment<3>(3 * j);
      if (d.allFinite()) response[j].col(r) = d;
    }
  }
  return response;
}

// The least-squares slope of ln y_j against t_j over j = 1..last (y > 0).
double LogSlope(const std::vector<double>& t, const std::vector<double>& y,
                int last) {
  double st = 0, sy = 0, stt = 0, sty = 0;
  int count = 0;
  for (int j = 1; j <= last; ++j) {
    if (!(y[j] > 1e-300)) continue;
    const double lj = std::log(y[j]);
    st += t[j], sy += lj, stt += t[j] * t[j], sty += t[j] * lj, ++count;
  }
  return count >= 2 ? (count * sty - st * sy) / (count * stt - st * st) : 0.0;
}

}  // namespace

BoundaryGrowth MeasureBoundaryGrowth(
    ceres::Problem* problem, const Trajectory& trajectory,
    ceres::ResidualBlockId first_element_momentum) {
  BoundaryGrowth growth;
  const int n = trajectory.num_elements();
  const std::vector<Eigen::MatrixXd> response =
      AttitudeResponses(problem, trajectory, first_element_momentum);
  if (response.empty()) return growth;
  // The singular values sigma_1 >= sigma_2 >= sigma_3 of each node's
  // response, and the last node within the growth guard.
  std::vector<std::vector<double>> sigma(3, std::vector<double>(n + 1));
  for (int j = 0; j <= n; ++j) {
    const Eigen::VectorXd s =
        Eigen::JacobiSVD<Eigen::MatrixXd>(response[j]).singularValues();
    for (int i = 0; i < 3; ++i) sigma[i][j] = s[i];
  }
  const double base = sigma[0][1];
  if (!(base > 0)) return growth;
  int last = 1;
  while (last < n && sigma[0][last + 1] > 0 &&
         sigma[0][last + 1] <= kGrowthGuard * base) {
    ++last;
  }
  if (last < 2) return growth;
  for (int i = 0; i < 3; ++i) {
    growth.rates[i] = LogSlope(trajectory.t, sigma[i], last);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> at_last(response[last],
                                                  Eigen::ComputeFullU);
  // In the body axes of node `last` (rows d^T alpha): the zero dynamics'
  // modes turn with the body (a roll carries them about).
  growth.directions = at_last.matrixU().transpose() *
                      QuaternionToMatrix(trajectory.nodes[last].q.data());
  // Unstable: the response along the direction has grown to more than
  // kUnstableGrowth times the largest at node 2, and stands above the
  // rounding of the largest (a slope alone would count a direction the
  // constraints bound, whose tiny response that rounding lifts).
  const Eigen::VectorXd& at_end = at_last.singularValues();
  growth.unstable = 0;
  while (growth.unstable < 3 &&
         at_end[growth.unstable] > kUnstableGrowth * base &&
         at_end[growth.unstable] > 1e-10 * at_end[0] &&
         growth.rates[growth.unstable] > 0) {
    ++growth.unstable;
  }
  growth.rate = growth.rates[0];
  growth.log10_factor =
      growth.rate * (trajectory.t[n] - trajectory.t[0]) / std::log(10.0);
  growth.ok = true;
  return growth;
}

}  // namespace ifd
