// Tests of the output and input files (src/io/csv.h, src/io/files.h,
// src/report/trajectory_files.h, docs/method.md section 9) and of the direct
// problem through the command-line path Run() (src/app/run.h). Columns are
// recomputed here from a hand-built trajectory whose attitudes, body velocities
// and rates are known by construction (Eigen rotations, not rotation.h), and
// files are read back with a parser of this file.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/app/run.h"
#include "ifd/core/notation.h"
#include "ifd/core/trajectory.h"
#include "ifd/direct/direct.h"
#include "ifd/io/csv.h"
#include "ifd/io/files.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/report/report.h"
#include "ifd/report/trajectory_files.h"
#include "ifd/trim/trim.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace {

namespace fs = std::filesystem;

// The files' numbers are printf's "%.17g" (docs/method.md section 9): the
// faster std::to_chars writes the same characters, checked against
// snprintf on doubles of every kind (random bit patterns: normal,
// subnormal, both zeros, infinities, NaNs; and round values) - and they
// read back exactly.
TEST(AppendExactTest, WritesWhatPrintfWrites) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                1e-300,
                                1e300,
                                6.0,
                                1e16,
                                1e17,
                                123.5,
                                4.9e-324,
                                2.2250738585072014e-308};
  values.push_back(std::numeric_limits<double>::infinity());
  values.push_back(-std::numeric_limits<double>::infinity());
  values.push_back(std::numeric_limits<double>::quiet_NaN());
  uint64_t bits = 0x9E3779B97F4A7C15ull;
  for (int k = 0; k < 20000; ++k) {
    bits ^= bits << 13, bits ^= bits >> 7, bits ^= bits << 17;  // xorshift
    double v;
    std::memcpy(&v, &bits, sizeof(v));
    values.push_back(v);
  }
  for (double v : values) {
    char expected[40];
    std::snprintf(expected, sizeof(expected), "%.17g", v);
    std::string text = "x";
    AppendExact(v, &text, true);
    ASSERT_EQ(text, std::string("x,") + expected);
    ASSERT_EQ(Exact(v), expected);
    if (std::isfinite(v)) {
      ASSERT_EQ(std::strtod(expected, nullptr), v) << expected;
    }
  }
}
using ::testing::HasSubstr;

// ---------------------------------------------------------------- helpers

// A fresh directory under the system temporary directory, removed with its
// contents at the end of the test.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const ::testing::TestInfo* info =
        ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "ifd_io_test_" + std::to_string(::getpid()) + "_" +
                       std::to_string(counter++);
    if (info != nullptr) name += std::string("_") + info->name();
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const {
    return (path_ / name).string();
  }

 private:
  fs::path path_;
};

void WriteText(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// Names of the entries of a directory (empty if it does not exist).
std::vector<std::string> DirectoryEntries(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A CSV text with a header, parsed here (not by ReadCsv): header names and
// one map column -> value per row.
struct ParsedCsv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, double>> rows;
};

ParsedCsv ParseCsvText(const std::string& text) {
  ParsedCsv csv;
  const std::vector<std::string> lines = Lines(text);
  auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return fields;
  };
  if (lines.empty()) return csv;
  csv.header = split(lines[0]);
  for (size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string> fields = split(lines[l]);
    EXPECT_EQ(fields.size(), csv.header.size()) << "line " << l + 1;
    std::map<std::string, double> row;
    for (size_t c = 0; c < fields.size() && c < csv.header.size(); ++c) {
      row[csv.header[c]] = std::stod(fields[c]);
    }
    csv.rows.push_back(row);
  }
  return csv;
}

// Strict JSON (RFC 8259), as other tools read summary.json.
bool ValidJson(const std::string& text) { return nlohmann::json::accept(text); }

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

constexpr const char* kControlsHeader =
    "element,t0,t1,aileron,elevator,rudder,throttle\n";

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

// ------------------------------------------------------------ WriteFiles

