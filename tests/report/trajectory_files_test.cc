// Tests of the trajectory files (src/report/trajectory_files.h,
// docs/method.md section 9): nodes.csv and elements.csv, and the readers of
// a direct run's inputs, ReadControls and ReadInitialNode. Columns are
// recomputed here from a hand-built trajectory whose attitudes, body
// velocities and rates are known by construction (Eigen rotations, not
// rotation.h), and files are read back with a parser of
// tests/testing/files.h.
#include "ifd/report/trajectory_files.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/core/trajectory.h"
#include "tests/testing/files.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace trajectory_files_test {
namespace {

using test::kControlsHeader;
using test::Lines;
using test::ParseCsvText;
using test::ParsedCsv;
using test::TempDir;
using test::WriteText;
using ::testing::HasSubstr;

// ------------------------------------------------ a hand-built trajectory

// Rotation of 3-2-1 Euler angles by Eigen: Rz(psi) Ry(theta) Rx(phi).
Eigen::Vector4d EulerQuaternion(double phi, double theta, double psi) {
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX());
  return test::ToWxyz(q);
}

// Three nodes and two elements with known attitudes (Euler angles), body
// velocities and rates; the momenta are built from them here.
struct KnownTrajectory {
  RigidBody body;
  Trajectory trajectory;
  std::vector<Eigen::Vector3d> euler;     // per node (phi, theta, psi)
  std::vector<Eigen::Vector3d> v_b;       // per node (u, v, w)
  std::vector<Eigen::Vector3d> omega_b;   // per node (p, q, r)
  std::vector<Eigen::Vector3d> v_b_elem;  // per element, at alpha_mid
  std::vector<Eigen::Vector3d> omega_b_elem;
};

KnownTrajectory MakeKnownTrajectory() {
  KnownTrajectory k;
  k.body.mass = 3.0;
  k.body.inertia << 2.0, 0.0, -0.3, 0.0, 4.0, 0.0, -0.3, 0.0, 5.0;
  k.euler = {Eigen::Vector3d(0.3, -0.2, 2.5), Eigen::Vector3d(-1.1, 0.4, -0.7),
             Eigen::Vector3d(2.9, 1.2, -3.0)};
  k.v_b = {Eigen::Vector3d(150.0, 5.0, 12.0),
           Eigen::Vector3d(140.0, -8.0, 20.0),
           Eigen::Vector3d(-30.0, 2.0, -4.0)};
  k.omega_b = {Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1.5, 0.0, -0.4),
               Eigen::Vector3d(0.0, 0.0, 0.0)};
  k.v_b_elem = {Eigen::Vector3d(145.0, 3.0, 15.0),
                Eigen::Vector3d(120.0, -6.0, -9.0)};
  k.omega_b_elem = {Eigen::Vector3d(0.2, 0.5, -0.1),
                    Eigen::Vector3d(-0.7, 0.3, 0.9)};
  Trajectory& tr = k.trajectory;
  tr.t = {0.5, 0.8, 1.3};
  const Eigen::Vector3d x[3] = {Eigen::Vector3d(1.0, 2.0, -3.0),
                                Eigen::Vector3d(45.0, 3.5, -4.0),
                                Eigen::Vector3d(120.25, -1.0, 0.125)};
  for (int j = 0; j < 3; ++j) {
    NodeState node;
    node.q = EulerQuaternion(k.euler[j][0], k.euler[j][1], k.euler[j][2]);
    node.x = x[j];
    const Eigen::Matrix3d alpha = test::EigenMatrix(node.q);
    node.pb.segment<3>(MomentumLayout::kLinear) =
        k.body.mass * alpha * k.v_b[j];
    node.pb.segment<3>(MomentumLayout::kAngular) =
        alpha * k.body.inertia * k.omega_b[j];
    tr.nodes.push_back(node);
  }
  const Eigen::Vector4d delta[2] = {Eigen::Vector4d(0.01, -0.02, 0.003, 0.25),
                                    Eigen::Vector4d(-0.5, 0.125, -1e-7, 1.0)};
  for (int i = 0; i < 2; ++i) {
    // omega_i = alpha_i omega_bar; alpha_mid = R(omega_i dt / 2) alpha_i
    // (the rotation about omega_i leaves omega_bar unchanged).
    const Eigen::Matrix3d alpha_i = test::EigenMatrix(tr.nodes[i].q);
    const Eigen::Vector3d omega = alpha_i * k.omega_b_elem[i];
    const Eigen::Matrix3d alpha_mid =
        test::EigenMatrix(test::RotationVectorWxyz(0.5 * tr.dt(i) * omega)) *
        alpha_i;
    const Eigen::Vector3d v = alpha_mid * k.v_b_elem[i];
    tr.elements.push_back(
        test::MakeElement(v, omega, Eigen::Vector3d(7.0, 8.0, 9.0), delta[i]));
  }
  return k;
}

