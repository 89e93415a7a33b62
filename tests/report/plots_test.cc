// RunGnuplot: gnuplot started without a shell in the output folder, whatever
// characters the folder name holds (a quote in --output_dir ran
// arbitrary commands through system()). The path picture: the prescribed
// path (given, or the integral of the reference velocity, against closed
// forms), path.csv's columns and values, and path.png drawn by gnuplot.
#include "ifd/report/plots.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/io/csv.h"
#include "ifd/maneuvers/reference_motion.h"
#include "ifd/report/report.h"

namespace ifd {
namespace plots_test {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("ifd_plots_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

bool GnuplotAvailable() {
  std::string error;
  const fs::path dir = FreshDir("probe");
  WriteText(dir / "probe.gp", "print 1\n");
  return RunGnuplot(dir.string(), "probe.gp", &error);
}

TEST(RunGnuplotTest, QuotesAndShellSyntaxInTheFolderAreJustCharacters) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  // A folder name that, pasted into "cd '<dir>' && gnuplot", would run
  // `touch <marker>`.
  const fs::path base = FreshDir("injection");
  const fs::path marker = base / "injected";
  const std::string name = "pilot's run'; touch '" + marker.string() + "'; '";
  const fs::path dir = base / name;
  fs::create_directories(dir);
  WriteText(dir / "plot.gp",
            "set terminal dumb\nset output 'out.txt'\nplot sin(x)\n");
  std::string error;
  ASSERT_TRUE(RunGnuplot(dir.string(), "plot.gp", &error)) << error;
  EXPECT_TRUE(fs::exists(dir / "out.txt"));
  EXPECT_FALSE(fs::exists(marker));
}

TEST(RunGnuplotTest, MissingFolderIsAnErrorNotAShellMessage) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  std::string error;
  EXPECT_FALSE(RunGnuplot("/nonexistent/ifd/folder", "plot.gp", &error));
  EXPECT_NE(error.find("/nonexistent/ifd/folder"), std::string::npos) << error;
}

TEST(RunGnuplotTest, FailingScriptIsReported) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = FreshDir("failing");
  WriteText(dir / "bad.gp", "this is not gnuplot\n");
  std::string error;
  EXPECT_FALSE(RunGnuplot(dir.string(), "bad.gp", &error));
  EXPECT_NE(error.find("bad.gp"), std::string::npos) << error;
}

TEST(RunGnuplotTest, GnuplotNotOnPath) {
  const char* saved = std::getenv("PATH");
  const std::string path = saved != nullptr ? saved : "";
  ::setenv("PATH", "/nonexistent", 1);
  std::string error;
  const fs::path dir = FreshDir("nopath");
  const bool ran = RunGnuplot(dir.string(), "plot.gp", &error);
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(ran);
  EXPECT_NE(error.find("gnuplot not found"), std::string::npos) << error;
}

// --- The path picture -------------------------------------------------------

// A horizontal circle to the right at speed V and rate w from the origin
// heading north: x(t) = (V/w) (sin wt, 1 - cos wt, 0) - c t i_3 (a climb at
// c m/s), given as a position or only through its velocity.
class CircleMotion final : public ReferenceMotion {
 public:
  CircleMotion(bool position_given) : given_(position_given) {}
  static constexpr double kV = 190.0, kW = 0.1, kClimb = 5.0;
  static Eigen::Vector3d X(double t) {
    return Eigen::Vector3d(kV / kW * std::sin(kW * t),
                           kV / kW * (1 - std::cos(kW * t)), -kClimb * t);
  }
  Eigen::Vector3d Velocity(double t) const override {
    return Eigen::Vector3d(kV * std::cos(kW * t), kV * std::sin(kW * t),
                           -kClimb);
  }
  Eigen::Vector3d AngularVelocity(double) const override {
    return Eigen::Vector3d(0, 0, kW);
  }
  std::optional<Eigen::Vector3d> Position(double t) const override {
    if (!given_) return std::nullopt;
    return X(t);
  }
  double RollGuess(double) const override { return 0.0; }

 private:
  bool given_;
};

TEST(PrescribedPathTest, GivenPositionOrIntegratedVelocity) {
  const std::vector<double> t = UniformGrid(62.8, 31);
  const double speed = std::hypot(CircleMotion::kV, CircleMotion::kClimb);
  const Eigen::Vector3d x0(10, -20, 30);
  const PrescribedPath given = SamplePrescribedPath(CircleMotion(true), t, x0);
  const PrescribedPath integrated =
      SamplePrescribedPath(CircleMotion(false), t, x0);
  EXPECT_TRUE(given.given);
  EXPECT_FALSE(integrated.given);
  ASSERT_EQ(given.x.size(), t.size());
  ASSERT_EQ(integrated.x.size(), t.size());
  for (size_t j = 0; j < t.size(); ++j) {
    EXPECT_EQ(given.x[j], CircleMotion::X(t[j])) << j;
    // Simpson with 16 intervals of h = 0.127 s: the bound V w^4 h^4 t / 180
    // is 1.7e-6 m at t = T.
    EXPECT_LE((integrated.x[j] - x0 - CircleMotion::X(t[j])).norm(),
              CircleMotion::kV * std::pow(CircleMotion::kW, 4) *
                  std::pow((t[1] - t[0]) / 16, 4) * t[j] / 180)
        << j;
    EXPECT_NEAR(given.s[j], speed * t[j], 1e-9) << j;
    EXPECT_NEAR(integrated.s[j], speed * t[j], 1e-9) << j;
  }
}

