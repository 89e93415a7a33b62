// Tests of the command-line behaviour through ifd::Run (src/app/run.h): the
// files of an inverse run (docs/method.md section 9) and the exit codes,
// messages and absence of output on bad input or a failed solve (docs/method.md
// section 9).
#include "ifd/app/run.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/trim/trim.h"

namespace ifd {
namespace run_test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kElements = 31;
const char kAircraftFile[] = IFD_SOURCE_DIR "/data/aircraft/a4d.yaml";

// The headers of docs/method.md section 9, written out here.
const char kNodesColumns[] =
    "node,t,x,y,z,qw,qx,qy,qz,phi,theta,psi,u,v,w,p,q,r";
const char kElementsColumns[] =
    "element,t0,t1,aileron,elevator,rudder,throttle,u,v,w,p,q,r,alpha,beta";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream stream(text);
  std::string line;
  while (std::getline(stream, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  return fields;
}

// Every file name in `dir` (hidden ones included), sorted.
std::vector<std::string> ListDir(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class RunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    const ::testing::TestInfo* info =
        ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("ifd_run_test_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++) + "_" + info->name());
    fs::remove_all(root_);
    ASSERT_TRUE(fs::create_directories(root_));
    out_ = root_ / "out";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  RunOptions InverseOptions() const {
    RunOptions options;
    options.problem = "inverse";
    options.maneuver = "straight_roll";
    options.aircraft = kAircraftFile;
    options.output_dir = out_.string();
    options.elements = kElements;
    options.quiet = true;
    options.plots = false;
    return options;
  }

  // Runs, capturing stderr; returns the exit code.
  int RunCapturingStderr(const RunOptions& options) {
    ::testing::internal::CaptureStderr();
    const int code = ifd::Run(options);
    stderr_ = ::testing::internal::GetCapturedStderr();
    if (std::getenv("IFD_SHOW_STDERR"))
      std::fprintf(stdout, "[stderr] %s", stderr_.c_str());
    return code;
  }

  // A copy of a4d.yaml with `from` replaced by `to` (which must occur).
  std::string BrokenAircraft(const std::string& from, const std::string& to) {
    std::string text = ReadFile(kAircraftFile);
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const fs::path path = root_ / "broken_a4d.yaml";
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  void ExpectNoOutput() const {
    EXPECT_TRUE(ListDir(out_).empty())
        << "files written: " << ::testing::PrintToString(ListDir(out_));
  }

  fs::path root_;
  fs::path out_;
  std::string stderr_;
};

TEST_F(RunTest, InverseRunWritesTheFilesOfSection9) {
  const int code = RunCapturingStderr(InverseOptions());
  ASSERT_EQ(code, 0) << stderr_;
  EXPECT_EQ(ListDir(out_),
            (std::vector<std::string>{"elements.csv", "nodes.csv", "path.csv",
                                      "summary.json", "trim_elements.csv",
                                      "trim_nodes.csv"}));

  for (const char* file : {"nodes.csv", "trim_nodes.csv"}) {
    SCOPED_TRACE(file);
    const std::vector<std::string> lines = Lines(ReadFile(out_ / file));
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0], kNodesColumns);
    EXPECT_EQ(static_cast<int>(lines.size()) - 1, kElements + 1);
    const size_t columns = Split(kNodesColumns).size();
    for (size_t r = 1; r < lines.size(); ++r) {
      const std::vector<std::string> fields = Split(lines[r]);
      ASSERT_EQ(fields.size(), columns) << "row " << r;
      EXPECT_EQ(std::stoi(fields[0]), static_cast<int>(r)) << "row " << r;
    }
    // First and last node times span the period.
    EXPECT_DOUBLE_EQ(std::stod(Split(lines[1])[1]), 0.0);
    EXPECT_NEAR(std::stod(Split(lines.back())[1]), 6.0, 1e-12);
  }
  for (const char* file : {"elements.csv", "trim_elements.csv"}) {
    SCOPED_TRACE(file);
    const std::vector<std::string> lines = Lines(ReadFile(out_ / file));
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0], kElementsColumns);
    EXPECT_EQ(static_cast<int>(lines.size()) - 1, kElements);
    const size_t columns = Split(kElementsColumns).size();
    for (size_t r = 1; r < lines.size(); ++r) {
      const std::vector<std::string> fields = Split(lines[r]);
      ASSERT_EQ(fields.size(), columns) << "row " << r;
      // t1 - t0 = T / n.
      EXPECT_NEAR(std::stod(fields[2]) - std::stod(fields[1]), 6.0 / kElements,
                  1e-12)
          << "row " << r;
    }
  }

