// The direct problem through the command-line path Run() (src/app/run.h,
// src/app/run_direct.cc): a level-trim flight's files flown back, and bad
// input refused with exit code 2 and no output.
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/app/run.h"
#include "ifd/core/trajectory.h"
#include "ifd/direct/direct.h"
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/report/trajectory_files.h"
#include "ifd/trim/trim.h"
#include "tests/testing/files.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace run_direct_test {
namespace {

namespace fs = std::filesystem;
using test::DirectoryEntries;
using test::kControlsHeader;
using test::ParseCsvText;
using test::ParsedCsv;
using test::ReadText;
using test::TempDir;
using test::ValidJson;
using test::WriteText;
using ::testing::HasSubstr;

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
}  // namespace run_direct_test
}  // namespace ifd
