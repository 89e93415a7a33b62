// The boundary checks of Run() (src/app/run_common.h CheckNumericOptions,
// CheckProblemSize, CheckManeuverSpeeds) and the value ranges of the aircraft
// loader: every number from a flag or a file is finite and inside the range
// of src/core/input_limits.h, or the run stops with exit code 2 before any
// work.
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "gtest/gtest.h"
#include "ifd/app/run.h"
#include "ifd/app/run_common.h"
#include "ifd/core/input_limits.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/force_laws.h"

namespace ifd {
namespace run_checks_test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string CheckError(const RunOptions& options) {
  std::string error;
  if (CheckNumericOptions(options, &error)) return "";
  return error;
}

TEST(CheckNumericOptionsTest, DefaultsPass) {
  EXPECT_EQ(CheckError(RunOptions()), "");
}

// Each row sets one number of RunOptions to a bad value; the message must
// name the flag.
struct BadNumber {
  const char* flag;
  void (*set)(RunOptions*);
};

const BadNumber kBadNumbers[] = {
    {"--elements", [](RunOptions* o) { o->elements = -1; }},
    {"--elements", [](RunOptions* o) { o->elements = 1; }},
    {"--elements", [](RunOptions* o) { o->elements = 2147483647; }},
    {"--period", [](RunOptions* o) { o->period = kNaN; }},
    {"--period", [](RunOptions* o) { o->period = 1e300; }},
    {"--period", [](RunOptions* o) { o->period = -6; }},
    {"--tolerance", [](RunOptions* o) { o->tolerance = kInf; }},
    {"--tolerance", [](RunOptions* o) { o->tolerance = 0; }},
    {"--tolerance", [](RunOptions* o) { o->tolerance = kNaN; }},
    {"--max_iterations", [](RunOptions* o) { o->max_iterations = -1; }},
    {"--max_iterations", [](RunOptions* o) { o->max_iterations = 0; }},
    {"--threads", [](RunOptions* o) { o->threads = -2; }},
    {"--threads", [](RunOptions* o) { o->threads = 1 << 20; }},
    {"--sequencing_above", [](RunOptions* o) { o->sequencing_above = -1; }},
    {"--coarsening", [](RunOptions* o) { o->coarsening = 1; }},
    {"--coarsening", [](RunOptions* o) { o->coarsening = 0; }},
    {"--time", [](RunOptions* o) { o->time = kNaN; }},
    {"--speed", [](RunOptions* o) { o->speed = -5; }},
    {"--speed", [](RunOptions* o) { o->speed = kNaN; }},
    {"--speed", [](RunOptions* o) { o->speed = 1e-300; }},
    {"--gamma_deg", [](RunOptions* o) { o->gamma_deg = kNaN; }},
    {"--bank_deg", [](RunOptions* o) { o->bank_deg = kInf; }},
    {"--turn_rate_deg_s", [](RunOptions* o) { o->turn_rate_deg_s = kNaN; }},
    {"--load_factor", [](RunOptions* o) { o->load_factor = 0.5; }},
    {"--roll_rate_deg_s", [](RunOptions* o) { o->roll_rate_deg_s = -kInf; }},
    {"--roll_deg", [](RunOptions* o) { o->roll_deg = 1e300; }},
};

TEST(CheckNumericOptionsTest, EveryBadNumberIsNamed) {
  for (const BadNumber& row : kBadNumbers) {
    RunOptions options;
    row.set(&options);
    const std::string error = CheckError(options);
    EXPECT_NE(error.find(row.flag), std::string::npos)
        << row.flag << ": " << error;
  }
}

TEST(CheckNumericOptionsTest, RunRefusesBeforeAnyWork) {
  for (const BadNumber& row : kBadNumbers) {
    RunOptions options;
    options.output_dir = "/nonexistent/never/written";
    options.aircraft = "/nonexistent/aircraft.yaml";  // never reached
    row.set(&options);
    EXPECT_EQ(ifd::Run(options), kExitBadInput) << row.flag;
  }
}

TEST(CheckProblemSizeTest, RefusesWhatCannotFitInMemory) {
  std::string error;
  EXPECT_TRUE(CheckProblemSize(101, &error)) << error;
  // 1e9 elements at kBytesPerElement would need tens of terabytes.
  EXPECT_FALSE(CheckProblemSize(1000000000, &error));
  EXPECT_NE(error.find("--elements"), std::string::npos) << error;
  EXPECT_NE(error.find("GB"), std::string::npos) << error;
}

std::string ReadA4d() {
  std::ifstream in(IFD_SOURCE_DIR "/data/aircraft/a4d.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Replace(std::string text, const std::string& from,
                    const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(CheckManeuverSpeedsTest, LongHelicoidalPeriodUnderflowsTheSpeed) {
  std::unique_ptr<AircraftModel> model;
  std::string error;
  ASSERT_TRUE(ParseAircraftModel(ReadA4d(), "a4d", &model, &error)) << error;
  const ManeuverInfo* helix = FindManeuver("helicoidal_roll");
  ASSERT_NE(helix, nullptr);
  EXPECT_TRUE(CheckManeuverSpeeds(*helix->make(*model, 12.0), &error)) << error;
  EXPECT_FALSE(CheckManeuverSpeeds(*helix->make(*model, 1e300), &error));
  EXPECT_NE(error.find("--period"), std::string::npos) << error;
}

TEST(AircraftRangesTest, TinyOrHugeValuesAreRefusedWithTheirKey) {
  const std::string a4d = ReadA4d();
  struct Row {
    const char* from;
    const char* to;
    const char* key;
  };
  const Row rows[] = {
      {"mass_kg: 7973.26", "mass_kg: 1e-200", "mass_kg"},
      {"chord_m: 3.29184", "chord_m: 1e-200", "geometry.chord_m"},
      {"airspeed_m_s: 193.2432", "airspeed_m_s: 1e-300",
       "flight_condition.airspeed_m_s"},
      {"CLa: 3.50", "CLa: 1e300", "coefficients.CLa"},
      {"Cnr: -0.348", "Cnr: -1e7", "coefficients.Cnr"},
  };
  for (const Row& row : rows) {
    std::unique_ptr<AircraftModel> model;
    std::string error;
    EXPECT_FALSE(ParseAircraftModel(Replace(a4d, row.from, row.to), "a4d",
                                    &model, &error))
        << row.key;
    EXPECT_NE(error.find(row.key), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace run_checks_test
}  // namespace ifd
