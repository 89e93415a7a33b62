// Trims of the Bo105 (data/aircraft/bo105.yaml) through the common trim
// driver (SolveTrim), from hover to 120 kn, against the flight test and
// Helisim figures of docs/helicopter.md within the tolerances that
// document states for this model; each trim is checked by an independent
// route (the equilibrium recomputed here with Eigen's rotation and the
// model's BodyForces); the Helisim derivatives; and the A-4D trim through
// the same law table, unchanged.
#include "ifd/trim/helicopter_trim.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "ifd/app/run.h"
#include "ifd/core/notation.h"
#include "ifd/model/force_laws.h"
#include "ifd/model/helicopter_data.h"
#include "ifd/trim/trim.h"

namespace ifd {
namespace helicopter_trim_test {
namespace {

// docs/helicopter.md: flight test at 0, 20, ..., 100 kn; Helisim to 120 kn.
const std::vector<double> kSpeedsKn = {0, 20, 40, 60, 80, 100, 120};
const double kTestCollective[] = {14.26, 13.06, 12.2, 12.14, 13.0, 14.5};
const double kTestPitch[] = {2.7, 3.2, -0.2, -0.7, -2.4, -4.3};
const double kTestTail[] = {10.6, 6.5, 2.6, 3.1, 3.8, 4.6};
const double kHelisimPitch[] = {2.25, 1.97, 1.28, 0.21, -1.17, -2.77, -4.54};
const double kHelisimRoll[] = {-2.60, -2.20, -1.67, -1.50, -1.58, -1.87, -2.36};

std::string Bo105Path() {
  return std::string(IFD_SOURCE_DIR) + "/data/aircraft/bo105.yaml";
}

std::unique_ptr<AircraftModel> Bo105Model(InflowModel inflow) {
  HelicopterData data;
  std::string error;
  EXPECT_TRUE(LoadHelicopter(Bo105Path(), &data, &error)) << error;
  data.main_rotor.inflow = inflow;
  return MakeHelicopterModel(data);
}

std::vector<TrimResult> Sweep(const AircraftModel& model) {
  std::vector<TrimResult> trims;
  std::string error;
  EXPECT_TRUE(HelicopterLevelSweep(model, kSpeedsKn, &trims, &error)) << error;
  return trims;
}

// m omega x v - A - m alpha^T g i_3 and omega x J omega - G, by hand.
double EquilibriumDefect(const AircraftModel& model, const Eigen::Vector3d& v_i,
                         const TrimResult& trim) {
  const Eigen::Quaterniond q(trim.q[0], trim.q[1], trim.q[2], trim.q[3]);
  const Eigen::Matrix3d alpha = q.normalized().toRotationMatrix();
  const Eigen::Vector3d v_b = alpha.transpose() * v_i;
  const Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d f, m;
  EXPECT_TRUE(model.BodyForces(v_b, omega_b, Eigen::Vector3d::Zero(),
                               trim.delta, &f, &m));
  const double weight = model.body().mass * kStandardGravity;
  const Eigen::Vector3d gravity_b =
      alpha.transpose() * Eigen::Vector3d(0, 0, weight);
  const Eigen::Vector3d force_defect = -f - gravity_b;
  const double length = model.reference_length();
  return std::max(force_defect.lpNorm<Eigen::Infinity>() / weight,
                  m.lpNorm<Eigen::Infinity>() / (weight * length));
}

TEST(HelicopterTrimTest, LevelFlightFromHoverTo120KnotsMatchesBo105Figures) {
  const std::unique_ptr<AircraftModel> model =
      Bo105Model(InflowModel::kUniform);
  const std::vector<TrimResult> trims = Sweep(*model);
  ASSERT_EQ(trims.size(), kSpeedsKn.size());
  for (size_t k = 0; k < trims.size(); ++k) {
    const TrimResult& t = trims[k];
    const double speed = kSpeedsKn[k] * kKnot;
    SCOPED_TRACE(kSpeedsKn[k]);
    std::printf(
        "%3g kn: th0 %6.2f th1s %6.2f th1c %6.2f th0T %6.2f pitch %6.2f "
        "roll %6.2f deg, %d iterations\n",
        kSpeedsKn[k], t.delta[0] / kDegree, t.delta[1] / kDegree,
        t.delta[2] / kDegree, t.delta[3] / kDegree, t.euler[1] / kDegree,
        t.euler[0] / kDegree, t.iterations);
    EXPECT_TRUE(t.converged);
    EXPECT_LE(t.iterations, 8);
    // Independent route: the equilibrium by hand.
    const Eigen::Vector3d v_i = Eigen::Vector3d(speed, 0, 0);  // hover: 0
    EXPECT_LT(EquilibriumDefect(*model, v_i, t), 1e-9);
    // Piloting conditions: zero sideslip in forward flight, heading 0 in
    // hover.
    if (speed > 0) {
      EXPECT_NEAR(t.v_b[1], 0.0, 1e-9 * speed);
    } else {
      EXPECT_NEAR(t.euler[2], 0.0, 1e-10);
    }
    // docs/helicopter.md's expectations for this model. Attitudes within 1.5
    // deg of Helisim (pitch and roll) and of the flight test (pitch), 0..100
    // kn.
    if (k < 6) {
      EXPECT_NEAR(t.euler[1] / kDegree, kHelisimPitch[k], 1.5);
      EXPECT_NEAR(t.euler[1] / kDegree, kTestPitch[k], 1.5);
    }
    EXPECT_NEAR(t.euler[0] / kDegree, kHelisimRoll[k], 1.5);
    // Lateral cyclic near zero without the inflow gradient.
    EXPECT_NEAR(t.delta[2] / kDegree, 0.0, 0.5);
    // Collective within 1.5 deg of the flight test to 100 kn (the missing
    // airframe drag shows at 100 kn, where the model is 1.5 deg low).
    if (k < 6) {
      EXPECT_NEAR(t.delta[0] / kDegree, kTestCollective[k], 1.5);
    }
  }
  // Hover collective within 0.3 deg of the flight test; the tail rotor
  // 1-2.5 deg low there.
  EXPECT_NEAR(trims[0].delta[0] / kDegree, kTestCollective[0], 0.3);
  const double tail_low = kTestTail[0] - trims[0].delta[3] / kDegree;
  EXPECT_GT(tail_low, 1.0);
  EXPECT_LT(tail_low, 2.5);
  // Known miss (reported, not tuned): at 120 kn the pitch attitude is about
  // 2.4 deg below Helisim's -4.54 deg (fuselage drag polynomial and no
  // downwash on the tailplane); fixed here so that a change shows.
  EXPECT_NEAR(trims[6].euler[1] / kDegree, kHelisimPitch[6] - 2.44, 0.3);
}

// The hover is trimmed at v = 0 exactly (the law is smooth there): its
// equilibrium holds by hand, and trims at creep speeds of 1e-3 and 2e-3
// m/s along the heading tend to it linearly (the rotor responds linearly
// to the advance ratio, about 1e-3 rad per m/s), so the limit is the exact
// hover's and the creep speed formerly used moved it by under 1e-4 deg.
TEST(HelicopterTrimTest, HoverIsExactAndTheLimitOfCreepSpeeds) {
  const std::unique_ptr<AircraftModel> model =
      Bo105Model(InflowModel::kUniform);
  std::string error;
  const SteadyCondition hover = HelicopterHover(0.3);
  EXPECT_EQ(hover.v_i.norm(), 0.0);
  TrimResult exact;
  HelicopterTrimGuess(hover, 0.3, &exact);
  ASSERT_TRUE(SolveTrim(*model, hover, TrimOptions(), &exact, &error)) << error;
  EXPECT_NEAR(exact.euler[2], 0.3, 1e-10);
  EXPECT_LT(EquilibriumDefect(*model, Eigen::Vector3d::Zero(), exact), 1e-9);
  TrimResult creep[2];
  for (int k = 0; k < 2; ++k) {
    SteadyCondition c = hover;
    c.v_i = (k + 1) * 1e-3 * Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0);
    HelicopterTrimGuess(c, 0.3, &creep[k]);
    ASSERT_TRUE(SolveTrim(*model, c, TrimOptions(), &creep[k], &error))
        << error;
  }
  const double d1 = (creep[0].delta - exact.delta).lpNorm<Eigen::Infinity>();
  const double d2 = (creep[1].delta - exact.delta).lpNorm<Eigen::Infinity>();
  std::printf(
      "hover: creep 1e-3 m/s moves the controls by %.3e deg, 2e-3 by "
      "%.3e deg\n",
      d1 / kDegree, d2 / kDegree);
  EXPECT_LT(d1, 1e-4 * kDegree);
  EXPECT_GT(d1, 0.0);
  EXPECT_NEAR(d2 / d1, 2.0, 0.05);  // linear in the creep speed
  EXPECT_LT((creep[0].euler - exact.euler).lpNorm<Eigen::Infinity>(),
            1e-4 * kDegree);
}

// With the inflow gradient the lateral cyclic rises at 20-60 kn
// (docs/helicopter.md: it is needed to approach the flight test there); the
// rest barely moves.
TEST(HelicopterTrimTest, InflowGradientRaisesTheLateralCyclic) {
  const std::vector<TrimResult> uniform =
      Sweep(*Bo105Model(InflowModel::kUniform));
  const std::vector<TrimResult> gradient =
      Sweep(*Bo105Model(InflowModel::kLinearGradient));
  ASSERT_EQ(uniform.size(), gradient.size());
  for (size_t k = 1; k <= 3; ++k) {
    SCOPED_TRACE(kSpeedsKn[k]);
    EXPECT_GT((gradient[k].delta[2] - uniform[k].delta[2]) / kDegree, 0.7);
    EXPECT_NEAR(gradient[k].delta[0], uniform[k].delta[0], 0.05 * kDegree);
    EXPECT_NEAR(gradient[k].euler[1], uniform[k].euler[1], 0.05 * kDegree);
  }
  // In hover the gradient vanishes (k_x = g V_ip = 0 at v = 0).
  EXPECT_LT((gradient[0].delta - uniform[0].delta).lpNorm<Eigen::Infinity>(),
            1e-9 * kDegree);
}

// The main control and damping derivatives within 10 % of Helisim's at
// hover and 100 kn (normalization: src/trim/helicopter_trim.h).
TEST(HelicopterTrimTest, DerivativesMatchHelisim) {
  const std::unique_ptr<AircraftModel> model =
      Bo105Model(InflowModel::kUniform);
  const std::vector<TrimResult> trims = Sweep(*model);
  ASSERT_EQ(trims.size(), kSpeedsKn.size());
  struct Row {
    const char* name;
    double HelicopterDerivatives::*member;
    double helisim[2];  // hover, 100 kn
  };
  const Row rows[] = {
      {"Z_th0", &HelicopterDerivatives::z_th0, {-92.96, -126.78}},
      {"M_th1s", &HelicopterDerivatives::m_th1s, {45.00, 48.33}},
      {"L'_th1c", &HelicopterDerivatives::l_th1c, {-170.08, -169.63}},
      {"Y_th0T", &HelicopterDerivatives::y_th0t, {5.04, 6.98}},
      {"N'_th0T", &HelicopterDerivatives::n_th0t, {-15.46, -21.40}},
      {"M_q", &HelicopterDerivatives::m_q, {-3.747, -4.101}},
      {"L'_p", &HelicopterDerivatives::l_p, {-14.19, -13.47}},
      {"Z_w", &HelicopterDerivatives::z_w, {-0.322, -0.882}},
  };
  HelicopterDerivatives d[2];
  ASSERT_TRUE(ComputeHelicopterDerivatives(*model, trims[0], &d[0]));
  ASSERT_TRUE(ComputeHelicopterDerivatives(*model, trims[5], &d[1]));
  for (const Row& row : rows) {
    for (int k = 0; k < 2; ++k) {
      SCOPED_TRACE(std::string(row.name) + (k == 0 ? " hover" : " 100 kn"));
      const double value = d[k].*row.member;
      std::printf("%-8s %-6s model %9.3f Helisim %9.3f (%+.1f %%)\n", row.name,
                  k == 0 ? "hover" : "100kn", value, row.helisim[k],
                  100.0 * (value / row.helisim[k] - 1.0));
      EXPECT_NEAR(value / row.helisim[k], 1.0, 0.10);
    }
  }
}

// The A-4D through the same law table: its documented level trim
// (docs/aircraft.md), untouched by the helicopter law.
TEST(HelicopterTrimTest, A4DLevelTrimIsUnchanged) {
  std::unique_ptr<AircraftModel> model;
  std::string error;
  ASSERT_TRUE(LoadAircraftModel(
      std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml", &model, &error))
      << error;
  EXPECT_EQ(model->controls()[3].name, "throttle");
  const SteadyCondition level = LevelFlight(193.2432, 0.0);
  TrimResult trim;
  DefaultTrimGuess(level, &trim.q, &trim.delta);
  ASSERT_TRUE(SolveTrim(*model, level, TrimOptions(), &trim, &error)) << error;
  EXPECT_NEAR(trim.alpha_aoa / kDegree, 3.656, 0.5e-3);
  EXPECT_NEAR(trim.delta[1] / kDegree, -1.230, 0.5e-3);
  EXPECT_NEAR(trim.delta[3], 0.2642, 0.5e-4);
}

// The start of a trim without continuation is the aircraft's
// (TrimProfile): the Bo105 file gives the helicopter's (the one of
// HelicopterTrimGuess, nose on the heading guess at hover), from which the
// hover trims in a few iterations; the A-4D file keeps the airplane start
// bit for bit, so its tentative solutions do not change.
TEST(HelicopterTrimTest, TrimStartIsTheAircraftsOwn) {
  std::unique_ptr<AircraftModel> bo105, a4d;
  std::string error;
  ASSERT_TRUE(LoadAircraftModel(Bo105Path(), &bo105, &error)) << error;
  ASSERT_TRUE(LoadAircraftModel(
      std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml", &a4d, &error))
      << error;
  const SteadyCondition hover = HelicopterHover(0.5);
  TrimResult from_model, from_helper;
  DefaultTrimGuess(*bo105, hover, &from_model.q, &from_model.delta);
  HelicopterTrimGuess(hover, 0.5, &from_helper);
  EXPECT_EQ(from_model.q, from_helper.q);
  EXPECT_EQ(from_model.delta, from_helper.delta);
  EXPECT_NEAR(from_model.delta[0] / kDegree, 13.0, 1e-12);
  ASSERT_TRUE(SolveTrim(*bo105, hover, TrimOptions(), &from_model, &error))
      << error;
  EXPECT_LE(from_model.iterations, 6);
  EXPECT_NEAR(from_model.euler[2], 0.5, 1e-10);
  EXPECT_TRUE(CheckTrimRange(*bo105, hover, from_model, &error)) << error;
  EXPECT_TRUE(bo105->trim_profile().hover);
  EXPECT_FALSE(a4d->trim_profile().hover);
  for (const SteadyCondition& c :
       {LevelFlight(193.2432, 0.0), CoordinatedTurnFromBank(193.2432, 1.0)}) {
    Eigen::Vector4d q_model, d_model, q_plain, d_plain;
    DefaultTrimGuess(*a4d, c, &q_model, &d_model);
    DefaultTrimGuess(c, &q_plain, &d_plain);
    EXPECT_EQ(q_model, q_plain);
    EXPECT_EQ(d_model, d_plain);
  }
  // The control limits of docs/helicopter.md bound the helicopter's trims.
  TrimResult outside = from_model;
  outside.delta[1] = -12.0 * kDegree;
  EXPECT_FALSE(CheckTrimRange(*bo105, hover, outside, &error));
  EXPECT_NE(error.find("longitudinal_cyclic at -12 deg, outside its range "
                       "[-10, 10] deg"),
            std::string::npos)
      << error;
}

// --problem=trim with the Bo105 file (Run, as the command line): the
// printed trims of straight level flight at the aircraft's speed and at 60
// kn, and of the hover at v = 0, equal the library's HelicopterLevelSweep
// (another start: continuation over the speeds from HelicopterTrimGuess) to
// the printed 4 decimals. Hover on the A-4D is refused with exit code 2.
struct PrintedTrim {
  double euler[3] = {0, 0, 0};
  double controls[4] = {0, 0, 0, 0};
  double sideslip = 1e9;
};

bool ParsePrintedTrim(const std::string& text, PrintedTrim* t) {
  const char* names[] = {"collective", "longitudinal_cyclic", "lateral_cyclic",
                         "tail_rotor_collective"};
  auto value_after = [&](const std::string& key, int count, double* out) {
    const size_t at = text.find("  " + key + " ");
    if (at == std::string::npos) return false;
    const char* p = text.c_str() + at + 2 + key.size();
    for (int k = 0; k < count; ++k) {
      char* end = nullptr;
      out[k] = std::strtod(p, &end);
      if (end == p) return false;
      p = end;
    }
    return true;
  };
  bool ok = value_after("roll, pitch, yaw", 3, t->euler) &&
            value_after("sideslip", 1, &t->sideslip);
  for (int k = 0; k < 4; ++k) {
    ok = ok && value_after(names[k], 1, &t->controls[k]);
  }
  return ok;
}

TEST(HelicopterTrimTest, CommandLineTrimEqualsTheLibraryTrim) {
  const std::unique_ptr<AircraftModel> model =
      Bo105Model(InflowModel::kUniform);
  std::vector<TrimResult> library;
  std::string error;
  // The aircraft's reference speed is 51.444 m/s (100 kn to 5 digits).
  ASSERT_TRUE(HelicopterLevelSweep(
      *model, {0, 60, model->reference_speed() / kKnot}, &library, &error))
      << error;
  struct Case {
    const char* maneuver;
    double speed;  // --speed [m/s]; 0: the aircraft's 100 kn
    int library;
  };
  const Case cases[] = {
      {"level", 0.0, 2}, {"level", 60 * kKnot, 1}, {"hover", 0.0, 0}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.maneuver) + " " + std::to_string(c.speed));
    RunOptions options;
    options.problem = "trim";
    options.maneuver = c.maneuver;
    options.speed = c.speed;
    options.aircraft = Bo105Path();
    ::testing::internal::CaptureStdout();
    const int code = ifd::Run(options);
    const std::string out = ::testing::internal::GetCapturedStdout();
    ASSERT_EQ(code, 0) << out;
    PrintedTrim printed;
    ASSERT_TRUE(ParsePrintedTrim(out, &printed)) << out;
    const TrimResult& t = library[c.library];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(printed.euler[k], t.euler[k] / kDegree, 1e-4) << k;
    }
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(printed.controls[k], t.delta[k] / kDegree, 1e-4) << k;
    }
    EXPECT_NEAR(printed.sideslip, 0.0, 1e-4);
  }
  // An airplane does not hover; a hover has no speed.
  RunOptions a4d;
  a4d.problem = "trim";
  a4d.maneuver = "hover";
  a4d.aircraft = std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(ifd::Run(a4d), 2);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find(
                "does not hold at zero airspeed"),
            std::string::npos);
  RunOptions fast = a4d;
  fast.aircraft = Bo105Path();
  fast.speed = 5.0;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(ifd::Run(fast), 2);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("--speed=5"),
            std::string::npos);
}

}  // namespace
}  // namespace helicopter_trim_test
}  // namespace ifd