  const std::string summary = ReadFile(out_ / "summary.json");
  EXPECT_EQ(summary.front(), '{');
  EXPECT_THAT(summary, HasSubstr("\"converged\": true"));
  EXPECT_THAT(summary, HasSubstr("\"elements\": 31"));
  EXPECT_THAT(summary, HasSubstr("\"period_s\": 6"));
  EXPECT_THAT(summary, HasSubstr("\"maneuver\": \"straight_roll\""));
  for (const char* key :
       {"iterations", "final_residual_max_norm", "elements", "period_s",
        "trim_iterations_mean", "trim_iterations_max", "solve_seconds",
        "total_seconds", "validation", "history"}) {
    EXPECT_THAT(summary, HasSubstr("\"" + std::string(key) + "\": ")) << key;
  }
  // The reported residual meets the tolerance.
  const std::string key = "\"final_residual_max_norm\": ";
  const size_t at = summary.find(key);
  ASSERT_NE(at, std::string::npos);
  EXPECT_LE(std::stod(summary.substr(at + key.size())), 1e-10);
}

// path.csv of the validated straight roll: the solution's columns are
// nodes.csv's positions, the prescribed path (none given: the integral of
// V i_1 from node 1) is x_1 + V t i_1, s = V t, and the flown path deviates
// from the solution by the summary's continuous deviation; with --plots,
// path.png beside the control plots.
// --sequencing_above and --coarsening reach the solve: 63 elements above
// 15, coarsened by 2, are solved from 15 and 31 (odd sizes).
TEST_F(RunTest, CoarseningSetsTheMeshSequence) {
  RunOptions options = InverseOptions();
  options.elements = 63;
  options.sequencing_above = 15;
  options.coarsening = 2;
  options.quiet = false;
  ::testing::internal::CaptureStdout();
  const int code = RunCapturingStderr(options);
  const std::string out = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0) << stderr_;
  EXPECT_NE(out.find("mesh sequencing: 15 -> 31 -> 63 elements"),
            std::string::npos)
      << out;
}

