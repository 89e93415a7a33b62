// Trims of the Bo105 (data/aircraft/bo105.yaml) through the common trim
// driver (SolveTrim), from hover to 120 kn, against the flight test and
// Helisim figures of docs/helicopter.md within the tolerances that
// document states for this model; each trim is checked by an independent
// route (the equilibrium recomputed here with Eigen's rotation and the
// model's BodyForces); the Helisim derivatives; and the A-4D trim through
// the same law table, unchanged.
#include "src/helicopter_trim.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "src/aircraft_model_impl.h"
#include "src/force_laws.h"
#include "src/helicopter_data.h"
#include "src/helicopter_law.h"
#include "src/notation.h"
#include "src/trim.h"

namespace ifd {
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
  RigidBody body;
  body.mass = data.mass;
  body.inertia = data.inertia;
  return MakeAircraftModel(data.name, body, HelicopterLaw(data, data.density),
                           data.airspeed, data.main_rotor.radius,
                           HelicopterControls());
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
    const Eigen::Vector3d v_i = speed > 0
                                    ? Eigen::Vector3d(speed, 0, 0)
                                    : Eigen::Vector3d(kHoverCreepSpeed, 0, 0);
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

// The hover is trimmed at a creep speed (TrimEquilibriumResidual refuses
// v = 0): doubling it moves the trim by less than 1e-4 deg (the rotor
// responds linearly to the advance ratio, about 1e-3 rad per m/s).
TEST(HelicopterTrimTest, HoverCreepSpeedDoesNotMatter) {
  const std::unique_ptr<AircraftModel> model =
      Bo105Model(InflowModel::kUniform);
  std::string error;
  TrimResult a, b;
  SteadyCondition hover = HelicopterHover(0.3);
  HelicopterTrimGuess(hover, 0.3, &a);
  ASSERT_TRUE(SolveTrim(*model, hover, TrimOptions(), &a, &error)) << error;
  hover.v_i *= 2.0;
  HelicopterTrimGuess(hover, 0.3, &b);
  ASSERT_TRUE(SolveTrim(*model, hover, TrimOptions(), &b, &error)) << error;
  EXPECT_NEAR(a.euler[2], 0.3, 1e-10);
  EXPECT_LT((a.delta - b.delta).lpNorm<Eigen::Infinity>(), 1e-4 * kDegree);
  EXPECT_LT((a.euler - b.euler).lpNorm<Eigen::Infinity>(), 1e-4 * kDegree);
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
  // In hover the gradient vanishes (k_x = g V_ip = 0; at the creep speed
  // of the hover trim it moves the controls by about 1e-4 deg).
  EXPECT_LT((gradient[0].delta - uniform[0].delta).lpNorm<Eigen::Infinity>(),
            1e-3 * kDegree);
}

// The main control and damping derivatives within 10 % of Helisim's at
// hover and 100 kn (normalization: src/helicopter_trim.h).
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

}  // namespace
}  // namespace ifd
