// Tests of sweeps: the sweep file's range syntax and errors, the
// cases and their chains, the aircraft-key patch, the control use, and, end
// to end through ifd::Run, a failing case recorded, --resume, sharded runs
// merged equal to the single run, a missing shard refused by name, and the
// continuation start converging to the same controls as the trims.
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
#include "ifd/app/run.h"
#include "ifd/model/force_laws.h"
#include "ifd/study/sweep_output.h"
#include "ifd/study/sweep_spec.h"

namespace ifd {
namespace sweep_test {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const char kAircraftFile[] = IFD_SOURCE_DIR "/data/aircraft/a4d.yaml";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<double> Values(const std::string& yaml) {
  std::vector<double> values;
  std::string error;
  EXPECT_TRUE(ParseSweepValues(yaml, "test.yaml", &values, &error)) << error;
  return values;
}

std::string ValuesError(const std::string& yaml) {
  std::vector<double> values;
  std::string error;
  EXPECT_FALSE(ParseSweepValues(yaml, "test.yaml", &values, &error)) << yaml;
  return error;
}

TEST(SweepValuesTest, RangeWithStepIncludesTheEndOnTheGrid) {
  EXPECT_THAT(Values("{from: 3, to: 12, step: 1}"),
              ElementsAre(3, 4, 5, 6, 7, 8, 9, 10, 11, 12));
  // 0.3 / 0.1 = 2.9999999999999996 in doubles: the end is still included,
  // and values are from + k step (no accumulated round-off).
  const std::vector<double> v = Values("{from: 0, to: 0.3, step: 0.1}");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_DOUBLE_EQ(v[3], 3 * 0.1);
  // An end off the grid is not reached; a descending range.
  EXPECT_THAT(Values("{from: 150, to: 170, step: 8}"),
              ElementsAre(150, 158, 166));
  EXPECT_THAT(Values("{from: 12, to: 3, step: -4.5}"), ElementsAre(12, 7.5, 3));
}

TEST(SweepValuesTest, RangeWithCountAndLists) {
  EXPECT_THAT(Values("{from: 0, to: 1, count: 5}"),
              ElementsAre(0, 0.25, 0.5, 0.75, 1));
  EXPECT_THAT(Values("{from: 2, to: 2, count: 1}"), ElementsAre(2));
  EXPECT_THAT(Values("[150, 190.5, 230]"), ElementsAre(150, 190.5, 230));
  EXPECT_THAT(Values("7"), ElementsAre(7));
}

TEST(SweepValuesTest, BadRangesNameTheLineAndKey) {
  EXPECT_THAT(ValuesError("{from: 3, to: 12, step: 1, count: 4}"),
              HasSubstr("test.yaml:1: values: a range needs exactly one of "
                        "step and count"));
  EXPECT_THAT(ValuesError("{from: 3, to: 12}"),
              HasSubstr("exactly one of step and count"));
  EXPECT_THAT(ValuesError("{from: 3, to: 12, step: 0}"),
              HasSubstr("values.step: must be non-zero"));
  EXPECT_THAT(ValuesError("{from: 3, to: 12, step: -1}"),
              HasSubstr("with the sign of to - from"));
  EXPECT_THAT(ValuesError("{from: 3, to: 12, count: 1}"),
              HasSubstr("values.count: must be an integer"));
  EXPECT_THAT(ValuesError("{from: 3, to: 12, count: 2.5}"),
              HasSubstr("values.count"));
  EXPECT_THAT(ValuesError("{to: 12, step: 1}"), HasSubstr("from"));
  EXPECT_THAT(ValuesError("{from: 3, to: 12, stp: 1}"),
              HasSubstr("values.stp: unknown key"));
  EXPECT_THAT(
      ValuesError("\n[1, fast]"),
      HasSubstr("test.yaml:2: values[1]: value 'fast' is not a number"));
  EXPECT_THAT(ValuesError("[1, .nan]"), HasSubstr("values[1]"));
  EXPECT_THAT(ValuesError("[]"), HasSubstr("empty"));
}

TEST(SweepSpecTest, ProductInFileOrderLastAxisFastestThenExplicitCases) {
  SweepSpec spec;
  std::string error;
  ASSERT_TRUE(
      ParseSweep("maneuver: straight_roll\n"
                 "vary:\n"
                 "  period: [4, 6]\n"
                 "  aircraft.mass_kg: [7000, 8000, 9000]\n"
                 "cases:\n"
                 "  - {elements: 31}\n",
                 "s.yaml", &spec, &error))
      << error;
  ASSERT_EQ(spec.NumCases(), 7);
  ASSERT_EQ(spec.parameters.size(), 3u);
  EXPECT_EQ(spec.parameters[1].key, "mass_kg");
  const std::vector<SweepCase> cases = MakeSweepCases(spec);
  EXPECT_EQ(cases[4].values[0], 6);
  EXPECT_EQ(cases[4].values[1], 8000);
  EXPECT_TRUE(std::isnan(cases[4].values[2]));
  EXPECT_EQ(cases[6].values[2], 31);
  EXPECT_TRUE(std::isnan(cases[6].values[0]));
  // Chains: one per line of the last axis, one per explicit case.
  EXPECT_EQ(cases[2].chain, 0);
  EXPECT_EQ(cases[3].chain, 1);
  EXPECT_TRUE(cases[3].chain_start);
  EXPECT_FALSE(cases[4].chain_start);
  EXPECT_EQ(cases[6].chain, 2);
  EXPECT_EQ(NumChains(cases), 3);
}

TEST(SweepSpecTest, LongLinesAreCutIntoEvenChains) {
  SweepSpec spec;
  std::string error;
  ASSERT_TRUE(
      ParseSweep("maneuver: straight_roll\nvary:\n"
                 "  period: {from: 1, to: 20, step: 1}\n",
                 "s.yaml", &spec, &error));
  const std::vector<SweepCase> cases = MakeSweepCases(spec);
  EXPECT_EQ(NumChains(cases), 2);
  EXPECT_EQ(cases[9].chain, 0);
  EXPECT_EQ(cases[10].chain, 1);
  EXPECT_TRUE(cases[10].chain_start);
}

TEST(SweepSpecTest, FileErrorsNameFileLineAndKey) {
  SweepSpec spec;
  std::string error;
  EXPECT_FALSE(ParseSweep("maneuver: straight_roll\nvary:\n  speed: [1]\n",
                          "s.yaml", &spec, &error));
  EXPECT_THAT(error, HasSubstr("s.yaml:3: vary.speed: unknown parameter"));
  EXPECT_FALSE(ParseSweep("maneuver: straight_roll\nvry: {}\n", "s.yaml", &spec,
                          &error));
  EXPECT_THAT(error, HasSubstr("s.yaml:2: vry: unknown key"));
  EXPECT_FALSE(
      ParseSweep("maneuver: straight_roll\n", "s.yaml", &spec, &error));
  EXPECT_THAT(error, HasSubstr("no cases"));
  EXPECT_FALSE(
      ParseSweep("maneuver: straight_roll\ncases: [{period: 1}]\n"
                 "limits: {rudder: -3}\n",
                 "s.yaml", &spec, &error));
  EXPECT_THAT(error, HasSubstr("s.yaml:3: limits.rudder"));
}

TEST(SweepSpecTest, ShardsPartitionTheChains) {
  int k = 0, n = 0;
  std::string error;
  EXPECT_TRUE(ParseShard("2/4", &k, &n, &error));
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 4);
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "1/4x", "a/b", ""}) {
    EXPECT_FALSE(ParseShard(bad, &k, &n, &error)) << bad;
    EXPECT_THAT(error, HasSubstr("--shard=")) << bad;
  }
}