TEST_F(RunTest, InverseRunWritesThePathPicture) {
  RunOptions options = InverseOptions();
  options.plots = true;
  const int code = RunCapturingStderr(options);
  ASSERT_EQ(code, 0) << stderr_;
  const std::vector<std::string> path = Lines(ReadFile(out_ / "path.csv"));
  const std::vector<std::string> nodes = Lines(ReadFile(out_ / "nodes.csv"));
  ASSERT_EQ(path.size(), static_cast<size_t>(kElements + 2));
  ASSERT_EQ(nodes.size(), path.size());
  EXPECT_EQ(path[0],
            "node,t,s,x_prescribed,y_prescribed,z_prescribed,x,y,z,x_flown,"
            "y_flown,z_flown");
  const double V = 193.2432;
  const std::vector<std::string> first = Split(nodes[1]);
  double worst_flown = 0;
  for (size_t r = 1; r < path.size(); ++r) {
    const std::vector<std::string> p = Split(path[r]);
    const std::vector<std::string> n = Split(nodes[r]);
    ASSERT_EQ(p.size(), 12u);
    EXPECT_EQ(p[0], n[0]);  // node
    EXPECT_EQ(p[1], n[1]);  // t
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p[6 + k], n[2 + k]) << r;
    const double t = std::stod(p[1]);
    EXPECT_NEAR(std::stod(p[2]), V * t, 1e-9);
    EXPECT_NEAR(std::stod(p[3]), std::stod(first[2]) + V * t, 1e-9);
    EXPECT_NEAR(std::stod(p[4]), std::stod(first[3]), 1e-12);
    EXPECT_NEAR(std::stod(p[5]), std::stod(first[4]), 1e-12);
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      d2 += std::pow(std::stod(p[9 + k]) - std::stod(p[6 + k]), 2);
    }
    worst_flown = std::max(worst_flown, std::sqrt(d2));
  }
  const std::string summary = ReadFile(out_ / "summary.json");
  const std::string key = "\"continuous_max_position_m\": ";
  const size_t at = summary.find(key);
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(worst_flown, std::stod(summary.substr(at + key.size())),
              1e-9 * (1 + worst_flown));
  EXPECT_GT(worst_flown, 0.0);
  const std::string script = ReadFile(out_ / "plots.gp");
  EXPECT_THAT(script, HasSubstr("set output 'path.png'"));
  EXPECT_THAT(script, HasSubstr("column('x_flown')"));
  if (fs::exists(out_ / "alpha.png")) {  // gnuplot installed
    EXPECT_TRUE(fs::exists(out_ / "path.png"));
    EXPECT_GT(fs::file_size(out_ / "path.png"), 10000u);
    EXPECT_THAT(stderr_, ::testing::Not(HasSubstr("warning")));
  }
}

// A shipped maneuver file that names its aircraft (data/maneuvers/
// bo105_turn.yaml: aircraft: bo105) flies it when --aircraft is not given
// (aircraft_default), and the given aircraft otherwise.
TEST_F(RunTest, ManeuverFileNamesItsAircraftUnlessOneIsGiven) {
  RunOptions options = InverseOptions();
  options.maneuver = "bo105_turn";
  options.elements = 11;
  options.aircraft_default = true;  // aircraft: the A-4D path, not given
  ASSERT_EQ(RunCapturingStderr(options), 0) << stderr_;
  const std::string summary = ReadFile(out_ / "summary.json");
  EXPECT_THAT(summary, HasSubstr("\"aircraft\": \"MBB Bo105"));
  EXPECT_THAT(summary, HasSubstr("bo105.yaml\""));
  // Given explicitly, the given aircraft flies it (here the A-4D, which
  // the inverse problem lets fly anything).
  fs::remove_all(out_);
  options.aircraft_default = false;
  ASSERT_EQ(RunCapturingStderr(options), 0) << stderr_;
  EXPECT_THAT(ReadFile(out_ / "summary.json"),
              HasSubstr("\"aircraft\": \"A-4D"));
}

TEST_F(RunTest, UnknownManeuverIsBadInput) {
  RunOptions options = InverseOptions();
  options.maneuver = "barrel_roll_of_doom";
  EXPECT_EQ(RunCapturingStderr(options), 2);
  EXPECT_THAT(stderr_, HasSubstr("barrel_roll_of_doom"));
  EXPECT_THAT(stderr_, HasSubstr("straight_roll"));  // lists the known ones
  ExpectNoOutput();
}

TEST_F(RunTest, EvenNumberOfElementsIsBadInput) {
  RunOptions options = InverseOptions();
  options.elements = 30;
  EXPECT_EQ(RunCapturingStderr(options), 2);
  EXPECT_THAT(stderr_, HasSubstr("elements 30"));
  EXPECT_THAT(stderr_, HasSubstr("odd"));
  EXPECT_THAT(stderr_, HasSubstr("29"));
  EXPECT_THAT(stderr_, HasSubstr("31"));
  ExpectNoOutput();
}

