// Tests of sweeps over maneuver files: the key-path syntax
// (maneuver.<key.path>, list items [k]), the patch of a maneuver file's
// text, the refusal of unknown and non-numeric keys with the sweep file,
// line and key before any solve, and end to end through ifd::Run: a case
// equals a direct single run of the maneuver file with that value written
// into it, two shards merged equal the single run, --resume refuses a
// changed maneuver file, continuation along a maneuver-file key.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/app/run.h"
#include "ifd/io/csv.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/study/sweep_output.h"
#include "ifd/study/sweep_spec.h"

namespace ifd {
namespace sweep_maneuver_file_test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const char kAircraftFile[] = IFD_SOURCE_DIR "/data/aircraft/a4d.yaml";
const char kHurdleHop[] = IFD_SOURCE_DIR "/data/maneuvers/hurdle_hop.yaml";
const char kStraightRoll[] =
    IFD_SOURCE_DIR "/data/maneuvers/straight_roll.yaml";
constexpr char kAmplitude[] =
    "maneuver.motion.position[1].cosine_bump.amplitude";
constexpr char kEnd[] = "maneuver.motion.position[1].cosine_bump.end_s";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(SweepKeyPathTest, Syntax) {
  std::string error;
  for (const char* good :
       {"period_s", "motion.position[1].cosine_bump.amplitude", "offset_m[0]",
        "a[0][2].b", "flight_condition.airspeed_m_s"}) {
    EXPECT_TRUE(CheckKeyPath(good, &error)) << good << ": " << error;
  }
  for (const char* bad : {"", ".a", "a.", "a..b", "a[", "a[]", "a[x]", "a[-1]",
                          "a]b", "a[0]b", "[0]"}) {
    EXPECT_FALSE(CheckKeyPath(bad, &error)) << bad;
    EXPECT_THAT(error, HasSubstr("is not a key path")) << bad;
  }
}

TEST(SweepKeyPathTest, PatchOfAManeuverFileKeepsLinesAndReachesDeepKeys) {
  const std::string text = ReadFile(kHurdleHop);
  std::string patched, error;
  ASSERT_TRUE(PatchYamlNumber(text, "motion.position[1].cosine_bump.amplitude",
                              -65.5, &patched, &error, "maneuver file"))
      << error;
  ASSERT_TRUE(PatchYamlNumber(patched, "motion.position[0].line.direction[2]",
                              3, &patched, &error, "maneuver file"))
      << error;
  ASSERT_TRUE(PatchYamlNumber(patched, "period_s", 12.25, &patched, &error,
                              "maneuver file"))
      << error;
  EXPECT_EQ(std::count(patched.begin(), patched.end(), '\n'),
            std::count(text.begin(), text.end(), '\n'));
  // Independently: the lines as written by hand.
  EXPECT_THAT(patched, HasSubstr("cosine_bump: {axis: z, amplitude: -65.5, "
                                 "start_s: 0, end_s: 10}"));
  EXPECT_THAT(patched, HasSubstr("line: {direction: [1, 0, 3]}"));
  double value = 0;
  ASSERT_TRUE(ReadYamlNumber(patched,
                             "motion.position[1].cosine_bump.amplitude", &value,
                             &error, "maneuver file"));
  EXPECT_EQ(value, -65.5);
  // The loader reads the patched period.
  const std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(patched, "hop", "", &error);
  ASSERT_NE(file, nullptr) << error;
  EXPECT_EQ(file->period(), 12.25);
  // What is there instead, named.
  EXPECT_FALSE(PatchYamlNumber(text, "motion.position[2].line", 1, &patched,
                               &error, "maneuver file"));
  EXPECT_THAT(error, HasSubstr("the maneuver file has no key "
                               "motion.position[2].line (motion.position is a "
                               "list of 2 items)"));
  EXPECT_FALSE(PatchYamlNumber(text, "motion.position[1].cosine_bump.height", 1,
                               &patched, &error, "maneuver file"));
  EXPECT_THAT(error, HasSubstr("(motion.position[1].cosine_bump is a mapping "
                               "of axis, amplitude, start_s, end_s)"));
  EXPECT_FALSE(
      PatchYamlNumber(text, "speed_m_s", 1, &patched, &error, "maneuver file"));
  EXPECT_THAT(error, HasSubstr("the maneuver file's speed_m_s is not a plain "
                               "number (it is 'aircraft')"));
  EXPECT_FALSE(PatchYamlNumber(text, "motion.position[1]", 1, &patched, &error,
                               "maneuver file"));
  EXPECT_THAT(error, HasSubstr("is not a plain number (it is a mapping)"));
  EXPECT_FALSE(PatchYamlNumber(text, "motion.position[0].line.direction", 1,
                               &patched, &error, "maneuver file"));
  EXPECT_THAT(error, HasSubstr("(it is a list of 3 items)"));
  EXPECT_FALSE(PatchYamlNumber("a: '5'\n", "a", 1, &patched, &error));
  EXPECT_THAT(error, HasSubstr("not a plain number (it is the quoted text"));
}

TEST(SweepManeuverSpecTest, ManeuverFileAndKeysAreRead) {
  SweepSpec spec;
  std::string error;
  ASSERT_TRUE(ParseSweep(std::string("maneuver_file: ../maneuvers/hop.yaml\n"
                                     "vary:\n  ") +
                             kAmplitude + ": [-20, -40]\n" + "  " + kEnd +
                             ": [6, 8]\n",
                         "sweeps/s.yaml", &spec, &error))
      << error;
  EXPECT_EQ(spec.maneuver.file, "sweeps/../maneuvers/hop.yaml");
  EXPECT_EQ(spec.maneuver.name, "");
  ASSERT_EQ(spec.parameters.size(), 2u);
  EXPECT_EQ(spec.parameters[0].kind, SweepParameterKind::kManeuverKey);
  EXPECT_EQ(spec.parameters[0].key, "motion.position[1].cosine_bump.amplitude");
  EXPECT_EQ(spec.parameters[1].line, 4);
  EXPECT_EQ(spec.parameters[1].path, std::string("vary.") + kEnd);
  EXPECT_EQ(spec.NumCases(), 4);
  // A plain name is a shipped file's, kept as it is.
  ASSERT_TRUE(ParseSweep("maneuver_file: hurdle_hop\ncases: [{period: 9}]\n",
                         "sweeps/s.yaml", &spec, &error));
  EXPECT_EQ(spec.maneuver.file, "hurdle_hop");
}

TEST(SweepManeuverSpecTest, FileErrorsNameFileLineAndKey) {
  SweepSpec spec;
  std::string error;
  EXPECT_FALSE(ParseSweep(
      "maneuver: hurdle_hop\nmaneuver_file: x.yaml\ncases: [{period: 9}]\n",
      "s.yaml", &spec, &error));
  EXPECT_THAT(error, HasSubstr("s.yaml:2: maneuver: give exactly one of"));
  EXPECT_FALSE(ParseSweep("cases: [{period: 9}]\n", "s.yaml", &spec, &error));
  EXPECT_THAT(error, HasSubstr("s.yaml:1: maneuver: give exactly one of"));
  EXPECT_FALSE(
      ParseSweep("maneuver: hurdle_hop\nvary:\n"
                 "  maneuver.motion.position[x].a: [1]\n",
                 "s.yaml", &spec, &error));
  EXPECT_THAT(error, HasSubstr("s.yaml:3: vary.maneuver.motion.position[x].a: "
                               "'motion.position[x].a' is not a key path"));
  // The period (n) by the sweep and by the file's key.
  EXPECT_FALSE(
      ParseSweep("maneuver: hurdle_hop\nperiod: 8\nvary:\n"
                 "  maneuver.period_s: [9, 10]\n",
                 "s.yaml", &spec, &error));
  EXPECT_THAT(error, HasSubstr("s.yaml:4: vary.maneuver.period_s: the sweep "
                               "also gives period"));
  EXPECT_FALSE(
      ParseSweep("maneuver: hurdle_hop\nvary:\n"
                 "  maneuver.elements: [31]\n"
                 "cases:\n  - {elements: 41}\n",
                 "s.yaml", &spec, &error));
  EXPECT_THAT(error, HasSubstr("s.yaml:3: vary.maneuver.elements: the sweep "
                               "also gives elements"));
}

// The shipped sweep files parse, and their file keys are numbers of the
// files they name.
TEST(SweepManeuverSpecTest, ShippedSweepsAndTheirKeys) {
  int files = 0;
  for (const auto& entry :
       fs::directory_iterator(IFD_SOURCE_DIR "/data/sweeps")) {
    SCOPED_TRACE(entry.path().string());
    SweepSpec spec;
    std::string error;
    ASSERT_TRUE(ReadSweepFile(entry.path().string(), &spec, &error)) << error;
    ++files;
    EXPECT_GE(spec.NumCases(), 50);
    EXPECT_LE(spec.NumCases(), 250);
    const std::string maneuver = spec.maneuver.file.empty()
                                     ? ShippedManeuverFile(spec.maneuver.name)
                                     : spec.maneuver.file;
    for (const SweepParameter& p : spec.parameters) {
      double value = 0;
      if (p.kind == SweepParameterKind::kAircraftKey) {
        EXPECT_TRUE(
            ReadYamlNumber(ReadFile(spec.aircraft), p.key, &value, &error))
            << error;
      } else if (p.kind == SweepParameterKind::kManeuverKey) {
        EXPECT_TRUE(ReadYamlNumber(ReadFile(maneuver), p.key, &value, &error,
                                   "maneuver file"))
            << error;
      }
    }
  }
  EXPECT_GE(files, 2);
}

// End to end through Run.
class SweepManeuverRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    root_ = fs::temp_directory_path() /
            ("ifd_sweep_maneuver_test_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++));
    fs::remove_all(root_);
    ASSERT_TRUE(fs::create_directories(root_));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  // A sweep file in root_ of `body` (after the aircraft line).
  std::string WriteSweep(const std::string& name, const std::string& body) {
    const std::string path = (root_ / name).string();
    std::ofstream(path) << "aircraft: " << kAircraftFile << "\n" << body;
    return path;
  }
  RunOptions Options(const std::string& sweep, const std::string& out) const {
    RunOptions o;
    o.sweep = sweep;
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
  static std::vector<std::vector<std::string>> Untimed(const CasesTable& t) {
    std::vector<std::vector<std::string>> rows;
    const int seconds = t.Column("seconds");
    for (auto [index, fields] : t.rows) {
      fields[seconds] = "";
      rows.push_back(fields);
    }
    return rows;
  }
  // The controls (aileron .. throttle) of every element of an inverse
  // run's elements.csv.
  static std::vector<std::vector<double>> Controls(const fs::path& dir) {
    CsvTable table;
    std::string error;
    EXPECT_TRUE(ReadCsv((dir / "elements.csv").string(), &table, &error))
        << error;
    std::vector<std::vector<double>> controls;
    for (const std::vector<double>& row : table.rows) {
      std::vector<double> c;
      for (const char* name : {"aileron", "elevator", "rudder", "throttle"}) {
        const int k = table.Column(name);
        EXPECT_GE(k, 0) << name;
        if (k >= 0) c.push_back(row[k]);
      }
      controls.push_back(c);
    }
    return controls;
  }
  // A direct single run (--maneuver_file) of `maneuver_text`, n = 31.
  std::vector<std::vector<double>> DirectRun(const std::string& maneuver_text,
                                             const std::string& name) {
    const fs::path file = root_ / (name + ".yaml");
    std::ofstream(file) << maneuver_text;
    RunOptions o;
    o.aircraft = kAircraftFile;
    o.maneuver_file = file.string();
    o.elements = 31;
    o.threads = 1;
    o.validate = false;
    o.plots = false;
    o.quiet = true;
    o.output_dir = (root_ / ("direct_" + name)).string();
    EXPECT_EQ(RunQuietly(o), 0) << stderr_;
    return Controls(o.output_dir);
  }
  static void ExpectNear(const std::vector<std::vector<double>>& a,
                         const std::vector<std::vector<double>>& b,
                         double tolerance, const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    ASSERT_FALSE(a.empty()) << what;
    double largest = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].size(), b[i].size());
      for (size_t k = 0; k < a[i].size(); ++k) {
        largest = std::max(largest, std::abs(a[i][k] - b[i][k]));
      }
    }
    EXPECT_LE(largest, tolerance) << what;
  }
  fs::path root_;
  std::string stderr_;
};

