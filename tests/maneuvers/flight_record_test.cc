// Trajectories from data (maneuvers/files/flight_record.h, --trajectory): the
// record reader's checks, the periodic fit against a closed form, and the
// round trip: the straight roll's controls flown by the direct
// problem, the flown nodes written as a record, the record inverted as a
// redundant problem (x, y, z, roll, pitch, heading: 6 outputs per node for
// 4 controls) gives the controls back.
#include "ifd/maneuvers/files/flight_record.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/direct/direct.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/straight_roll.h"
#include "tests/testing/a4d.h"

namespace ifd {
namespace flight_record_test {
namespace {

using ::testing::HasSubstr;

InverseOptions Quiet() {
  InverseOptions options;
  options.print_iterations = false;
  return options;
}

std::string Parse(const std::string& text, FlightRecord* record) {
  std::string error;
  if (ParseFlightRecord(text, "rec.csv", record, &error)) return "";
  return error;
}

const char kGood[] =
    "t,x,y,z,roll\n"
    "0,0,0,0,0\n"
    "1,100,0,0,90\n"
    "2,200,0,0,180\n"
    "3,300,0,0,-90\n"
    "4,400,0,0,0\n";

TEST(FlightRecordTest, ReadsColumnsShiftsTimeAndUnwrapsAngles) {
  FlightRecord r;
  const std::string text =
      "\xEF\xBB\xBFt,x,y,z,roll,heading\n"
      "10,0,0,-1000,170,0\n"
      "11,100,0,-1000,-170,10\n"
      "12,200,0,-1000,-90,0\n"
      "13,300,0,-1000,10,350\n"
      "14,400,0,-1000,170,0\n";
  ASSERT_EQ(Parse(text, &r), "");
  EXPECT_EQ(r.rows(), 5);
  EXPECT_DOUBLE_EQ(r.t.front(), 0.0);
  EXPECT_DOUBLE_EQ(r.period(), 4.0);
  EXPECT_TRUE(r.has[kRoll] && r.has[kHeading]);
  EXPECT_FALSE(r.has[kPitch] || r.has[kAirspeed]);
  // -170 after 170 is 190; -90 then 270; 10 then 370, 170 then 530 (one
  // turn over the period).
  EXPECT_NEAR(r.value[kRoll][1], 190 * kDegree, 1e-14);
  EXPECT_NEAR(r.value[kRoll][2], 270 * kDegree, 1e-14);
  EXPECT_NEAR(r.value[kRoll][3], 370 * kDegree, 1e-13);
  EXPECT_NEAR(r.value[kRoll][4], 530 * kDegree, 1e-13);
  EXPECT_NEAR(r.value[kHeading][3], -10 * kDegree, 1e-14);
  EXPECT_DOUBLE_EQ(r.value[kZ][0], -1000.0);
}

TEST(FlightRecordTest, BadFilesAreRefusedWithTheFileAndTheProblem) {
  FlightRecord r;
  ASSERT_EQ(Parse(kGood, &r), "");
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"t,x,y,roll\n0,0,0,0\n1,1,0,0\n2,2,0,0\n3,3,0,0\n",
       "rec.csv: line 1: missing column(s) z"},
      {"x,y,z,roll\n0,0,0,0\n1,0,0,0\n2,0,0,0\n3,0,0,0\n",
       "missing column(s) t"},
      {"t,x,y,z\n0,0,0,0\n1,1,0,0\n2,2,0,0\n3,3,0,0\n",
       "neither roll nor heading"},
      {"t,x,y,z,roll,alpha\n0,0,0,0,0,0\n", "unknown column 'alpha'"},
      {"t,x,y,z,roll\n0,0,0,0,0\n1,1,0,0,0\n1,2,0,0,0\n3,3,0,0,0\n",
       "line 4: t = 1 s does not increase"},
      {"t,x,y,z,roll\n0,0,0,0,0\n2,1,0,0,0\n1,2,0,0,0\n3,3,0,0,0\n",
       "line 4: t = 1 s does not increase"},
      {"t,x,y,z,roll\n0,0,0,0,0\n1,1,0,0,0\n", "2 data rows"},
      {"t,x,y,z,roll\n0,0,0,0,0\n1,1,0,0,40\n2,2,0,0,80\n3,3,0,0,120\n",
       "the roll does not close"},
      {"t,x,y,z,roll,pitch\n0,0,0,0,0,0\n1,1,0,0,0,90\n2,2,0,0,0,0\n"
       "3,3,0,0,0,0\n",
       "line 3: pitch = 90 deg"},
      {"t,x,y,z,roll,airspeed\n0,0,0,0,0,100\n1,1,0,0,0,0\n2,2,0,0,0,100\n"
       "3,3,0,0,0,100\n",
       "line 3: airspeed = 0 m/s is outside"},
      {"t,x,y,z,roll\n0,0,0,0,0\n1,abc,0,0,0\n2,2,0,0,0\n3,3,0,0,0\n",
       "rec.csv"},
  };
  for (const Case& c : cases) {
    FlightRecord bad;
    const std::string error = Parse(c.text, &bad);
    EXPECT_THAT(error, HasSubstr(c.expected)) << c.text;
    EXPECT_THAT(error, HasSubstr("rec.csv")) << c.text;
  }
  // Too few rows for the grid.
  std::string error;
  EXPECT_TRUE(CheckRecordForGrid(r, 3, &error));
  EXPECT_FALSE(CheckRecordForGrid(r, 5, &error));
  EXPECT_THAT(error, HasSubstr("5 data rows are too few for a grid of 5"));
  // An unreadable file names itself.
  EXPECT_FALSE(ReadFlightRecord("/nonexistent/rec.csv", &r, &error));
  EXPECT_THAT(error, HasSubstr("/nonexistent/rec.csv"));
}

// A record whose velocity does not return is named (the run warns): an
// acceleration from 150 to 200 m/s; a steady one closes.
TEST(FlightRecordTest, ARecordThatDoesNotCloseIsNamed) {
  std::string accelerating = "t,x,y,z,roll\n", steady = accelerating;
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.5 * i, T = 20.0;
    const double x =
        150 * t + 50 * (t * t * t / (T * T) - t * t * t * t / (2 * T * T * T));
    accelerating += std::to_string(t) + "," + std::to_string(x) + ",0,0,0\n";
    steady += std::to_string(t) + "," + std::to_string(150 * t) + ",0,0,0\n";
  }
  FlightRecord a, b;
  ASSERT_EQ(Parse(accelerating, &a), "");
  ASSERT_EQ(Parse(steady, &b), "");
  EXPECT_THAT(RecordClosureWarning(a),
              HasSubstr("rec.csv: the record does not close: its velocity is "
                        "(150"));
  EXPECT_EQ(RecordClosureWarning(b), "");
}