TEST_F(RunTest, NonPositivePeriodIsBadInput) {
  RunOptions options = InverseOptions();
  options.period = -1;
  EXPECT_EQ(RunCapturingStderr(options), 2);
  EXPECT_THAT(stderr_, HasSubstr("period"));
  EXPECT_THAT(stderr_, HasSubstr("-1"));
  ExpectNoOutput();
}

TEST_F(RunTest, MalformedAircraftFileIsBadInput) {
  struct Break {
    const char* what;
    const char* from;
    const char* to;
    const char* key;  // the message names it
  };
  for (const Break& b :
       {Break{"negative mass", "mass_kg: 7973.26", "mass_kg: -1", "mass_kg"},
        Break{"missing key", "  Izz: 39589.88\n", "", "Izz"},
        Break{"misspelt key", "  CLa: 3.50", "  CLalpha: 3.50", "CLalpha"}}) {
    SCOPED_TRACE(b.what);
    RunOptions options = InverseOptions();
    options.aircraft = BrokenAircraft(b.from, b.to);
    EXPECT_EQ(RunCapturingStderr(options), 2);
    EXPECT_THAT(stderr_, HasSubstr("broken_a4d.yaml"));
    EXPECT_THAT(stderr_, HasSubstr(b.key));
    ExpectNoOutput();
  }
  // A file that does not exist.
  RunOptions options = InverseOptions();
  options.aircraft = (root_ / "no_such_aircraft.yaml").string();
  EXPECT_EQ(RunCapturingStderr(options), 2);
  EXPECT_THAT(stderr_, HasSubstr("no_such_aircraft.yaml"));
  ExpectNoOutput();
}

TEST_F(RunTest, UnknownSolverNamesAreBadInput) {
  {
    RunOptions options = InverseOptions();
    options.linear_solver = "sparse_shur";
    EXPECT_EQ(RunCapturingStderr(options), 2);
    EXPECT_THAT(stderr_, HasSubstr("sparse_shur"));
    ExpectNoOutput();
  }
  {
    RunOptions options = InverseOptions();
    options.trust_region = "newton_raphson";
    EXPECT_EQ(RunCapturingStderr(options), 2);
    EXPECT_THAT(stderr_, HasSubstr("newton_raphson"));
    ExpectNoOutput();
  }
}

// --solver and --sparse_lu reach the solve: the square-system Newton with
// either LU converges to the controls of the default Ceres path (to 1e-10
// rad, read back from elements.csv) and summary.json names the solver.
TEST_F(RunTest, SolverFlagsSelectTheNonlinearSolver) {
  ASSERT_EQ(RunCapturingStderr(InverseOptions()), 0) << stderr_;
  EXPECT_THAT(ReadFile(out_ / "summary.json"),
              HasSubstr("\"solver\": \"ceres\""));
  const std::vector<std::string> ceres_rows =
      Lines(ReadFile(out_ / "elements.csv"));
  for (const char* library : {"klu", "umfpack"}) {
    SCOPED_TRACE(library);
    fs::remove_all(out_);
    RunOptions options = InverseOptions();
    options.solver = "newton_lu";
    options.sparse_lu = library;
    ASSERT_EQ(RunCapturingStderr(options), 0) << stderr_;
    EXPECT_THAT(ReadFile(out_ / "summary.json"),
                HasSubstr("\"solver\": \"newton_lu\""));
    const std::vector<std::string> rows =
        Lines(ReadFile(out_ / "elements.csv"));
    ASSERT_EQ(rows.size(), ceres_rows.size());
    double d = 0;
    for (size_t r = 1; r < rows.size(); ++r) {
      const std::vector<std::string> a = Split(rows[r]),
                                     b = Split(ceres_rows[r]);
      for (int c = 3; c <= 6; ++c) {  // aileron, elevator, rudder, throttle
        d = std::max(d, std::abs(std::stod(a[c]) - std::stod(b[c])));
      }
    }
    EXPECT_LE(d, 1e-10);
  }
}