// ------------------------------------------------------------ nodes.csv

TEST(NodesCsvTest, HeaderIsTheDesignCard) {
  const KnownTrajectory k = MakeKnownTrajectory();
  const std::vector<std::string> lines = Lines(NodesCsv(k.body, k.trajectory));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "node,t,x,y,z,qw,qx,qy,qz,phi,theta,psi,u,v,w,p,q,r");
  EXPECT_EQ(std::string(kNodesHeader), lines[0]);
}

TEST(NodesCsvTest, ColumnsAreTheKnownState) {
  const KnownTrajectory k = MakeKnownTrajectory();
  const ParsedCsv csv = ParseCsvText(NodesCsv(k.body, k.trajectory));
  ASSERT_EQ(csv.rows.size(), 3u);
  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE("node " + std::to_string(j + 1));
    std::map<std::string, double> row = csv.rows[j];
    const NodeState& node = k.trajectory.nodes[j];
    EXPECT_EQ(row["node"], j + 1);  // 1-based in the file
    EXPECT_EQ(row["t"], k.trajectory.t[j]);
    EXPECT_EQ(row["x"], node.x[0]);
    EXPECT_EQ(row["y"], node.x[1]);
    EXPECT_EQ(row["z"], node.x[2]);
    // w first in the file.
    EXPECT_EQ(row["qw"], node.q[0]);
    EXPECT_EQ(row["qx"], node.q[1]);
    EXPECT_EQ(row["qy"], node.q[2]);
    EXPECT_EQ(row["qz"], node.q[3]);
    EXPECT_NEAR(row["phi"], k.euler[j][0], 1e-13);
    EXPECT_NEAR(row["theta"], k.euler[j][1], 1e-13);
    EXPECT_NEAR(row["psi"], k.euler[j][2], 1e-13);
    const char* vel[3] = {"u", "v", "w"};
    const char* rate[3] = {"p", "q", "r"};
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(row[vel[c]], k.v_b[j][c], 1e-13 * k.v_b[j].norm()) << vel[c];
      EXPECT_NEAR(row[rate[c]], k.omega_b[j][c], 1e-14) << rate[c];
    }
  }
}

// --------------------------------------------------------- elements.csv

TEST(ElementsCsvTest, HeaderIsTheDesignCard) {
  const KnownTrajectory k = MakeKnownTrajectory();
  const std::vector<std::string> lines = Lines(ElementsCsv(k.trajectory));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "element,t0,t1,aileron,elevator,rudder,throttle,u,v,w,p,q,r,alpha,"
            "beta");
  EXPECT_EQ(std::string(kElementsHeader), lines[0]);
}

TEST(ElementsCsvTest, ColumnsAreTheKnownState) {
  const KnownTrajectory k = MakeKnownTrajectory();
  const ParsedCsv csv = ParseCsvText(ElementsCsv(k.trajectory));
  ASSERT_EQ(csv.rows.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("element " + std::to_string(i + 1));
    std::map<std::string, double> row = csv.rows[i];
    const Eigen::Vector4d d = k.trajectory.controls(i);
    EXPECT_EQ(row["element"], i + 1);
    EXPECT_EQ(row["t0"], k.trajectory.t[i]);
    EXPECT_EQ(row["t1"], k.trajectory.t[i + 1]);
    EXPECT_EQ(row["aileron"], d[0]);
    EXPECT_EQ(row["elevator"], d[1]);
    EXPECT_EQ(row["rudder"], d[2]);
    EXPECT_EQ(row["throttle"], d[3]);
    const Eigen::Vector3d& vb = k.v_b_elem[i];
    const Eigen::Vector3d& wb = k.omega_b_elem[i];
    EXPECT_NEAR(row["u"], vb[0], 1e-12);
    EXPECT_NEAR(row["v"], vb[1], 1e-12);
    EXPECT_NEAR(row["w"], vb[2], 1e-12);
    EXPECT_NEAR(row["p"], wb[0], 1e-14);
    EXPECT_NEAR(row["q"], wb[1], 1e-14);
    EXPECT_NEAR(row["r"], wb[2], 1e-14);
    EXPECT_NEAR(row["alpha"], std::atan2(vb[2], vb[0]), 1e-14);
    EXPECT_NEAR(row["beta"], std::asin(vb[1] / vb.norm()), 1e-14);
  }
}

