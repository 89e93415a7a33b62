// Tests of the quasi-steady helicopter law (src/model/helicopter_law.h) with
// the Bo105 data of data/aircraft/bo105.yaml: closed-form rotor cases (hover
// flapping with lambda_beta^2 = 1, thrust against blade-element momentum
// theory), the quadrature's exactness, Jet derivatives against Ridders'
// differences at hover, 60 kn and 100 kn with and without rates, every
// entry written, the hover limit, the loader's strictness and the model's
// control names.
#include "ifd/model/helicopter_law.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "ceres/autodiff_cost_function.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/io/yaml_reader.h"
#include "ifd/model/aircraft_model_impl.h"
#include "ifd/model/force_laws.h"
#include "ifd/model/helicopter_data.h"
#include "ifd/trim/helicopter_trim.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace helicopter_law_test {
namespace {

using ::testing::HasSubstr;
using Vector6d = Eigen::Matrix<double, 6, 1>;

std::string Bo105Path() {
  return std::string(IFD_SOURCE_DIR) + "/data/aircraft/bo105.yaml";
}

HelicopterData LoadBo105() {
  HelicopterData data;
  std::string error;
  EXPECT_TRUE(LoadHelicopter(Bo105Path(), &data, &error)) << error;
  return data;
}

std::string ReadBo105Text() {
  std::string text, error;
  EXPECT_TRUE(ReadTextFile(Bo105Path(), "aircraft file", &text, &error))
      << error;
  return text;
}

Vector6d Loads(const HelicopterLaw& law, const Eigen::Vector3d& v_b,
               const Eigen::Vector3d& omega_b, const Eigen::Vector4d& delta,
               HelicopterLaw::RotorState* state = nullptr) {
  Vector6d out;
  HelicopterLaw::RotorState local;
  EXPECT_TRUE(law.EvaluateWithState(v_b.data(), omega_b.data(), delta.data(),
                                    out.data(), out.data() + 3,
                                    state ? state : &local));
  return out;
}

// --------------------------------------------------------------------------
// Closed forms.

// Hover without rates, K_beta = 0 (lambda_beta^2 = 1): the flap equations'
// cyclic part is [[0, g/8], [-g/8, 0]] (b1c, b1s) = g/8 (th1c, th1s), so
// b1s = th1c and b1c = -th1s exactly (Padfield 3.2.1).
TEST(HelicopterLawTest, HoverFlappingWithoutSpringFollowsTheCyclic) {
  HelicopterData data = LoadBo105();
  data.main_rotor.flap_stiffness = 0.0;
  const HelicopterLaw law(data, data.density);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (const Eigen::Vector4d& delta :
       {Eigen::Vector4d(0.22, 0.03, -0.02, 0.1),
        Eigen::Vector4d(0.18, -0.05, 0.04, 0.05)}) {
    HelicopterLaw::RotorState s;
    Loads(law, zero, zero, delta, &s);
    EXPECT_NEAR(s.b1s, delta[2], 1e-12);
    EXPECT_NEAR(s.b1c, -delta[1], 1e-12);
  }
}

// Hover, no cyclic, no rates: C_T = sigma a0 / 2 (th0/3 + tw/4 - lambda/2)
// with lambda = sqrt(C_T / 2) (uniform momentum theory), solved here by
// bisection; profile drag off so that the blade thrust is pure lift.
TEST(HelicopterLawTest, HoverThrustMatchesMomentumTheory) {
  HelicopterData data = LoadBo105();
  data.main_rotor.drag_d0 = data.main_rotor.drag_d2 = 0.0;
  const HelicopterLaw law(data, data.density);
  const MainRotorData& mr = data.main_rotor;
  const double sigma = mr.blades * mr.chord / (kPi * mr.radius);
  const double t_ref = data.density * kPi * mr.radius * mr.radius *
                       std::pow(mr.rotor_speed * mr.radius, 2);
  for (double th0_deg : {8.0, 12.0, 16.0}) {
    SCOPED_TRACE(th0_deg);
    const double th0 = th0_deg * kDegree;
    auto residual = [&](double ct) {
      return ct - 0.5 * sigma * mr.lift_slope *
                      (th0 / 3.0 + mr.twist / 4.0 - 0.5 * std::sqrt(ct / 2.0));
    };
    double lo = 1e-8, hi = 0.05;
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      (residual(mid) > 0.0 ? hi : lo) = mid;
    }
    const double ct = 0.5 * (lo + hi);
    HelicopterLaw::RotorState s;
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    Loads(law, zero, zero, Eigen::Vector4d(th0, 0, 0, 0), &s);
    EXPECT_NEAR(s.thrust / t_ref, ct, 1e-12);
    EXPECT_NEAR(s.inflow, std::sqrt(ct / 2.0) * mr.rotor_speed * mr.radius,
                1e-9);
    // In hover the flap is pure coning: b1c = b1s = 0.
    EXPECT_NEAR(s.b1c, 0.0, 1e-14);
    EXPECT_NEAR(s.b1s, 0.0, 1e-14);
  }
}