Trajectory SolutionNear(const std::vector<double>& t) {
  Trajectory traj;
  traj.t = t;
  traj.nodes.resize(t.size());
  for (size_t j = 0; j < t.size(); ++j) {
    traj.nodes[j].x = CircleMotion::X(t[j]) + Eigen::Vector3d(0.5, -0.25, 1.0);
  }
  return traj;
}

TEST(PathCsvTest, ColumnsAndValuesWithAndWithoutTheFlownPath) {
  const std::vector<double> t = UniformGrid(31.4, 11);
  const Trajectory solution = SolutionNear(t);
  const PrescribedPath prescribed =
      SamplePrescribedPath(CircleMotion(true), t, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> flown(t.size());
  for (size_t j = 0; j < t.size(); ++j) {
    flown[j] = solution.nodes[j].x + Eigen::Vector3d(0, 0, 0.01 * j);
  }
  for (bool with_flown : {false, true}) {
    SCOPED_TRACE(with_flown);
    PathBox box;
    const std::string text =
        PathCsv(prescribed, solution, with_flown ? &flown : nullptr, &box);
    CsvTable table;
    std::string error;
    ASSERT_TRUE(ParseCsv(text, "path.csv", &table, &error)) << error;
    std::vector<std::string> columns = {
        "node", "t", "s", "x_prescribed", "y_prescribed", "z_prescribed",
        "x",    "y", "z"};
    if (with_flown) {
      for (const char* c : {"x_flown", "y_flown", "z_flown"}) {
        columns.push_back(c);
      }
    }
    EXPECT_EQ(table.columns, columns);
    ASSERT_EQ(table.rows.size(), t.size());
    for (size_t j = 0; j < t.size(); ++j) {
      const std::vector<double>& row = table.rows[j];
      EXPECT_EQ(row[0], j + 1.0);
      EXPECT_EQ(row[1], t[j]);
      EXPECT_EQ(row[2], prescribed.s[j]);
      for (int k = 0; k < 3; ++k) {
        // %.17g: the values themselves.
        EXPECT_EQ(row[3 + k], CircleMotion::X(t[j])[k]);
        EXPECT_EQ(row[6 + k], solution.nodes[j].x[k]);
        if (with_flown) {
          EXPECT_EQ(row[9 + k], flown[j][k]);
        }
      }
    }
    // The box holds every path.
    EXPECT_EQ(box.flown, with_flown);
    EXPECT_NEAR(box.s_max, prescribed.s.back(), 0);
    EXPECT_EQ(box.lo[2], CircleMotion::X(t.back())[2]);  // the prescribed
    EXPECT_EQ(box.hi[2], 1.0);  // the solution's and the flight's first
    EXPECT_NEAR(box.hi[1], 2 * CircleMotion::kV / CircleMotion::kW, 0.26);
  }
}

TEST(PathPlotScriptTest, TopAndSideViewsOfEverySeries) {
  PathBox box;
  box.hi = Eigen::Vector3d(1000, 0, 0);  // a straight path: no width
  box.s_max = 1000;
  const std::string without = PathPlotScript("roll", box);
  box.flown = true;
  const std::string with = PathPlotScript("roll", box);
  for (const std::string* script : {&without, &with}) {
    EXPECT_NE(script->find("set output 'path.png'"), std::string::npos);
    EXPECT_NE(script->find("(column('y_prescribed')):(column('x_prescribed"
                           "'))"),
              std::string::npos);
    EXPECT_NE(script->find("(column('y')):(column('x'))"), std::string::npos);
    EXPECT_NE(script->find("(column('s')):(-column('z'))"), std::string::npos);
    EXPECT_NE(script->find("set xlabel 'y, east [m]'"), std::string::npos);
    // The straight path's width is padded to half its length, never an
    // empty range; its length by 5%.
    EXPECT_NE(script->find("set xrange [-250:250]"), std::string::npos)
        << *script;
    EXPECT_NE(script->find("set yrange [-50:1050]"), std::string::npos);
  }
  EXPECT_EQ(without.find("x_flown"), std::string::npos);
  EXPECT_NE(with.find("(column('y_flown')):(column('x_flown'))"),
            std::string::npos);
  EXPECT_NE(with.find("(column('s')):(-column('z_flown'))"), std::string::npos);
}

// gnuplot draws path.png from the script and the CSV, with no message (no
// empty range, no missing column) on its output.
TEST(PathPlotScriptTest, GnuplotDrawsThePicture) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = FreshDir("path");
  const std::vector<double> t = UniformGrid(62.8, 31);
  const Trajectory solution = SolutionNear(t);
  std::vector<Eigen::Vector3d> flown(t.size());
  for (size_t j = 0; j < t.size(); ++j) flown[j] = solution.nodes[j].x;
  PathBox box;
  WriteText(dir / "path.csv",
            PathCsv(SamplePrescribedPath(CircleMotion(false), t,
                                         Eigen::Vector3d::Zero()),
                    solution, &flown, &box));
  WriteText(dir / "plots.gp", PathPlotScript("circle", box));
  ::testing::internal::CaptureStderr();
  std::string error;
  const bool ran = RunGnuplot(dir.string(), "plots.gp", &error);
  const std::string output = ::testing::internal::GetCapturedStderr();
  ASSERT_TRUE(ran) << error << output;
  EXPECT_EQ(output, "");
  std::ifstream png(dir / "path.png", std::ios::binary);
  std::string magic(8, '\0');
  png.read(magic.data(), 8);
  EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n");
  EXPECT_GT(fs::file_size(dir / "path.png"), 10000u);
}

}  // namespace
}  // namespace plots_test
}  // namespace ifd