TEST(SweepSpecTest, PatchKeepsLinesAndTheLoaderRefusesABadValue) {
  const std::string text = ReadFile(kAircraftFile);
  std::string patched, error;
  ASSERT_TRUE(PatchYamlNumber(text, "flight_condition.airspeed_m_s", 170,
                              &patched, &error))
      << error;
  double value = 0;
  ASSERT_TRUE(
      ReadYamlNumber(patched, "flight_condition.airspeed_m_s", &value, &error));
  EXPECT_EQ(value, 170);
  EXPECT_EQ(std::count(patched.begin(), patched.end(), '\n'),
            std::count(text.begin(), text.end(), '\n'));
  std::unique_ptr<AircraftModel> model;
  ASSERT_TRUE(ParseAircraftModel(patched, "patched", &model, &error)) << error;
  EXPECT_EQ(model->reference_speed(), 170);
  // A bad value: the loader's own message, at the file's own line.
  ASSERT_TRUE(PatchYamlNumber(text, "mass_kg", -5, &patched, &error));
  EXPECT_FALSE(ParseAircraftModel(patched, "a4d.yaml", &model, &error));
  const size_t line =
      std::count(text.begin(), text.begin() + text.find("\nmass_kg:") + 1,
                 '\n') +
      1;
  EXPECT_THAT(error,
              HasSubstr("a4d.yaml:" + std::to_string(line) + ": mass_kg"));
  EXPECT_FALSE(PatchYamlNumber(text, "geometry.span", 1, &patched, &error));
  EXPECT_THAT(error, HasSubstr("no key geometry.span"));
  EXPECT_FALSE(PatchYamlNumber(text, "name", 1, &patched, &error));
  EXPECT_THAT(error, HasSubstr("not a plain number"));
}