TEST(WriteFilesTest, WritesAllFilesAndNoPartialFiles) {
  const TempDir dir;
  const fs::path out = dir.path() / "nested" / "out";
  const std::map<std::string, std::string> files = {
      {"nodes.csv", "a,b\n1,2\n"},
      {"summary.json", "{\"k\": 1}\n"},
      {"empty.txt", ""}};
  std::string error;
  ASSERT_TRUE(WriteFiles(out.string(), files, &error)) << error;
  EXPECT_EQ(
      DirectoryEntries(out),
      std::vector<std::string>({"empty.txt", "nodes.csv", "summary.json"}));
  for (const auto& [name, content] : files) {
    EXPECT_EQ(ReadText((out / name).string()), content) << name;
  }
  // Writing again replaces the files in place.
  ASSERT_TRUE(WriteFiles(out.string(), {{"nodes.csv", "c\n3\n"}}, &error))
      << error;
  EXPECT_EQ(ReadText((out / "nodes.csv").string()), "c\n3\n");
  EXPECT_EQ(DirectoryEntries(out).size(), 3u);
}

TEST(WriteFilesTest, UnwritableDirectoryFailsWithoutFiles) {
  const TempDir dir;
  const std::string blocker = dir / "a_file";
  WriteText(blocker, "not a directory\n");
  std::string error;
  EXPECT_FALSE(WriteFiles(blocker, {{"nodes.csv", "x\n"}}, &error));
  EXPECT_THAT(error, HasSubstr(blocker));
  EXPECT_EQ(DirectoryEntries(dir.path()), std::vector<std::string>({"a_file"}));
  EXPECT_EQ(ReadText(blocker), "not a directory\n");
}

// ------------------------------------------------------------ summary.json

// The report's JSON: non-finite numbers become null (strict JSON has no NaN),
// strings are escaped, the output parses back with the same values.
TEST(SummaryJsonTest, StrictJsonWithNullForNonFinite) {
  const Json summary = {
      {"problem", "direct"},
      {"n", 61},
      {"residual", 1.25e-13},
      {"not_finite", std::numeric_limits<double>::quiet_NaN()},
      {"quoted", "say \"hi\"\\ then\nnew line\x01"},
      {"history", Json::array({{{"it", 0}}, {{"it", 1}}})}};
  const std::string text = summary.dump(1);
  ASSERT_TRUE(ValidJson(text)) << text;
  const nlohmann::json back = nlohmann::json::parse(text);
  EXPECT_TRUE(back["not_finite"].is_null());
  EXPECT_EQ(back["residual"].get<double>(), 1.25e-13);
  EXPECT_EQ(back["quoted"].get<std::string>(),
            "say \"hi\"\\ then\nnew line\x01");
  EXPECT_EQ(back["history"][1]["it"].get<int>(), 1);
}

// ------------------------------------------- the CLI path: --problem=direct