// A sweep of the shipped slalom over the airspeed: its path's displacement
// over the period (V T along i_1) is not stated in the file but given by the
// path, so every case solves. A sweep of which no case converges fails
// (exit 1, with the first case's reason), though it writes its folder.
TEST_F(SweepManeuverRunTest,
       SpeedSweepOfTheSlalomSolvesAndAllFailedIsAFailure) {
  const std::string slalom =
      WriteSweep("slalom.yaml",
                 "maneuver: slalom\nelements: 31\nvary:\n"
                 "  aircraft.flight_condition.airspeed_m_s: [180, 200]\n");
  RunOptions o = Options(slalom, "slalom");
  ASSERT_EQ(RunQuietly(o), 0) << stderr_;
  const CasesTable t = Table("slalom");
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& [index, fields] : t.rows) {
    EXPECT_EQ(fields[t.Column("converged")], "1") << index;
  }
  o = Options(slalom, "slalom_one_iteration");
  o.max_iterations = 1;
  EXPECT_EQ(RunQuietly(o), 1);
  EXPECT_THAT(stderr_, HasSubstr("sweep: none of the 2 cases converged (case "
                                 "1: "));
  EXPECT_TRUE(fs::exists(root_ / "slalom_one_iteration" / "cases.csv"));
}

// A sweep of a maneuver between two trims: its grid may be even, and each
// case solves the split form (the level acceleration over the mass).
TEST_F(SweepManeuverRunTest, TwoPointManeuverFileSweeps) {
  const std::string sweep =
      WriteSweep("accelerate.yaml",
                 "maneuver: level_acceleration\nelements: 30\nvary:\n"
                 "  aircraft.mass_kg: [7973.26, 8500]\n");
  const RunOptions o = Options(sweep, "accelerate");
  ASSERT_EQ(RunQuietly(o), 0) << stderr_;
  const CasesTable t = Table("accelerate");
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& [index, fields] : t.rows) {
    EXPECT_EQ(fields[t.Column("converged")], "1") << index;
    EXPECT_LE(std::atoi(fields[t.Column("iterations")].c_str()), 4) << index;
  }
}