TEST(SweepSpecTest, ControlUse) {
  const ControlLimit rudder{"rudder", -30, 30};
  EXPECT_DOUBLE_EQ(ControlUse(rudder, -36, 20), 1.2);
  EXPECT_DOUBLE_EQ(ControlUse(rudder, -3, 15), 0.5);
  const ControlLimit throttle{"throttle", 0, 1};
  EXPECT_DOUBLE_EQ(ControlUse(throttle, 0.2, 0.9), 0.9);
  EXPECT_DOUBLE_EQ(ControlUse(throttle, -0.5, 0.9), 1.5);  // below 0
}

// The map's script draws a control's contour at use = 1 only where its use
// crosses 1, and the failed cases only if there are some (gnuplot warns of
// curves drawn from nothing).
TEST(SweepFeasibilityTest, OnlyContoursThatExist) {
  SweepSpec spec;
  std::string error;
  ASSERT_TRUE(
      ParseSweep("maneuver: straight_roll\nvary:\n  period: [4, 6]\n"
                 "  elements: [31, 41]\n",
                 "s.yaml", &spec, &error))
      << error;
  CasesTable table;
  table.columns = {"case", "aileron_use", "rudder_use", "peak_use", "failure"};
  const char* aileron[] = {"0.5", "1.5", "0.7", "0.9"};
  for (int i = 0; i < 4; ++i) {
    table.rows[i] = {std::to_string(i), aileron[i], "0.1", aileron[i], ""};
  }
  std::string why;
  std::map<std::string, std::string> files =
      FeasibilityFiles(spec, table, &why);
  ASSERT_EQ(files.count("feasibility.gp"), 1u) << why;
  std::string gp = files["feasibility.gp"];
  EXPECT_THAT(gp, HasSubstr("feasibility_contour_aileron.dat"));
  EXPECT_THAT(gp, HasSubstr("feasibility_contour_peak.dat"));
  EXPECT_THAT(gp, ::testing::Not(HasSubstr("feasibility_contour_rudder")));
  EXPECT_THAT(gp, ::testing::Not(HasSubstr("'failed'")));
  table.rows[3][4] = "did not converge";
  table.rows[1][1] = table.rows[1][3] = "0.8";
  gp = FeasibilityFiles(spec, table, &why)["feasibility.gp"];
  EXPECT_THAT(gp, HasSubstr("'failed'"));
  EXPECT_THAT(gp, ::testing::Not(HasSubstr("feasibility_contour_")));
}