TEST(PeriodicFitTest, RecoversATrigonometricPolynomialWithDrift) {
  // y = 1 + 3 t / T + 0.5 cos(2 pi t / T) - 2 sin(4 pi t / T) on irregular
  // times: the fit is exact, its rates are the closed form's.
  const double T = 7.0;
  std::vector<double> t, y;
  for (int i = 0; i <= 40; ++i) {
    const double s = T * (i + 0.3 * std::sin(1.7 * i)) / 40.0;
    t.push_back(std::min(std::max(s, 0.0), T));
    const double w = 2 * kPi / T;
    y.push_back(1 + 3 * t.back() / T + 0.5 * std::cos(w * t.back()) -
                2 * std::sin(2 * w * t.back()));
  }
  const PeriodicFit fit(t, y, T, 4, nullptr);
  const double w = 2 * kPi / T;
  for (double s : {0.0, 1.3, 3.5, 6.99}) {
    EXPECT_NEAR(fit.Value(s),
                1 + 3 * s / T + 0.5 * std::cos(w * s) - 2 * std::sin(2 * w * s),
                1e-12);
    EXPECT_NEAR(fit.Rate(s),
                3 / T - 0.5 * w * std::sin(w * s) - 4 * w * std::cos(2 * w * s),
                1e-11);
    EXPECT_NEAR(
        fit.Acceleration(s),
        -0.5 * w * w * std::cos(w * s) + 8 * w * w * std::sin(2 * w * s),
        1e-10);
  }
  EXPECT_NEAR(fit.drift(), 3.0, 1e-12);
  const double fixed = 3.0;
  EXPECT_NEAR(PeriodicFit(t, y, T, 4, &fixed).Value(2.0), fit.Value(2.0),
              1e-12);
  // Generalized cross-validation: two harmonics under noise of 1 % of
  // their amplitude on 200 rows are found among 16 (and the fit is within
  // the noise of the noise-free law).
  std::mt19937 rng(1700);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> tn, yn;
  for (int i = 0; i <= 200; ++i) {
    tn.push_back(T * i / 200.0);
    const double s = tn.back();
    yn.push_back(1 + 3 * s / T + 0.5 * std::cos(w * s) -
                 2 * std::sin(2 * w * s) + noise(rng));
  }
  const PeriodicFit cv = PeriodicFit::ByCrossValidation(tn, yn, T, 16, nullptr);
  EXPECT_EQ(cv.harmonics(), 2);
  EXPECT_NEAR(
      cv.Value(2.0),
      1 + 3 * 2.0 / T + 0.5 * std::cos(w * 2.0) - 2 * std::sin(2 * w * 2.0),
      0.01);
  EXPECT_EQ(RecordHarmonics(62), 14);
  EXPECT_EQ(RecordHarmonics(1000), 16);
  EXPECT_EQ(RecordHarmonics(5), 1);
}