// A case whose maneuver-file key has the value v equals a direct run of the
// maneuver file with v written into it (by a regular expression here, not
// the sweep's patch), to 1e-10 in the controls: the period of the straight
// roll, and the height and duration of the hurdle-hop's bump.
TEST_F(SweepManeuverRunTest, CasesEqualDirectRunsOfTheEditedFile) {
  const std::string roll = WriteSweep(
      "roll.yaml", std::string("maneuver_file: ") + kStraightRoll +
                       "\nelements: 31\nvary:\n  maneuver.period_s: [4, 8]\n");
  RunOptions o = Options(roll, "roll");
  o.keep_cases = true;
  o.continuation = false;  // each case from its trims, as a direct run
  ASSERT_EQ(RunQuietly(o), 0) << stderr_;
  const std::string roll_text = ReadFile(kStraightRoll);
  ASSERT_THAT(roll_text, HasSubstr("\nperiod_s: 6\n"));
  const double periods[] = {4, 8};
  for (int i = 0; i < 2; ++i) {
    const std::string edited =
        std::regex_replace(roll_text, std::regex("\nperiod_s: 6\n"),
                           "\nperiod_s: " + SweepNumber(periods[i]) + "\n");
    ExpectNear(Controls(root_ / "roll" / ("case_" + std::to_string(i))),
               DirectRun(edited, "roll_" + std::to_string(i)), 1e-10,
               "period " + SweepNumber(periods[i]));
  }
  // The cases differ from each other (the key acts).
  const CasesTable t = Table("roll");
  EXPECT_NE(t.rows.at(0)[t.Column("aileron_max_deg")],
            t.rows.at(1)[t.Column("aileron_max_deg")]);
  EXPECT_EQ(t.rows.at(1)[t.Column("maneuver.period_s")], "8");

  // Deep keys of a shipped file found by name.
  const std::string hop = WriteSweep(
      "hop.yaml", std::string("maneuver: hurdle_hop\n"
                              "elements: 31\nvary:\n  ") +
                      kAmplitude + ": [-25]\n  " + kEnd + ": [7, 9.5]\n");
  o = Options(hop, "hop");
  o.keep_cases = true;
  o.continuation = false;
  ASSERT_EQ(RunQuietly(o), 0) << stderr_;
  const std::string hop_text = ReadFile(kHurdleHop);
  const std::regex bump("amplitude: -40, start_s: 0, end_s: 10");
  ASSERT_TRUE(std::regex_search(hop_text, bump));
  const char* ends[] = {"7", "9.5"};
  for (int i = 0; i < 2; ++i) {
    const std::string edited = std::regex_replace(
        hop_text, bump,
        std::string("amplitude: -25, start_s: 0, end_s: ") + ends[i]);
    ExpectNear(Controls(root_ / "hop" / ("case_" + std::to_string(i))),
               DirectRun(edited, std::string("hop_") + std::to_string(i)),
               1e-10, std::string("end_s ") + ends[i]);
  }
}

