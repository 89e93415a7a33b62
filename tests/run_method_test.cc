// ifd --method (src/baselines/run_baseline.h): the marching baselines behind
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
#include "nlohmann/json.hpp"
#include "src/run.h"

namespace ifd {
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

TEST_F(RunMethodTest, UnknownMethodIsBadInput) {
  EXPECT_EQ(RunCapturingStderr(Options("shooting")), 2);
  EXPECT_THAT(stderr_, HasSubstr("--method=shooting: unknown method"));
  EXPECT_FALSE(fs::exists(out_));
}

}  // namespace
}  // namespace ifd