// The integrands are low-degree (trigonometric) polynomials: 8 x 3 points
// give the 24 x 12 result to round-off, in forward flight with rates.
TEST(HelicopterLawTest, QuadratureIsExact) {
  HelicopterData fine = LoadBo105();
  HelicopterData coarse = fine;
  coarse.main_rotor.azimuth_points = 8;
  coarse.main_rotor.radial_points = 3;
  for (InflowModel inflow :
       {InflowModel::kUniform, InflowModel::kLinearGradient}) {
    fine.main_rotor.inflow = coarse.main_rotor.inflow = inflow;
    const HelicopterLaw a(fine, fine.density), b(coarse, coarse.density);
    const Eigen::Vector3d v_b(45.0, 3.0, 2.0), omega_b(0.2, -0.1, 0.15);
    const Eigen::Vector4d delta(0.22, -0.03, 0.02, 0.07);
    const Vector6d la = Loads(a, v_b, omega_b, delta);
    const Vector6d lb = Loads(b, v_b, omega_b, delta);
    EXPECT_LT((la - lb).lpNorm<Eigen::Infinity>(),
              1e-9 * la.lpNorm<Eigen::Infinity>())
        << la.transpose() << "\n"
        << lb.transpose();
  }
}

// --------------------------------------------------------------------------
// Jet derivatives against Ridders' differences (tests/testing/test_util.h), on
// the loads scaled by m g and m g R.

struct ScaledLawFunctor {
  HelicopterLaw law;
  double force_scale, moment_scale;
  template <typename T>
  bool operator()(const T* v_b, const T* omega_b, const T* vdot_b,
                  const T* delta, T* out) const {
    if (!law(v_b, omega_b, vdot_b, delta, out, out + 3)) return false;
    for (int k = 0; k < 3; ++k) {
      out[k] /= T(force_scale);
      out[3 + k] /= T(moment_scale);
    }
    return true;
  }
};

struct JacobianCase {
  const char* name;
  double speed_kn;
  Eigen::Vector3d omega_b;
};