TEST_F(SweepManeuverRunTest, UnknownAndNonNumericKeysAreRefusedBeforeAnySolve) {
  struct Bad {
    std::string key, message;
  };
  const std::vector<Bad> bad = {
      {"maneuver.motion.position[1].cosine_bump.height",
       "no key motion.position[1].cosine_bump.height"},
      {"maneuver.motion.position[3].line.start_m[0]",
       "(motion.position is a list of 2 items)"},
      {"maneuver.speed_m_s", "not a plain number (it is 'aircraft')"},
      {"maneuver.motion.roll_deg", "not a plain number (it is a list of 1"},
  };
  for (const Bad& b : bad) {
    const std::string sweep =
        WriteSweep("bad.yaml",
                   "maneuver: hurdle_hop\nelements: 31\nvary:\n"
                   "  maneuver.period_s: [9, 10]\n  " +
                       b.key + ": [1, 2]\n");
    RunOptions o = Options(sweep, "out");
    EXPECT_EQ(RunQuietly(o), 2) << b.key;
    EXPECT_THAT(stderr_, HasSubstr(sweep + ":6: vary." + b.key + ": "))
        << b.key;
    EXPECT_THAT(stderr_, HasSubstr(b.message)) << b.key;
    EXPECT_THAT(stderr_, HasSubstr("hurdle_hop.yaml)")) << b.key;
    EXPECT_FALSE(fs::exists(root_ / "out")) << b.key;
  }
  // In an explicit case too, and the aircraft's keys with their line.
  std::string sweep =
      WriteSweep("bad.yaml",
                 "maneuver: hurdle_hop\ncases:\n  - {period: 9}\n"
                 "  - {maneuver.name: 3}\n");
  EXPECT_EQ(RunQuietly(Options(sweep, "out")), 2);
  EXPECT_THAT(stderr_,
              HasSubstr(sweep + ":5: cases[1].maneuver.name: the maneuver "
                                "file's name is not a plain number"));
  sweep = WriteSweep("bad.yaml",
                     "maneuver: hurdle_hop\nvary:\n  aircraft.mass: [1]\n");
  EXPECT_EQ(RunQuietly(Options(sweep, "out")), 2);
  EXPECT_THAT(stderr_, HasSubstr(sweep + ":4: vary.aircraft.mass: the aircraft "
                                         "file has no key mass"));
  // A registered maneuver has no file keys; an unknown shipped name.
  sweep = WriteSweep("bad.yaml",
                     "maneuver: straight_roll\nvary:\n  maneuver.period_s: "
                     "[4]\n");
  EXPECT_EQ(RunQuietly(Options(sweep, "out")), 2);
  EXPECT_THAT(stderr_, HasSubstr(sweep + ":4: vary.maneuver.period_s: the "
                                         "maneuver straight_roll is a "
                                         "registered (C++) maneuver"));
  sweep = WriteSweep("bad.yaml",
                     "\nmaneuver_file: hurdle_hops\ncases: [{period: 9}]\n");
  EXPECT_EQ(RunQuietly(Options(sweep, "out")), 2);
  EXPECT_THAT(stderr_, HasSubstr(sweep + ":3: maneuver_file: hurdle_hops: no "
                                         "shipped maneuver file"));
  EXPECT_FALSE(fs::exists(root_ / "out"));
}

