// Tests of the square-system Newton (src/solvers/newton_lu.h): a problem with a
// closed-form root (a Euclidean block and a quaternion on its manifold),
// quadratic convergence on it, a non-square problem rejected, and the
// periodic straight roll giving the same controls as the Ceres path.
#include "ifd/solvers/newton_lu.h"

#include <cmath>
#include <memory>
#include <string>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/autodiff_cost_function.h"
#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "gtest/gtest.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace newton_lu_test {
namespace {

// r = [x_0^2 - 4, x_0 x_1 - 6, R(q) e_1 - u]: root x = (2, 3) (from
// x_0 > 0) and R(q) e_1 = u (its x and y components: 2 of the attitude's 3
// degrees of freedom), (R(q) e_2) . w = 0 for w = R_root e_3 the third.
struct ClosedFormResidual {
  ClosedFormResidual(const Eigen::Vector3d& u, const Eigen::Vector3d& w)
      : u(u), w(w) {}
  template <typename T>
  bool operator()(const T* x, const T* q, T* r) const {
    r[0] = x[0] * x[0] - T(4);
    r[1] = x[0] * x[1] - T(6);
    // R(q) for q = [w, x, y, z], columns 1 and 2.
    const T& a = q[0];
    const T& b = q[1];
    const T& c = q[2];
    const T& d = q[3];
    const T n2 = a * a + b * b + c * c + d * d;
    const T e1[3] = {(a * a + b * b - c * c - d * d) / n2,
                     T(2) * (b * c + a * d) / n2, T(2) * (b * d - a * c) / n2};
    const T e2[3] = {T(2) * (b * c - a * d) / n2,
                     (a * a - b * b + c * c - d * d) / n2,
                     T(2) * (c * d + a * b) / n2};
    r[2] = e1[0] - T(u[0]);
    r[3] = e1[1] - T(u[1]);
    r[4] = e2[0] * T(w[0]) + e2[1] * T(w[1]) + e2[2] * T(w[2]);
    return true;
  }
  Eigen::Vector3d u, w;
};

TEST(SolveNewtonLuTest, FindsAClosedFormRootOnTheManifold) {
  // The root attitude, by Eigen: R = R3(0.4) R2(-0.3) R1(0.2).
  const Eigen::Matrix3d root =
      (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d u = root.col(0);
  // w orthogonal to R e_2 at the root and to nothing else nearby.
  const Eigen::Vector3d w = root.col(2);
  double x[2] = {1.0, 1.0};
  // Start 0.25 rad away (the Jacobian is regular where (R e_1)_z != 0).
  const Eigen::Quaterniond start =
      Eigen::Quaterniond(
          Eigen::AngleAxisd(0.25, Eigen::Vector3d(0.6, -0.48, 0.64))) *
      Eigen::Quaterniond(root);
  double q[4] = {start.w(), start.x(), start.y(), start.z()};
  for (const SparseLu library : {SparseLu::kKlu, SparseLu::kUmfpack}) {
    x[0] = 1.0, x[1] = 1.0;
    q[0] = start.w(), q[1] = start.x(), q[2] = start.y(), q[3] = start.z();
    ceres::Problem problem;
    problem.AddParameterBlock(x, 2);
    problem.AddParameterBlock(q, 4, new ceres::QuaternionManifold);
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<ClosedFormResidual, 5, 2, 4>(
            new ClosedFormResidual(u, w)),
        nullptr, x, q);
    ResidualMaxNormMonitor monitor(problem, 1e-13, false);
    monitor.EnableStepTest({{x, {1.0, 1.0}}, {q, {1.0, 1.0, 1.0}}}, 1e-12);
    NewtonLuOptions options;
    options.library = library;
    ceres::Solver::Summary summary;
    ASSERT_TRUE(SolveNewtonLu(options, &problem, &monitor, &summary));
    ASSERT_EQ(summary.termination_type, ceres::CONVERGENCE) << summary.message;
    EXPECT_NEAR(x[0], 2.0, 1e-13);
    EXPECT_NEAR(x[1], 3.0, 1e-13);
    const Eigen::Quaterniond solved(q[0], q[1], q[2], q[3]);
    EXPECT_LT(solved.angularDistance(Eigen::Quaterniond(root)), 1e-12);
    EXPECT_NEAR(solved.norm(), 1.0, 1e-14);  // updated through Plus
    // Quadratic convergence: each scaled step at most about the square of
    // the previous one (times a constant of order 1), once below 0.1.
    const auto& h = monitor.history();
    for (size_t k = 2; k < h.size(); ++k) {
      const double s0 = h[k - 1].scaled_step_max_norm;
      if (s0 < 0.1 && s0 > 1e-7) {
        EXPECT_LT(h[k].scaled_step_max_norm, 10.0 * s0 * s0) << k;
      }
    }
  }
}

struct Underdetermined {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] + x[1] - T(1);
    return true;
  }
};

TEST(SolveNewtonLuTest, RejectsANonSquareProblem) {
  double x[2] = {0.0, 0.0};
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Underdetermined, 1, 2>(
          new Underdetermined),
      nullptr, x);
  ResidualMaxNormMonitor monitor(problem, 1e-10, false);
  ceres::Solver::Summary summary;
  EXPECT_FALSE(SolveNewtonLu(NewtonLuOptions(), &problem, &monitor, &summary));
  EXPECT_NE(summary.message.find("not square"), std::string::npos);
}

// The periodic straight roll at n = 31: the same controls as the Ceres
// trust-region path, to 1e-10, with both sparse LUs.
TEST(SolveNewtonLuTest, StraightRollGivesTheControlsOfTheCeresPath) {
  const std::unique_ptr<AircraftModel> model =
      MakeLinearAircraftModel(test::A4DAircraftData());
  const std::unique_ptr<Maneuver> maneuver =
      FindManeuver("straight_roll")->make(*model, 6.0);
  InverseOptions options;
  options.print_iterations = false;
  InverseSolution ceres_solution;
  std::string error;
  ASSERT_TRUE(
      SolveInverse(*model, *maneuver, 31, options, &ceres_solution, &error))
      << error;
  ASSERT_TRUE(ceres_solution.converged);
  for (const SparseLu library : {SparseLu::kKlu, SparseLu::kUmfpack}) {
    options.solver = "newton_lu";
    options.sparse_lu = library;
    InverseSolution lu_solution;
    ASSERT_TRUE(
        SolveInverse(*model, *maneuver, 31, options, &lu_solution, &error))
        << error;
    ASSERT_TRUE(lu_solution.converged) << lu_solution.ceres_message;
    EXPECT_EQ(lu_solution.num_residuals, 25 * 31);
    double d = 0.0;
    for (int i = 0; i < 31; ++i) {
      d = std::max(d, (lu_solution.trajectory.controls(i) -
                       ceres_solution.trajectory.controls(i))
                          .cwiseAbs()
                          .maxCoeff());
    }
    EXPECT_LE(d, 1e-10);
  }
}

}  // namespace
}  // namespace newton_lu_test
}  // namespace ifd