// ------------------------------------------------------------ ReadControls

TEST(ReadControlsTest, RoundTripOfElementsCsv) {
  const TempDir dir;
  const KnownTrajectory k = MakeKnownTrajectory();
  const std::string path = dir / "controls.csv";
  WriteText(path, ElementsCsv(k.trajectory));
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  std::string error;
  ASSERT_TRUE(ReadControls(path, &t, &controls, &error)) << error;
  // %.17g round-trips doubles exactly.
  EXPECT_EQ(t, k.trajectory.t);
  ASSERT_EQ(controls.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(controls[i], k.trajectory.controls(i)) << "element " << i + 1;
  }
}

TEST(ReadControlsTest, AcceptsOnlyTheControlColumns) {
  const TempDir dir;
  const std::string path = dir / "controls.csv";
  WriteText(path,
            "throttle, t1 ,aileron,t0,rudder,elevator\n"
            "0.5,1,0.1,0,0.3,0.2\n"
            "0.6,3,0.4,1,0.7,0.5\n");
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  std::string error;
  ASSERT_TRUE(ReadControls(path, &t, &controls, &error)) << error;
  EXPECT_EQ(t, std::vector<double>({0.0, 1.0, 3.0}));
  ASSERT_EQ(controls.size(), 2u);
  EXPECT_EQ(controls[0], Eigen::Vector4d(0.1, 0.2, 0.3, 0.5));
  EXPECT_EQ(controls[1], Eigen::Vector4d(0.4, 0.5, 0.7, 0.6));
}

// Reads `text` as a control file; expects failure and returns the message.
std::string ControlsError(const TempDir& dir, const std::string& text) {
  const std::string path = dir / "bad_controls.csv";
  WriteText(path, text);
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  std::string error;
  EXPECT_FALSE(ReadControls(path, &t, &controls, &error));
  EXPECT_THAT(error, HasSubstr(path)) << "the message names the file";
  return error;
}

TEST(ReadControlsTest, MissingColumn) {
  const TempDir dir;
  EXPECT_THAT(ControlsError(dir,
                            "element,t0,t1,aileron,elevator,rudder\n"
                            "1,0,1,0,0,0\n"),
              HasSubstr("missing column 'throttle'"));
  EXPECT_THAT(ControlsError(dir,
                            "element,t0,aileron,elevator,rudder,throttle\n"
                            "1,0,0,0,0,0.3\n"),
              HasSubstr("missing column 't1'"));
}

TEST(ReadControlsTest, NonIncreasingTimes) {
  const TempDir dir;
  const std::string header = kControlsHeader;
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,0,0.3\n"
                                          "2,1,1,0,0,0,0.3\n"),
              HasSubstr("data row 2: t1 = 1.000000 is not after t0 = "
                        "1.000000 (times must increase)"));
  EXPECT_THAT(ControlsError(dir, header + "1,2,1,0,0,0,0.3\n"),
              HasSubstr("data row 1: t1 = 1.000000 is not after t0"));
}

TEST(ReadControlsTest, NonContiguousRows) {
  const TempDir dir;
  const std::string header = kControlsHeader;
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,0,0.3\n"
                                          "2,1.5,2,0,0,0,0.3\n"),
              HasSubstr("data row 2: t0 = 1.500000 does not continue the "
                        "previous row's t1 = 1.000000 (elements must be "
                        "contiguous)"));
  // Going back in time is not contiguous either.
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,0,0.3\n"
                                          "2,0,0.5,0,0,0,0.3\n"),
              HasSubstr("contiguous"));
}