// The hurdle-hop over its bump's duration and height (2 x 3 cases, two
// chains along the height) plus an explicit case whose bump ends after the
// period (its key quoted: in a flow mapping [ ] are YAML's).
class SweepManeuverShardTest : public SweepManeuverRunTest {
 protected:
  void SetUp() override {
    SweepManeuverRunTest::SetUp();
    maneuver_ = (root_ / "hop_maneuver.yaml").string();
    fs::copy_file(kHurdleHop, maneuver_);
    sweep_ =
        WriteSweep("hop.yaml", std::string("maneuver_file: hop_maneuver.yaml\n"
                                           "elements: 31\nvary:\n  ") +
                                   kEnd + ": [6, 10]\n  " + kAmplitude +
                                   ": [-20, -40, -60]\ncases:\n  - {\"" + kEnd +
                                   "\": 12}\n" + "limits: {elevator: 25}\n");
  }
  std::string maneuver_, sweep_;
};

TEST_F(SweepManeuverShardTest, TwoShardsMergedEqualTheSingleRun) {
  ASSERT_EQ(RunQuietly(Options(sweep_, "single")), 0) << stderr_;
  const CasesTable single = Table("single");
  ASSERT_EQ(single.rows.size(), 7u);
  const int converged = single.Column("converged");
  const int start = single.Column("start");
  int continued = 0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(single.rows.at(i)[converged], "1") << i;
    continued += single.rows.at(i)[start] != "trims";
  }
  EXPECT_GT(continued, 0);  // the warm start along the amplitude chains
  // The failed case: the loader's own message about the patched file.
  EXPECT_EQ(single.rows.at(6)[converged], "0");
  EXPECT_THAT(single.rows.at(6)[single.Column("failure")],
              HasSubstr("hop_maneuver.yaml with "
                        "motion.position[1].cosine_bump.end_s = 12:"));
  EXPECT_THAT(single.rows.at(6)[single.Column("failure")],
              HasSubstr("needs 0 <= start_s < end_s <= T = 10 s"));
  std::string dirs;
  for (int k = 0; k < 2; ++k) {
    RunOptions o = Options(sweep_, "shard_" + std::to_string(k));
    o.shard = std::to_string(k) + "/2";
    o.jobs = 1;
    ASSERT_EQ(RunQuietly(o), 0) << stderr_;
    EXPECT_LT(Table("shard_" + std::to_string(k)).rows.size(), 7u);
    dirs += (k ? "," : "") + o.output_dir;
  }
  RunOptions merge;
  merge.merge = dirs;
  merge.output_dir = (root_ / "merged").string();
  merge.plots = false;
  merge.quiet = true;
  ASSERT_EQ(RunQuietly(merge), 0) << stderr_;
  EXPECT_EQ(Table("merged").columns, single.columns);
  EXPECT_EQ(Untimed(Table("merged")), Untimed(single));
}