// End to end through Run: a small sweep of the straight roll (n = 31).
class SweepRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    root_ = fs::temp_directory_path() /
            ("ifd_sweep_test_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++));
    fs::remove_all(root_);
    ASSERT_TRUE(fs::create_directories(root_));
    sweep_ = (root_ / "sweep.yaml").string();
    std::ofstream(sweep_) << "maneuver: straight_roll\n"
                          << "aircraft: " << kAircraftFile << "\n"
                          << "elements: 31\n"
                          << "vary:\n"
                          << "  period: [4, 6, 8]\n"
                          << "  aircraft.flight_condition.airspeed_m_s: "
                             "{from: 170, to: 210, step: 20}\n"
                          << "cases:\n"
                          << "  - {period: -1}\n"
                          << "  - {aircraft.mass_kg: 0}\n"
                          << "limits: {aileron: 25, rudder: 30}\n";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  RunOptions Options(const std::string& out) const {
    RunOptions o;
    o.sweep = sweep_;
    o.output_dir = (root_ / out).string();
    o.validate = false;
    o.plots = false;
    o.quiet = true;
    o.jobs = 2;
    return o;
  }
  int RunQuietly(const RunOptions& o) {
    ::testing::internal::CaptureStderr();
    const int code = ifd::Run(o);
    stderr_ = ::testing::internal::GetCapturedStderr();
    return code;
  }
  CasesTable Table(const std::string& out) {
    CasesTable table;
    bool partial = false;
    std::string error;
    EXPECT_TRUE(ParseCasesCsv(ReadFile(root_ / out / "cases.csv"), out, &table,
                              &partial, &error))
        << error;
    return table;
  }
  // The rows without the timing column.
  static std::vector<std::vector<std::string>> Untimed(const CasesTable& t) {
    std::vector<std::vector<std::string>> rows;
    const int seconds = t.Column("seconds");
    for (auto [index, fields] : t.rows) {
      fields[seconds] = "";
      rows.push_back(fields);
    }
    return rows;
  }
  fs::path root_;
  std::string sweep_;
  std::string stderr_;
};

TEST_F(SweepRunTest, FailedCasesAreRecordedWithTheirReasonAndTheSweepGoesOn) {
  ASSERT_EQ(RunQuietly(Options("out")), 0) << stderr_;
  const CasesTable t = Table("out");
  ASSERT_EQ(t.rows.size(), 11u);
  const int failure = t.Column("failure");
  const int converged = t.Column("converged");
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(t.rows.at(i)[converged], "1") << i;
    EXPECT_EQ(t.rows.at(i)[failure], "") << i;
  }
  EXPECT_EQ(t.rows.at(9)[converged], "0");
  EXPECT_THAT(t.rows.at(9)[failure], HasSubstr("period = -1: must be in"));
  EXPECT_THAT(t.rows.at(10)[failure],
              HasSubstr("with mass_kg = 0:"));  // the loader's message
  EXPECT_THAT(t.rows.at(10)[failure], HasSubstr("mass_kg: must be"));
  // The columns of the use of each limited control (the throttle by its
  // default [0, 1]), and sweep.json complete.
  EXPECT_GE(t.Column("aileron_use"), 0);
  EXPECT_GE(t.Column("throttle_use"), 0);
  EXPECT_EQ(t.Column("elevator_use"), -1);
  EXPECT_THAT(ReadFile(root_ / "out" / "sweep.json"),
              HasSubstr("\"complete\": true"));
  EXPECT_TRUE(fs::exists(root_ / "out" / "feasibility.gp"));
}

TEST_F(SweepRunTest, ResumeRunsOnlyTheMissingCases) {
  ASSERT_EQ(RunQuietly(Options("out")), 0) << stderr_;
  const std::string full = ReadFile(root_ / "out" / "cases.csv");
  // As a run stopped after three rows, in the middle of the fourth.
  std::vector<std::string> lines;
  std::stringstream stream(full);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  const std::string cut = lines[0] + "\n" + lines[1] + "\n" + lines[5] + "\n" +
                          lines[10] + "\n" + lines[3].substr(0, 20);
  std::ofstream(root_ / "out" / "cases.csv", std::ios::binary) << cut;
  // Without --resume a non-empty folder is refused.
  EXPECT_EQ(RunQuietly(Options("out")), 2);
  EXPECT_THAT(stderr_, HasSubstr("--resume"));
  RunOptions o = Options("out");
  o.resume = true;
  o.quiet = false;
  ::testing::internal::CaptureStdout();
  const int code = RunQuietly(o);
  const std::string out = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0) << stderr_;
  EXPECT_THAT(out, HasSubstr("ran 8 cases"));
  const CasesTable t = Table("out");
  ASSERT_EQ(t.rows.size(), 11u);
  // The rows kept are those of the first run, untouched.
  EXPECT_EQ(JoinCsvLine(t.rows.at(0)), lines[1]);
  EXPECT_EQ(JoinCsvLine(t.rows.at(4)), lines[5]);
  // A resume of another sweep is refused.
  std::ofstream(sweep_, std::ios::app) << "period: 5\n";
  EXPECT_EQ(RunQuietly(o), 2);
  EXPECT_THAT(stderr_, HasSubstr("another sweep"));
}