TEST(HelicopterLawTest, JetDerivativesMatchRiddersDifferences) {
  for (InflowModel inflow :
       {InflowModel::kUniform, InflowModel::kLinearGradient}) {
    HelicopterData data = LoadBo105();
    data.main_rotor.inflow = inflow;
    const double weight = data.mass * kStandardGravity;
    ceres::AutoDiffCostFunction<ScaledLawFunctor, 6, 3, 3, 3, 4> cost(
        new ScaledLawFunctor{HelicopterLaw(data, data.density), weight,
                             weight * data.main_rotor.radius});
    const JacobianCase cases[] = {
        {"hover", 0.0, Eigen::Vector3d::Zero()},
        {"hover with rates", 0.0, Eigen::Vector3d(0.3, -0.2, 0.25)},
        {"60 kn", 60.0, Eigen::Vector3d::Zero()},
        {"60 kn with rates", 60.0, Eigen::Vector3d(-0.2, 0.15, 0.3)},
        {"100 kn", 100.0, Eigen::Vector3d::Zero()},
        {"100 kn with rates", 100.0, Eigen::Vector3d(0.25, 0.1, -0.2)},
    };
    for (const JacobianCase& c : cases) {
      SCOPED_TRACE(std::string(c.name) + (inflow == InflowModel::kUniform
                                              ? ", uniform"
                                              : ", gradient"));
      const double V = c.speed_kn * kKnot;
      // Forward flight a little nose-down with some sideslip; hover exactly
      // at v = 0.
      const Eigen::Vector3d v_b = c.speed_kn > 0
                                      ? Eigen::Vector3d(V, 0.04 * V, -0.05 * V)
                                      : Eigen::Vector3d::Zero();
      const Eigen::Vector3d vdot_b(0.3, -0.2, 0.1);
      const Eigen::Vector4d delta(13.5 * kDegree, 1.0 * kDegree, 0.5 * kDegree,
                                  6.0 * kDegree);
      const std::vector<const double*> parameters = {
          v_b.data(), c.omega_b.data(), vdot_b.data(), delta.data()};
      // The loads are O(1) after scaling. In forward flight the default
      // tolerance (1e-10 + 1e-8 |J|; measured agreement 1e-13). At hover the
      // fuselage and empennage terms (V w, w^2 w/V) are C1 with a zero
      // gradient but not C2, which limits Ridders to about 5e-8 there.
      test::JacobianTolerance tolerance;
      if (c.speed_kn == 0.0) tolerance.atol = 1e-7;
      EXPECT_TRUE(test::CheckJacobians(
          cost, parameters, {nullptr, nullptr, nullptr, nullptr}, tolerance));
      EXPECT_TRUE(test::CheckAllEntriesWritten(cost, parameters));
    }
  }
}

// Near hover the loads tend to the hover loads, with no jump: the fuselage
// and empennage terms vanish like V (their derivatives) and V^2.
TEST(HelicopterLawTest, SmoothAtHover) {
  const HelicopterData data = LoadBo105();
  const HelicopterLaw law(data, data.density);
  const Eigen::Vector3d omega(0.1, -0.05, 0.2);
  const Eigen::Vector4d delta(14 * kDegree, 1 * kDegree, 0.5 * kDegree,
                              8 * kDegree);
  const Vector6d hover = Loads(law, Eigen::Vector3d::Zero(), omega, delta);
  for (double eps : {1e-3, 1e-6}) {
    for (const Eigen::Vector3d& dir :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
          Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-0.6, 0.48, 0.64)}) {
      const Vector6d near = Loads(law, eps * dir, omega, delta);
      // The rotor's derivatives are O(1e3 N per m/s); fuselage O(V).
      EXPECT_LT((near - hover).lpNorm<Eigen::Infinity>(), 1e4 * eps)
          << eps << " " << dir.transpose();
    }
  }
}

// --------------------------------------------------------------------------
// The loader and the model.