TEST(ReadControlsTest, NonFiniteOrNonNumericValue) {
  const TempDir dir;
  const std::string header = kControlsHeader;
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,nan,0,0,0.3\n"),
              HasSubstr(":2: column aileron: 'nan' is not a finite number"));
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,0,0.3\n"
                                          "2,1,2,0,inf,0,0.3\n"),
              HasSubstr(":3: column elevator: 'inf' is not a finite number"));
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,abc,0.3\n"),
              HasSubstr("column rudder: 'abc' is not a finite number"));
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,0.1x,0.3\n"),
              HasSubstr("'0.1x' is not a finite number"));
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,0,\n"),
              HasSubstr("column throttle: '' is not a finite number"));
}

TEST(ReadControlsTest, RaggedRow) {
  const TempDir dir;
  const std::string header = kControlsHeader;
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,0,0.3\n"
                                          "2,1,2,0,0,0\n"),
              HasSubstr(":3: 6 fields, the header has 7"));
  EXPECT_THAT(ControlsError(dir, header + "1,0,1,0,0,0,0.3,9\n"),
              HasSubstr(":2: 8 fields, the header has 7"));
}

TEST(ReadControlsTest, EmptyFile) {
  const TempDir dir;
  EXPECT_THAT(ControlsError(dir, ""), HasSubstr("the file is empty"));
  EXPECT_THAT(ControlsError(dir, "\n  \n"), HasSubstr("the file is empty"));
  EXPECT_THAT(ControlsError(dir, kControlsHeader),
              HasSubstr("the file has a header but no data rows"));
}

TEST(ReadControlsTest, MissingFile) {
  const TempDir dir;
  const std::string path = dir / "does_not_exist.csv";
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  std::string error;
  EXPECT_FALSE(ReadControls(path, &t, &controls, &error));
  EXPECT_THAT(error, HasSubstr(path));
  EXPECT_THAT(error, HasSubstr("cannot open the file"));
}

// ------------------------------------------------------- ReadInitialNode

TEST(ReadInitialNodeTest, RoundTripOfNodesCsv) {
  const TempDir dir;
  const KnownTrajectory k = MakeKnownTrajectory();
  const std::string path = dir / "nodes.csv";
  WriteText(path, NodesCsv(k.body, k.trajectory));
  NodeState node;
  double t0 = -1;
  std::string error;
  ASSERT_TRUE(ReadInitialNode(path, k.body, &node, &t0, &error)) << error;
  const NodeState& expected = k.trajectory.nodes[0];
  EXPECT_EQ(t0, k.trajectory.t[0]);
  EXPECT_LT((node.q - expected.q).norm(), 1e-12);
  EXPECT_EQ(node.x, expected.x);
  const Eigen::Vector3d lb = expected.pb.segment<3>(MomentumLayout::kLinear);
  const Eigen::Vector3d hb = expected.pb.segment<3>(MomentumLayout::kAngular);
  EXPECT_LT((node.pb.segment<3>(MomentumLayout::kLinear) - lb).norm(),
            1e-12 * lb.norm());
  EXPECT_LT((node.pb.segment<3>(MomentumLayout::kAngular) - hb).norm(),
            1e-12 * hb.norm());
}

TEST(ReadInitialNodeTest, BadFiles) {
  const TempDir dir;
  const RigidBody body = test::A4DBody();
  NodeState node;
  double t0 = 0;
  std::string error;
  const std::string missing = dir / "missing.csv";
  EXPECT_FALSE(ReadInitialNode(missing, body, &node, &t0, &error));
  EXPECT_THAT(error, HasSubstr(missing));

  const std::string no_r = dir / "no_r.csv";
  WriteText(no_r,
            "node,t,x,y,z,qw,qx,qy,qz,phi,theta,psi,u,v,w,p,q\n"
            "1,0,0,0,0,1,0,0,0,0,0,0,190,0,10,0,0\n");
  EXPECT_FALSE(ReadInitialNode(no_r, body, &node, &t0, &error));
  EXPECT_THAT(error, HasSubstr(no_r));
  EXPECT_THAT(error, HasSubstr("missing column 'r'"));

  const std::string zero_q = dir / "zero_q.csv";
  WriteText(zero_q, std::string(kNodesHeader) +
                        "\n1,0,0,0,0,0,0,0,0,0,0,0,190,0,10,0,0,0\n");
  EXPECT_FALSE(ReadInitialNode(zero_q, body, &node, &t0, &error));
  EXPECT_THAT(error, HasSubstr(zero_q));
  EXPECT_THAT(error, HasSubstr("not a unit quaternion"));
}

}  // namespace
}  // namespace trajectory_files_test
}  // namespace ifd