// A level-trim flight of the A-4D written as the files a user gives the
// direct problem: controls.csv (elements.csv columns) and nodes.csv next to
// it (the initial state is its first row).
class RunDirectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(LoadAircraft(aircraft_file_, &aircraft_, &error)) << error;
    const std::unique_ptr<AircraftModel> model =
        MakeLinearAircraftModel(aircraft_);
    const SteadyCondition level = LevelFlight(aircraft_.airspeed, 0.0);
    TrimResult trim;
    DefaultTrimGuess(level, &trim.q, &trim.delta);
    TrimOptions trim_options;
    trim_options.tolerance = 1e-12;
    ASSERT_TRUE(SolveTrim(*model, level, trim_options, &trim, &error)) << error;
    const NodeState initial =
        MakeNodeState(model->body(), trim.q, Eigen::Vector3d::Zero(),
                      test::EigenMatrix(trim.q).transpose() *
                          Eigen::Vector3d(aircraft_.airspeed, 0.0, 0.0),
                      Eigen::Vector3d::Zero());
    const std::vector<double> t = UniformGrid(kDuration, kElements);
    trim_controls_ = trim.delta;
    const std::vector<Eigen::Vector4d> controls(kElements, trim.delta);
    Trajectory trajectory;
    DirectReport report;
    ASSERT_TRUE(SolveDirect(*model, t, controls, initial, DirectOptions(),
                            &trajectory, &report, &error))
        << error;
    elements_csv_ = ElementsCsv(trajectory);
    nodes_csv_ = NodesCsv(model->body(), trajectory);
    WriteText(controls_file(), elements_csv_);
    WriteText(dir_ / "in/nodes.csv", nodes_csv_);
  }

  std::string controls_file() const { return dir_ / "in/controls.csv"; }
  fs::path output_dir() const { return dir_.path() / "out"; }

  RunOptions Options() const {
    RunOptions options;
    options.problem = "direct";
    options.aircraft = aircraft_file_;
    options.controls = controls_file();
    options.output_dir = output_dir().string();
    options.quiet = true;
    return options;
  }

  // Runs; expects exit code 2, no output and a message containing `what`.
  void ExpectBadInput(const RunOptions& options, const std::string& what) {
    ::testing::internal::CaptureStderr();
    const int code = ifd::Run(options);
    const std::string message = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 2) << message;
    EXPECT_THAT(message, HasSubstr(what));
    EXPECT_TRUE(DirectoryEntries(output_dir()).empty())
        << "output written on bad input";
  }

  static constexpr int kElements = 20;
  static constexpr double kDuration = 2.0;  // [s]
  const std::string aircraft_file_ = IFD_SOURCE_DIR "/data/aircraft/a4d.yaml";
  const TempDir dir_;
  AircraftData aircraft_;
  Eigen::Vector4d trim_controls_;
  std::string elements_csv_, nodes_csv_;
};

TEST_F(RunDirectTest, FliesTheControlsAndWritesTheFiles) {
  ::testing::internal::CaptureStderr();
  const int code = ifd::Run(Options());
  const std::string message = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(code, 0) << message;
  EXPECT_EQ(
      DirectoryEntries(output_dir()),
      std::vector<std::string>({"elements.csv", "nodes.csv", "summary.json"}));

  // The trim is held: nodes along i_1 at V t, at the trim attitude.
  const ParsedCsv nodes =
      ParseCsvText(ReadText((output_dir() / "nodes.csv").string()));
  EXPECT_EQ(nodes.header.size(), 18u);
  ASSERT_EQ(nodes.rows.size(), static_cast<size_t>(kElements + 1));
  const double V = aircraft_.airspeed;
  for (const std::map<std::string, double>& row : nodes.rows) {
    const double t = row.at("t");
    EXPECT_NEAR(row.at("x"), V * t, 1e-10 * V * kDuration) << "t = " << t;
    EXPECT_NEAR(row.at("y"), 0.0, 1e-10 * V * kDuration);
    EXPECT_NEAR(row.at("z"), 0.0, 1e-10 * V * kDuration);
    EXPECT_NEAR(std::hypot(std::hypot(row.at("u"), row.at("v")), row.at("w")),
                V, 1e-10 * V);
    EXPECT_NEAR(row.at("phi"), 0.0, 1e-10);
    EXPECT_NEAR(row.at("psi"), 0.0, 1e-10);
    // Level flight: pitch attitude = angle of attack.
    EXPECT_NEAR(row.at("theta"), std::atan2(row.at("w"), row.at("u")), 1e-10);
  }
  EXPECT_DOUBLE_EQ(nodes.rows.back().at("t"), kDuration);

  // elements.csv carries the controls that were flown.
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  std::string error;
  ASSERT_TRUE(ReadControls((output_dir() / "elements.csv").string(), &t,
                           &controls, &error))
      << error;
  ASSERT_EQ(controls.size(), static_cast<size_t>(kElements));
  for (const Eigen::Vector4d& c : controls) EXPECT_EQ(c, trim_controls_);
  EXPECT_DOUBLE_EQ(t.back(), kDuration);

  const std::string summary =
      ReadText((output_dir() / "summary.json").string());
  EXPECT_TRUE(ValidJson(summary)) << summary;
  EXPECT_THAT(summary, HasSubstr("\"problem\": \"direct\""));
  EXPECT_THAT(summary, HasSubstr("\"elements\": 20"));
  EXPECT_THAT(summary, HasSubstr("\"converged\": true"));
}