TEST_F(RunTest, UnknownNonlinearSolverNamesAreBadInput) {
  {
    RunOptions options = InverseOptions();
    options.solver = "newton_raphson";
    EXPECT_EQ(RunCapturingStderr(options), 2);
    EXPECT_THAT(stderr_, HasSubstr("--solver=newton_raphson"));
    EXPECT_THAT(stderr_, HasSubstr("newton_lu"));  // names the choices
    ExpectNoOutput();
  }
  {
    RunOptions options = InverseOptions();
    options.solver = "newton_lu";
    options.sparse_lu = "superlu";
    EXPECT_EQ(RunCapturingStderr(options), 2);
    EXPECT_THAT(stderr_, HasSubstr("--sparse_lu=superlu"));
    EXPECT_THAT(stderr_, HasSubstr("umfpack"));
    ExpectNoOutput();
  }
}

TEST_F(RunTest, UnknownProblemIsBadInput) {
  RunOptions options = InverseOptions();
  options.problem = "reverse";
  EXPECT_EQ(RunCapturingStderr(options), 2);
  EXPECT_THAT(stderr_, HasSubstr("reverse"));
  ExpectNoOutput();
}

TEST_F(RunTest, SolveThatDoesNotConvergeExitsWithOneAndWritesNothing) {
  RunOptions options = InverseOptions();
  options.max_iterations = 1;
  options.tolerance = 1e-14;
  EXPECT_EQ(RunCapturingStderr(options), 1);
  EXPECT_THAT(stderr_, HasSubstr("did not converge"));
  EXPECT_THAT(stderr_, HasSubstr("straight_roll"));
  EXPECT_FALSE(fs::exists(out_)) << ::testing::PrintToString(ListDir(out_));
}

// --initial_state=level_trim with the level-trim controls: the direct
// problem must fly the straight line x = V t at constant altitude (closed
// form), the controls being those of the trim found independently here.
TEST_F(RunTest, DirectFromLevelTrimFliesStraightAndLevel) {
  AircraftData aircraft;
  std::string error;
  ASSERT_TRUE(LoadAircraft(kAircraftFile, &aircraft, &error)) << error;
  auto model = MakeLinearAircraftModel(aircraft);
  const SteadyCondition level = LevelFlight(aircraft.airspeed, 0.0);
  TrimResult trim;
  DefaultTrimGuess(level, &trim.q, &trim.delta);
  TrimOptions trim_options;
  trim_options.tolerance = 1e-13;
  ASSERT_TRUE(SolveTrim(*model, level, trim_options, &trim, &error)) << error;
  const fs::path controls = root_ / "controls.csv";
  {
    std::ofstream file(controls);
    file << "element,t0,t1,aileron,elevator,rudder,throttle\n";
    file.precision(17);
    for (int i = 0; i < 20; ++i) {
      file << i + 1 << "," << 0.25 * i << "," << 0.25 * (i + 1) << ","
           << trim.delta[0] << "," << trim.delta[1] << "," << trim.delta[2]
           << "," << trim.delta[3] << "\n";
    }
  }
  RunOptions options;
  options.problem = "direct";
  options.aircraft = kAircraftFile;
  options.controls = controls.string();
  options.initial_state = "level_trim";
  options.output_dir = out_.string();
  options.quiet = true;
  ASSERT_EQ(RunCapturingStderr(options), 0) << stderr_;
  const std::vector<std::string> lines = Lines(ReadFile(out_ / "nodes.csv"));
  ASSERT_EQ(lines.size(), 22u);  // header + 21 nodes
  const std::vector<std::string> last = Split(lines.back());
  EXPECT_NEAR(std::stod(last[1]), 5.0, 1e-12);                     // t
  EXPECT_NEAR(std::stod(last[2]), aircraft.airspeed * 5.0, 1e-6);  // x
  EXPECT_NEAR(std::stod(last[3]), 0.0, 1e-6);                      // y
  EXPECT_NEAR(std::stod(last[4]), 0.0, 1e-6);                      // z
}

}  // namespace
}  // namespace run_test
}  // namespace ifd
