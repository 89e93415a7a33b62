// Tests of a maneuver file's ends (maneuvers/files/end_trims.h,
// docs/maneuvers.md "Maneuvers between two trims"): the boundary form, its
// default, the trim specifications checked against the laws at t = 0 and
// t = T, and what a two-point file may not say. Each refusal names the
// file, line and key.
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "tests/maneuvers/maneuver_file_checks.h"

namespace ifd {
namespace end_trims_test {
namespace {

using test::Refusal;
using test::Replace;

// A level acceleration from 150 to 200 m/s over 30 s (lines numbered as
// the messages give them).
const char kValid[] =
    "name: acc\n"                                                   // 1
    "period_s: 30\n"                                                // 2
    "elements: 31\n"                                                // 3
    "speed_m_s: 150\n"                                              // 4
    "boundary: split\n"                                             // 5
    "start: {speed_m_s: 150, flight_path_deg: 0, heading_deg: 0, "  // 6
    "bank_deg: 0}\n"                                                //
    "end: {speed_m_s: 200, flight_path_deg: 0, heading_deg: 0, "    // 7
    "turn_rate_deg_s: 0}\n"                                         //
    "motion:\n"                                                     // 8
    "  position:\n"                                                 // 9
    "    - line: {velocity_m_s: [150, 0, 0]}\n"                     // 10
    "    - polynomial: {axis: x, coefficients: [0, 0, 0, 0, "       // 11
    "4.629629629629630e-3, -1.851851851851852e-4, "                 //
    "2.057613168724280e-6]}\n"                                      //
    "  roll_deg:\n"                                                 // 12
    "    - polynomial: {coefficients: [0]}\n"                       // 13
    "constraints:\n"                                                // 14
    "  - type: path\n"                                              // 15
    "  - type: roll_angle\n";                                       // 16

std::unique_ptr<Maneuver> MakeText(const std::string& text) {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(text, "test.yaml", "", &error);
  EXPECT_NE(file, nullptr) << error;
  if (file == nullptr) return nullptr;
  std::unique_ptr<Maneuver> m = file->Make(test::A4DModelFromFile(), 0, &error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

TEST(EndTrims, AValidTwoPointFileAndItsForms) {
  EXPECT_EQ(Refusal(kValid), "");
  std::unique_ptr<Maneuver> m = MakeText(kValid);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->boundary(), BoundaryForm::kSplit);
  m = MakeText(Replace(kValid, "boundary: split", "boundary: initial_value"));
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->boundary(), BoundaryForm::kInitialValue);
  // Without boundary: an end trim makes it split.
  m = MakeText(Replace(kValid, "boundary: split\n", ""));
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->boundary(), BoundaryForm::kSplit);
  // An even n is a two-point grid.
  EXPECT_EQ(Refusal(Replace(kValid, "elements: 31", "elements: 30")), "");
}

TEST(EndTrims, LawsThatDoNotMeetTheTrimsAreRefused) {
  EXPECT_REFUSED(Replace(kValid, "{speed_m_s: 200", "{speed_m_s: 210"),
                 "test.yaml:7: end.speed_m_s: the laws give 200 m/s at t = "
                 "30 s, not the trim's 210 m/s (tolerance 1e-06 relative)");
  EXPECT_REFUSED(Replace(kValid, "bank_deg: 0}", "bank_deg: 10}"),
                 "test.yaml:6: start.bank_deg: the laws give 0 deg at t = 0 "
                 "s, not the trim's 10 deg");
  EXPECT_REFUSED(
      Replace(kValid, "end: {speed_m_s: 200, flight_path_deg: 0",
              "end: {speed_m_s: 200, flight_path_deg: 5"),
      "test.yaml:7: end.flight_path_deg: the laws give 0 deg at t = 30 s");
  EXPECT_REFUSED(Replace(kValid,
                         "end: {speed_m_s: 200, flight_path_deg: 0, "
                         "heading_deg: 0",
                         "end: {speed_m_s: 200, flight_path_deg: 0, "
                         "heading_deg: 90"),
                 "test.yaml:7: end.heading_deg: the laws give 0 deg");
  EXPECT_REFUSED(Replace(kValid, "turn_rate_deg_s: 0}", "turn_rate_deg_s: 3}"),
                 "test.yaml:7: end.turn_rate_deg_s: the laws give 0 deg/s");
  // A heading differs by whole turns only: 360 deg is 0 deg.
  EXPECT_EQ(Refusal(Replace(kValid, "heading_deg: 0, bank",
                            "heading_deg: 360, "
                            "bank")),
            "");
}

TEST(EndTrims, HoverSpecifications) {
  const std::string start =
      "start: {speed_m_s: 150, flight_path_deg: 0, heading_deg: 0, "
      "bank_deg: 0}";
  EXPECT_REFUSED(Replace(kValid, start, "start: {hover: true}"),
                 "test.yaml:6: start.hover: the path's speed at t = 0 s is "
                 "150 m/s, not a hover");
  EXPECT_REFUSED(
      Replace(kValid, start, "start: {hover: true, speed_m_s: 150}"),
      "test.yaml:6: start.hover: a hover has no speed_m_s or flight_path_deg");
  EXPECT_REFUSED(Replace(kValid, start, "start: {hover: yes}"),
                 "test.yaml:6: start.hover: must be true");
}

TEST(EndTrims, WhatATwoPointFileMayNotSay) {
  EXPECT_REFUSED(Replace(kValid, "boundary: split", "boundary: sideways"),
                 "test.yaml:5: boundary: unknown boundary form 'sideways' "
                 "(use periodic, split or initial_value)");
  EXPECT_REFUSED(
      Replace(kValid, "period_s: 30", "period_s: unknown\nperiod_guess_s: 30"),
      "test.yaml:2: period_s: a maneuver between two trims "
      "(boundary: split) has a known duration");
  EXPECT_REFUSED(Replace(kValid, "speed_m_s: 150\n",
                         "speed_m_s: 150\noffset_m: [5250, 0, 0]\n"),
                 "test.yaml:5: offset_m: a maneuver between two trims has no "
                 "offset");
  EXPECT_REFUSED(Replace(kValid, "elements: 31", "elements: 1"),
                 "test.yaml:3: elements: must be a whole number in [2, ");
  EXPECT_REFUSED(Replace(kValid,
                         "start: {speed_m_s: 150, flight_path_deg: 0, "
                         "heading_deg: 0, bank_deg: 0}",
                         "start: {}"),
                 "test.yaml:6: start: an end trim needs at least one of");
  EXPECT_REFUSED(Replace(kValid, "  - type: roll_angle\n", ""),
                 "test.yaml:14: constraints: the constraints give path 3 = 3 "
                 "equations per element and node; a problem between two "
                 "trims needs 4, one per control");
  // Declared periodic, the same laws are refused, with the hint.
  EXPECT_REFUSED(Replace(kValid, "boundary: split", "boundary: periodic"),
                 "the velocity is not periodic: x_dot(0) = (150, 0, 0) m/s, "
                 "x_dot(T) = (200, 0, 0) m/s (T = 30 s); a maneuver between "
                 "two trims is posed with boundary: split");
}

// The turn between straight legs (a position term): its heading at T is
// the end trim's, and its parameters are checked.
TEST(EndTrims, TurnTermAndItsChecks) {
  const std::string turn =
      "name: turn\nperiod_s: 32\nelements: 61\nspeed_m_s: aircraft\n"
      "end: {heading_deg: 90, bank_deg: 0, turn_rate_deg_s: 0}\n"
      "motion:\n  position:\n"
      "    - turn: {change_deg: 90, start_s: 5, end_s: 26.8708, entry_s: 4}\n"
      "constraints:\n  - type: path\n  - type: symmetric_flight\n";
  EXPECT_EQ(Refusal(turn), "");
  EXPECT_REFUSED(Replace(turn, "heading_deg: 90", "heading_deg: 80"),
                 "test.yaml:5: end.heading_deg: the laws give 90 deg at t = "
                 "32 s, not the trim's 80 deg");
  EXPECT_REFUSED(Replace(turn, "entry_s: 4", "entry_s: 12"),
                 "motion.position[0].turn.entry_s: must be in (0, (end_s - "
                 "start_s) / 2], got 12");
  EXPECT_REFUSED(Replace(turn, "end_s: 26.8708", "end_s: 40"),
                 "motion.position[0].turn: needs 0 <= start_s < end_s <= T = "
                 "32, got 5 and 40");
  EXPECT_REFUSED(Replace(turn, "change_deg: 90", "change_deg: 0"),
                 "motion.position[0].turn.change_deg: must not be zero");
}

// heading_change_deg: a periodic maneuver up to a turn about the vertical;
// refused at 180 deg (singular), with a two-point boundary, and where the
// velocity does not close up to it.
TEST(EndTrims, HeadingChangeKey) {
  const std::string turn =
      "name: turn\nperiod_s: 32\nelements: 61\nspeed_m_s: aircraft\n"
      "heading_change_deg: 90\n"
      "motion:\n  position:\n"
      "    - turn: {change_deg: 90, start_s: 5, end_s: 26.8708, entry_s: 4}\n"
      "constraints:\n  - type: path\n  - type: symmetric_flight\n";
  EXPECT_EQ(Refusal(turn), "");
  EXPECT_REFUSED(Replace(turn, "heading_change_deg: 90",
                         "heading_change_deg: "
                         "-180"),
                 "test.yaml:5: heading_change_deg: -180 deg: a periodic "
                 "maneuver turned by 180 deg is singular");
  EXPECT_REFUSED(Replace(turn, "heading_change_deg: 90",
                         "heading_change_deg: 90\nboundary: split"),
                 "test.yaml:5: heading_change_deg: a heading change closes a "
                 "periodic maneuver in the turned frame");
  EXPECT_REFUSED(Replace(turn, "heading_change_deg: 90",
                         "heading_change_deg: "
                         "80"),
                 "motion.position: the velocity does not close up to the "
                 "heading change: x_dot(T) = ");
}

}  // namespace
}  // namespace end_trims_test
}  // namespace ifd