TEST_F(SweepRunTest, FourShardsMergedEqualTheSingleRunApartFromTiming) {
  ASSERT_EQ(RunQuietly(Options("single")), 0) << stderr_;
  std::string dirs;
  for (int k = 0; k < 4; ++k) {
    RunOptions o = Options("shard_" + std::to_string(k));
    o.shard = std::to_string(k) + "/4";
    o.jobs = 1;
    ASSERT_EQ(RunQuietly(o), 0) << stderr_;
    dirs += (k ? "," : "") + o.output_dir;
  }
  RunOptions merge;
  merge.merge = dirs;
  merge.output_dir = (root_ / "merged").string();
  merge.plots = false;
  merge.quiet = true;
  ASSERT_EQ(RunQuietly(merge), 0) << stderr_;
  EXPECT_EQ(Untimed(Table("merged")), Untimed(Table("single")));
  // The same by a glob.
  merge.merge = (root_ / "shard_*").string();
  merge.output_dir = (root_ / "merged_glob").string();
  ASSERT_EQ(RunQuietly(merge), 0) << stderr_;
  EXPECT_EQ(Untimed(Table("merged_glob")), Untimed(Table("single")));
}

TEST_F(SweepRunTest, MergeRefusesAMissingShardByName) {
  std::string dirs;
  for (int k : {0, 1, 3}) {
    RunOptions o = Options("shard_" + std::to_string(k));
    o.shard = std::to_string(k) + "/4";
    ASSERT_EQ(RunQuietly(o), 0) << stderr_;
    dirs += (dirs.empty() ? "" : ",") + o.output_dir;
  }
  RunOptions merge;
  merge.merge = dirs;
  merge.output_dir = (root_ / "merged").string();
  merge.quiet = true;
  EXPECT_EQ(RunQuietly(merge), 2);
  EXPECT_THAT(stderr_, HasSubstr("shard 2/4 is missing"));
  EXPECT_FALSE(fs::exists(root_ / "merged"));
  // A folder that is not a shard is named.
  merge.merge = dirs + "," + (root_ / "nothing").string();
  EXPECT_EQ(RunQuietly(merge), 2);
  EXPECT_THAT(stderr_, HasSubstr("nothing"));
}

TEST_F(SweepRunTest, ContinuationSavesIterationsAndGivesTheSameControls) {
  ASSERT_EQ(RunQuietly(Options("on")), 0) << stderr_;
  RunOptions o = Options("off");
  o.continuation = false;
  ASSERT_EQ(RunQuietly(o), 0) << stderr_;
  const CasesTable on = Table("on"), off = Table("off");
  const int iterations = on.Column("iterations");
  const int start = on.Column("start");
  int continued = 0, saved = 0;
  for (int i = 0; i < 9; ++i) {
    const auto& a = on.rows.at(i);
    const auto& b = off.rows.at(i);
    EXPECT_EQ(b[start], "trims");
    if (a[start] != "trims") {
      ++continued;
      saved += std::stoi(b[iterations]) - std::stoi(a[iterations]);
      EXPECT_LE(std::stoi(a[iterations]), std::stoi(b[iterations])) << i;
    }
    for (const char* c :
         {"aileron_max_deg", "rudder_min_deg", "throttle_max"}) {
      EXPECT_NEAR(std::stod(a[on.Column(c)]), std::stod(b[on.Column(c)]), 1e-6)
          << i << " " << c;
    }
  }
  EXPECT_GT(continued, 0);
  EXPECT_GE(saved, 0);
}

}  // namespace
}  // namespace sweep_test
}  // namespace ifd