TEST_F(SweepManeuverShardTest, ResumeCompletesAndRefusesAChangedManeuverFile) {
  ASSERT_EQ(RunQuietly(Options(sweep_, "full")), 0) << stderr_;
  // As a run stopped after its first chain (cases 0-2, so that the rows
  // run again are those of the full run, continuation included).
  std::vector<std::string> lines;
  std::stringstream stream(ReadFile(root_ / "full" / "cases.csv"));
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  fs::create_directories(root_ / "cut");
  fs::copy_file(root_ / "full" / "sweep.json", root_ / "cut" / "sweep.json");
  std::ofstream(root_ / "cut" / "cases.csv", std::ios::binary)
      << lines[0] << "\n"
      << lines[1] << "\n"
      << lines[2] << "\n"
      << lines[3] << "\n";
  RunOptions o = Options(sweep_, "cut");
  o.resume = true;
  ASSERT_EQ(RunQuietly(o), 0) << stderr_;
  EXPECT_EQ(Untimed(Table("cut")), Untimed(Table("full")));
  // The maneuver file is part of the sweep: once it changes, the folder
  // holds another sweep.
  std::ofstream(maneuver_, std::ios::app) << "# edited\n";
  EXPECT_EQ(RunQuietly(o), 2);
  EXPECT_THAT(stderr_, HasSubstr("another sweep (its maneuver_text differs)"));
}

}  // namespace
}  // namespace sweep_maneuver_file_test
}  // namespace ifd
