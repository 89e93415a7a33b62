// Control limits in the aircraft file: the optional
// control_limits section of data/aircraft/*.yaml, read by the aircraft
// loader and resolved against the force law's controls
// (src/model/aircraft.cc, src/model/force_laws.cc). The values are checked
// against the numbers written in data/aircraft/a4d.yaml; bad entries must be
// refused with the file, line and key.
#include <memory>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/model/force_laws.h"
#include "tests/testing/a4d.h"

namespace ifd {
namespace control_limits_test {
namespace {

using ::testing::HasSubstr;

const std::string kA4dPath =
    std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml";

std::string A4dText() {
  std::string text, error;
  CHECK(ReadTextFile(kA4dPath, "aircraft file", &text, &error)) << error;
  return text;
}

// The 1-based line of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  CHECK(at != std::string::npos) << needle;
  int line = 1;
  for (size_t k = 0; k < at; ++k) line += text[k] == '\n';
  return line;
}

TEST(ControlLimitsTest, TheA4dFileGivesTheDocumentedLimits) {
  const AircraftModel& model = test::A4DModelFromFile();
  const std::vector<ControlInfo>& c = model.controls();
  EXPECT_DOUBLE_EQ(c[0].lower, -30 * kDegree);
  EXPECT_DOUBLE_EQ(c[0].upper, 30 * kDegree);
  EXPECT_DOUBLE_EQ(c[1].lower, -25 * kDegree);
  EXPECT_DOUBLE_EQ(c[1].upper, 20 * kDegree);
  EXPECT_DOUBLE_EQ(c[2].upper, 30 * kDegree);
  EXPECT_EQ(c[3].lower, 0.0);
  EXPECT_EQ(c[3].upper, 1.0);
  EXPECT_EQ(c[3].LimitKey(), "throttle");
  EXPECT_EQ(c[2].LimitKey(), "rudder_deg");
}

TEST(ControlLimitsTest, LowerNotBelowUpperIsRefusedWithFileLineAndKey) {
  std::string text = A4dText();
  const std::string good = "rudder_deg: [-30, 30]";
  const int line = LineOf(text, good);
  for (const char* bad : {"rudder_deg: [30, -30]", "rudder_deg: [5, 5]"}) {
    std::string patched = text;
    patched.replace(patched.find(good), good.size(), bad);
    std::unique_ptr<AircraftModel> model;
    std::string error;
    EXPECT_FALSE(ParseAircraftModel(patched, "a4d.yaml", &model, &error));
    EXPECT_THAT(error, HasSubstr("a4d.yaml:" + std::to_string(line) +
                                 ": control_limits.rudder_deg: lower "));
    EXPECT_THAT(error, HasSubstr("a limit needs lower < upper"));
  }
}

TEST(ControlLimitsTest, UnknownControlsAndBadValuesAreRefused) {
  const std::string text = A4dText();
  const std::string good = "throttle: [0, 1]";
  const struct {
    std::string entry, message;
  } rows[] = {
      {"flap_deg: [0, 40]",
       "control_limits.flap_deg: unknown control of A-4D "
       "(known: aileron_deg, elevator_deg, rudder_deg, "
       "throttle)"},
      {"throttle: [0]", "control_limits.throttle: must be [lower, upper]"},
      {"throttle: [0, .inf]",
       "control_limits.throttle: must be [lower, upper]"},
      {"throttle: [0, one]", "control_limits.throttle: must be [lower, upper]"},
  };
  for (const auto& row : rows) {
    std::string patched = text;
    patched.replace(patched.find(good), good.size(), row.entry);
    std::unique_ptr<AircraftModel> model;
    std::string error;
    EXPECT_FALSE(ParseAircraftModel(patched, "a4d.yaml", &model, &error))
        << row.entry;
    EXPECT_THAT(error,
                HasSubstr("a4d.yaml:" + std::to_string(LineOf(text, good)) +
                          ": " + row.message))
        << row.entry;
  }
}

}  // namespace
}  // namespace control_limits_test
}  // namespace ifd