TEST(HelicopterLawTest, Bo105FileLoadsThroughTheLawTable) {
  std::unique_ptr<AircraftModel> model;
  std::string error;
  ASSERT_TRUE(LoadAircraftModel(Bo105Path(), &model, &error)) << error;
  EXPECT_EQ(model->name(), "MBB Bo105 (Padfield 2007)");
  EXPECT_DOUBLE_EQ(model->body().mass, 2200.0);
  EXPECT_DOUBLE_EQ(model->reference_length(), 4.91);
  EXPECT_DOUBLE_EQ(model->reference_speed(), 51.444);
  ASSERT_EQ(model->controls().size(), 4u);
  const char* const names[] = {"collective", "longitudinal_cyclic",
                               "lateral_cyclic", "tail_rotor_collective"};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(model->controls()[k].name, names[k]);
    EXPECT_EQ(model->controls()[k].unit, "rad");
    EXPECT_EQ(model->controls()[k].display_unit, "deg");
    EXPECT_DOUBLE_EQ(model->controls()[k].display_scale, kDegree);
  }
  // The model's loads are the law's.
  const HelicopterData data = LoadBo105();
  const HelicopterLaw law(data, data.density);
  const Eigen::Vector3d v_b(30, 1, 2), omega_b(0.1, 0.2, 0.3);
  const Eigen::Vector4d delta(0.22, 0.01, 0.02, 0.1);
  Eigen::Vector3d f, m;
  ASSERT_TRUE(
      model->BodyForces(v_b, omega_b, Eigen::Vector3d::Zero(), delta, &f, &m));
  const Vector6d expected = Loads(law, v_b, omega_b, delta);
  EXPECT_EQ((Vector6d() << f, m).finished(), expected);
}

// Removes the first line containing `key` from the text.
std::string WithoutLine(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  const size_t end = text.find('\n', at);
  const size_t begin = text.rfind('\n', at);
  return text.substr(0, begin) + text.substr(end);
}

std::string ReplaceFirst(std::string text, const std::string& from,
                         const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string ParseError(const std::string& text) {
  std::unique_ptr<AircraftModel> model;
  std::string error;
  EXPECT_FALSE(ParseAircraftModel(text, "bo105.yaml", &model, &error));
  EXPECT_EQ(model, nullptr);
  return error;
}

TEST(HelicopterLawTest, LoaderRefusesAMissingRotorKey) {
  const std::string text = ReadBo105Text();
  const std::string error =
      ParseError(WithoutLine(text, "  flap_stiffness_N_m_per_rad:"));
  EXPECT_THAT(error, HasSubstr("bo105.yaml:"));
  EXPECT_THAT(error, HasSubstr("main_rotor.flap_stiffness_N_m_per_rad"));
  EXPECT_THAT(error, HasSubstr("missing"));
  // A whole section.
  std::string no_tail = text;
  const size_t begin = no_tail.find("\ntail_rotor:");
  const size_t end = no_tail.find("\nfuselage:");
  no_tail.erase(begin, end - begin);
  EXPECT_THAT(ParseError(no_tail), HasSubstr("tail_rotor"));
}

TEST(HelicopterLawTest, LoaderRefusesUnknownNonFiniteAndOutOfRange) {
  const std::string text = ReadBo105Text();
  EXPECT_THAT(ParseError(ReplaceFirst(text, "  blades: 4\n",
                                      "  blades: 4\n  blade_mass_kg: 50\n")),
              HasSubstr("main_rotor.blade_mass_kg"));
  EXPECT_THAT(
      ParseError(ReplaceFirst(text, "radius_m: 4.91", "radius_m: .inf")),
      HasSubstr("main_rotor.radius_m"));
  EXPECT_THAT(ParseError(ReplaceFirst(text, "blades: 4", "blades: 4.5")),
              HasSubstr("main_rotor.blades: must be an integer"));
  EXPECT_THAT(ParseError(ReplaceFirst(text, "chord_m: 0.18", "chord_m: -1")),
              HasSubstr("tail_rotor.chord_m: must be >="));
  EXPECT_THAT(
      ParseError(ReplaceFirst(text, "inflow: uniform", "inflow: dynamic")),
      HasSubstr("main_rotor.inflow: must be 'uniform' or"));
  EXPECT_THAT(ParseError(ReplaceFirst(text, "c3: 4648.9", "c3: nan")),
              HasSubstr("fuselage.X_N.c3"));
  // Every problem carries file:line.
  EXPECT_THAT(ParseError(ReplaceFirst(text, "arm_m: 4.56", "arm_m: x")),
              testing::ContainsRegex("bo105.yaml:[0-9]+: tailplane.arm_m"));
}

}  // namespace
}  // namespace helicopter_law_test
}  // namespace ifd