// The round trip: straight roll n = 61 -> controls -> direct problem ->
// record of the flown nodes -> inverse of the record (soft form, 6 outputs
// per node) -> the controls to 1e-6 rad.
TEST(FlightRecordTest, RoundTripOfTheStraightRollGivesTheControlsBack) {
  const AircraftModel& model = test::A4DModelFromFile();
  const int n = 61;
  const std::unique_ptr<Maneuver> roll = MakeStraightRoll(
      model.reference_speed(), StraightRollMotion::kDefaultPeriod);
  InverseSolution nominal;
  std::string error;
  ASSERT_TRUE(SolveInverse(model, *roll, n, Quiet(), &nominal, &error))
      << error;
  ASSERT_TRUE(nominal.converged);
  std::vector<Eigen::Vector4d> controls;
  for (int i = 0; i < n; ++i)
    controls.push_back(nominal.trajectory.controls(i));
  Trajectory flown;
  DirectReport report;
  ASSERT_TRUE(SolveDirect(model, nominal.trajectory.t, controls,
                          nominal.trajectory.nodes[0], DirectOptions(), &flown,
                          &report, &error))
      << error;
  FlightRecord record;
  ASSERT_TRUE(
      ParseFlightRecord(FlightRecordCsv(flown), "flown.csv", &record, &error))
      << error;
  ASSERT_EQ(record.rows(), n + 1);
  EXPECT_TRUE(record.has[kPitch] && record.has[kHeading]);
  const std::unique_ptr<Maneuver> inverse =
      MakeRecordedManeuver(model, record, &error);
  ASSERT_NE(inverse, nullptr) << error;
  EXPECT_EQ(inverse->constraints().size(), 4u);  // path, roll, pitch, heading
  EXPECT_NEAR(inverse->period(), StraightRollMotion::kDefaultPeriod, 1e-12);
  InverseSolution back;
  ASSERT_TRUE(SolveInverse(model, *inverse, n, Quiet(), &back, &error))
      << error;
  ASSERT_TRUE(back.converged) << back.ceres_message;
  EXPECT_TRUE(back.soft);
  double max = 0;
  for (int i = 0; i < n; ++i) {
    max = std::max(
        max, (back.trajectory.controls(i) - controls[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(max, 1e-6);
  EXPECT_LE(back.dynamics_residual_max_norm, 1e-10);
  for (const OutputDeviation& d : back.outputs)
    EXPECT_LE(d.max, 1e-5) << d.name;
}

}  // namespace
}  // namespace flight_record_test
}  // namespace ifd