TEST_F(RunDirectTest, ExplicitInitialStateFile) {
  WriteText(dir_ / "elsewhere/start.csv", nodes_csv_);
  const std::string lonely = dir_ / "lonely/controls.csv";
  WriteText(lonely, elements_csv_);
  RunOptions options = Options();
  options.controls = lonely;
  options.initial_state = dir_ / "elsewhere/start.csv";
  ::testing::internal::CaptureStderr();
  const int code = ifd::Run(options);
  const std::string message = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 0) << message;
  EXPECT_EQ(DirectoryEntries(output_dir()).size(), 3u);
}

TEST_F(RunDirectTest, WrongColumnsAreBadInput) {
  std::string text = elements_csv_;
  text.replace(text.find("rudder"), 6, "rudde");
  WriteText(controls_file(), text);
  ExpectBadInput(Options(), "missing column 'rudder'");
}

TEST_F(RunDirectTest, NonIncreasingTimesAreBadInput) {
  WriteText(controls_file(), std::string(kControlsHeader) +
                                 "1,0,0.1,0,-0.02,0,0.26\n"
                                 "2,0.1,0.1,0,-0.02,0,0.26\n");
  ExpectBadInput(Options(), "times must increase");
}

TEST_F(RunDirectTest, NanControlIsBadInput) {
  WriteText(controls_file(), std::string(kControlsHeader) +
                                 "1,0,0.1,0,nan,0,0.26\n"
                                 "2,0.1,0.2,0,-0.02,0,0.26\n");
  ExpectBadInput(Options(), "column elevator: 'nan' is not a finite number");
}

TEST_F(RunDirectTest, MissingControlsFileIsBadInput) {
  RunOptions options = Options();
  options.controls = dir_ / "in/nope.csv";
  ExpectBadInput(options, "cannot open the file");
}

TEST_F(RunDirectTest, MissingInitialStateIsBadInput) {
  const std::string lonely = dir_ / "lonely/controls.csv";
  WriteText(lonely, elements_csv_);
  RunOptions options = Options();
  options.controls = lonely;
  ExpectBadInput(options, "missing initial state");

  options.initial_state = dir_ / "lonely/start.csv";
  ExpectBadInput(options, "cannot open the file");
}

TEST_F(RunDirectTest, InitialStateAtAnotherTimeIsBadInput) {
  std::string text = std::string(kControlsHeader);
  text += "1,1,1.1,0,-0.02,0,0.26\n";  // starts at t = 1 s, nodes.csv at 0
  WriteText(controls_file(), text);
  ExpectBadInput(Options(), "controls start at t0");
}

TEST_F(RunDirectTest, ExistingEmptyOutputDirectoryStaysEmpty) {
  fs::create_directories(output_dir());
  WriteText(controls_file(), std::string(kControlsHeader) + "1,0,-1,0,0,0,0\n");
  ExpectBadInput(Options(), "is not after t0");
  EXPECT_TRUE(fs::is_directory(output_dir()));
}

TEST_F(RunDirectTest, MissingAircraftIsBadInput) {
  RunOptions options = Options();
  options.aircraft = dir_ / "no_such_aircraft.yaml";
  ExpectBadInput(options, "no_such_aircraft.yaml");
}

}  // namespace
}  // namespace ifd
