// ifd --method (src/app/run_baseline.h): the marching baselines behind
// the command line write the files of the time elements with "method" in
// summary.json, stop with exit 1 and no files where they diverge, and an
// unknown method is bad input.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/app/run.h"
#include "nlohmann/json.hpp"

namespace ifd {
namespace run_method_test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const char kAircraftFile[] = IFD_SOURCE_DIR "/data/aircraft/a4d.yaml";

class RunMethodTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() /
           ("ifd_run_method_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(out_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(out_, ec);
  }
  RunOptions Options(const std::string& method) const {
    RunOptions o;
    o.method = method;
    o.maneuver = "straight_roll";
    o.aircraft = kAircraftFile;
    o.output_dir = out_.string();
    o.quiet = true;
    o.plots = false;
    return o;
  }
  int RunCapturingStderr(const RunOptions& options) {
    ::testing::internal::CaptureStderr();
    const int code = ifd::Run(options);
    stderr_ = ::testing::internal::GetCapturedStderr();
    return code;
  }
  nlohmann::json Summary() const {
    std::ifstream in(out_ / "summary.json");
    std::stringstream text;
    text << in.rdbuf();
    return nlohmann::json::parse(text.str());
  }
  fs::path out_;
  std::string stderr_;
};

TEST_F(RunMethodTest, TimeElementsSummaryNamesItsMethod) {
  RunOptions o = Options("time_elements");
  o.validate = false;
  ASSERT_EQ(RunCapturingStderr(o), 0) << stderr_;
  EXPECT_EQ(Summary()["method"], "time_elements");
}

TEST_F(RunMethodTest, IntegrationOnAGentleRollWritesTheSameFiles) {
  RunOptions o = Options("integration");
  o.period = 60;  // a gentle roll
  o.elements = 30;
  ASSERT_EQ(RunCapturingStderr(o), 0) << stderr_;
  EXPECT_TRUE(fs::exists(out_ / "nodes.csv"));
  EXPECT_TRUE(fs::exists(out_ / "elements.csv"));
  const nlohmann::json summary = Summary();
  EXPECT_EQ(summary["method"], "integration");
  EXPECT_EQ(summary["elements"], 30);
  EXPECT_EQ(summary["converged"], true);
  EXPECT_LT(summary["validation"]["continuous_max_position_m"].get<double>(),
            0.05);
}

TEST_F(RunMethodTest, DivergingMarchExitsWithOneAndWritesNothing) {
  for (const char* method : {"differentiation", "integration"}) {
    ASSERT_EQ(RunCapturingStderr(Options(method)), 1) << method;
    EXPECT_THAT(stderr_, HasSubstr("stopped at step"));
    EXPECT_THAT(stderr_, HasSubstr("diverged"));
    EXPECT_THAT(stderr_, HasSubstr("no output written"));
    EXPECT_FALSE(fs::exists(out_)) << method;
  }
}

// A marching run draws the same plots (the dynamic solution only).
TEST_F(RunMethodTest, IntegrationRunDrawsItsPlots) {
  RunOptions o = Options("integration");
  o.period = 60;
  o.elements = 30;
  o.validate = false;
  o.plots = true;
  ASSERT_EQ(RunCapturingStderr(o), 0) << stderr_;
  std::ifstream in(out_ / "plots.gp");
  std::stringstream script;
  script << in.rdbuf();
  EXPECT_THAT(script.str(), HasSubstr("'elements.csv'"));
  EXPECT_THAT(script.str(), ::testing::Not(HasSubstr("trim_elements.csv")));
  EXPECT_THAT(script.str(), HasSubstr("rudder.png"));
}

// --compare on the paper's straight roll: the time elements converge, both
// marches stop where they diverge (a result, reported in summary.json), and
// the three control histories are written; the time elements' history is
// the element controls at the element mid-times.
TEST_F(RunMethodTest, CompareRunsTheThreeMethods) {
  RunOptions o = Options("time_elements");
  o.compare = true;
  o.elements = 31;
  ASSERT_EQ(RunCapturingStderr(o), 0) << stderr_;
  const nlohmann::json summary = Summary();
  ASSERT_EQ(summary["methods"].size(), 3u);
  EXPECT_EQ(summary["methods"][0]["method"], "time_elements");
  EXPECT_EQ(summary["methods"][0]["completed"], true);
  EXPECT_EQ(summary["methods"][0]["samples"], 31);
  for (int k : {1, 2}) {
    EXPECT_EQ(summary["methods"][k]["completed"], false);
    EXPECT_THAT(summary["methods"][k]["failure"].get<std::string>(),
                HasSubstr("stopped at step"));
  }
  for (const char* method :
       {"time_elements", "differentiation", "integration"}) {
    EXPECT_TRUE(fs::exists(out_ / ("compare_" + std::string(method) + ".csv")))
        << method;
  }
  std::ifstream in(out_ / "compare_time_elements.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,aileron_deg,elevator_deg,rudder_deg,throttle");
}

// --compare on a maneuver between two trims (a shipped file by name): the
// climb entry, whose time elements converge in the split form, while both
// marches from trim A diverge through the A-4D's pitch saddle within the
// first second (docs/method.md section 11.2).
TEST_F(RunMethodTest, CompareTakesAManeuverFileBetweenTwoTrims) {
  RunOptions o = Options("time_elements");
  o.maneuver = "climb_entry";
  o.compare = true;
  o.elements = 61;
  ASSERT_EQ(RunCapturingStderr(o), 0) << stderr_;
  const nlohmann::json summary = Summary();
  EXPECT_EQ(summary["maneuver"], "climb_entry");
  ASSERT_EQ(summary["methods"].size(), 3u);
  EXPECT_EQ(summary["methods"][0]["completed"], true);
  for (int k : {1, 2}) {
    EXPECT_EQ(summary["methods"][k]["completed"], false);
    EXPECT_THAT(summary["methods"][k]["failure"].get<std::string>(),
                HasSubstr("stopped at step"));
  }
  o.maneuver = "coordinated_turn_unknown_period";
  o.overwrite = true;
  EXPECT_EQ(RunCapturingStderr(o), 2);
  EXPECT_THAT(stderr_, HasSubstr("coordinated_turn_unknown_period.yaml: the "
                                 "marching methods need a known period"));
}

// A marching method alone on a maneuver file (the Bo105 transition, whose
// zero dynamics decay: the differentiation method completes it, and its
// summary names the maneuver).
TEST_F(RunMethodTest, AMarchingMethodTakesAManeuverFile) {
  RunOptions o = Options("differentiation");
  o.maneuver = "bo105_transition";
  o.aircraft_default = true;
  o.elements = 61;
  o.validate = false;
  ASSERT_EQ(RunCapturingStderr(o), 0) << stderr_;
  EXPECT_EQ(Summary()["maneuver"], "bo105_transition");
}

TEST_F(RunMethodTest, CompareWithAMethodIsBadInput) {
  RunOptions o = Options("integration");
  o.compare = true;
  EXPECT_EQ(RunCapturingStderr(o), 2);
  EXPECT_THAT(stderr_, HasSubstr("--compare runs every method"));
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(RunMethodTest, UnknownMethodIsBadInput) {
  EXPECT_EQ(RunCapturingStderr(Options("shooting")), 2);
  EXPECT_THAT(stderr_, HasSubstr("--method=shooting: unknown method"));
  EXPECT_FALSE(fs::exists(out_));
}

}  // namespace
}  // namespace run_method_test
}  // namespace ifd
