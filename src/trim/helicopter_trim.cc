#include "ifd/trim/helicopter_trim.h"

#include <cmath>
#include <cstdio>

#include "Eigen/Dense"
#include "glog/logging.h"
#include "ifd/core/rotation.h"
#include "ifd/model/helicopter_data.h"
#include "ifd/residuals/constraints/heading_angle_residual.h"
#include "ifd/residuals/constraints/symmetric_flight_residual.h"

namespace ifd {

SteadyCondition HelicopterHover(double heading) {
  SteadyCondition c;
  char buffer[120];
  std::snprintf(buffer, sizeof(buffer), "hover at heading %.4g deg",
                heading / kDegree);
  c.description = buffer;
  c.v_i = Eigen::Vector3d::Zero();
  c.heading_guess = heading;
  c.make_piloting = [heading](const Scales& s) {
    return HeadingAngleResidual::Create(heading, s);
  };
  return c;
}

SteadyCondition HelicopterLevelFlight(double speed, double gamma) {
  CHECK_GT(speed, 0.0);
  SteadyCondition c;
  char buffer[160];
  if (gamma == 0.0) {
    std::snprintf(buffer, sizeof(buffer),
                  "helicopter level flight at %.4g kn (%.4g m/s), zero "
                  "sideslip",
                  speed / kKnot, speed);
  } else {
    std::snprintf(buffer, sizeof(buffer),
                  "helicopter flight at %.4g kn (%.4g m/s), flight-path "
                  "angle %.4g deg, zero sideslip",
                  speed / kKnot, speed, gamma / kDegree);
  }
  c.description = buffer;
  c.v_i = speed * Eigen::Vector3d(std::cos(gamma), 0.0, -std::sin(gamma));
  const Eigen::Vector3d v = c.v_i;
  c.make_piloting = [v](const Scales& s) {
    return SymmetricFlightResidual::Create(v, s);
  };
  return c;
}

void HelicopterTrimGuess(const SteadyCondition& condition, double heading,
                         TrimResult* trim) {
  const TrimProfile p = HelicopterTrimProfile();
  const Eigen::Vector3d& v = condition.v_i;
  const double psi =
      v.head<2>().norm() > 0.0 ? std::atan2(v[1], v[0]) : heading;
  Euler321ToQuaternion(p.roll, p.pitch, psi, trim->q.data());
  trim->delta = p.controls;
}

bool HelicopterLevelSweep(const AircraftModel& model,
                          const std::vector<double>& speeds_kn,
                          std::vector<TrimResult>* trims, std::string* error) {
  trims->clear();
  TrimResult previous;
  for (size_t k = 0; k < speeds_kn.size(); ++k) {
    const double speed = speeds_kn[k] * kKnot;
    const SteadyCondition condition =
        speed > 0.0 ? HelicopterLevelFlight(speed) : HelicopterHover(0.0);
    TrimResult trim;
    HelicopterTrimGuess(condition, 0.0, &trim);
    if (k > 0) {
      trim.q = previous.q;
      trim.delta = previous.delta;
    }
    if (!SolveTrim(model, condition, TrimOptions(), &trim, error)) {
      return false;
    }
    trims->push_back(trim);
    previous = trim;
  }
  return true;
}

bool ComputeHelicopterDerivatives(const AircraftModel& model,
                                  const TrimResult& trim,
                                  HelicopterDerivatives* d) {
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // Loads at (v_b, omega_b, delta), normalized: forces / m, J^-1 moments.
  const Eigen::Matrix3d j_inverse = model.body().inertia.inverse();
  auto loads = [&](const Eigen::Vector3d& v_b, const Eigen::Vector3d& omega_b,
                   const Eigen::Vector4d& delta, Vector6d* out) {
    Eigen::Vector3d f, m;
    if (!model.BodyForces(v_b, omega_b, zero, delta, &f, &m)) return false;
    out->head<3>() = f / model.body().mass;
    out->tail<3>() = j_inverse * m;
    return true;
  };
  // Central difference in one input: 0..2 v_b, 3..5 omega_b, 6..9 delta.
  auto derivative = [&](int input, double h, Vector6d* out) {
    Eigen::Matrix<double, 10, 1> x;
    x << trim.v_b, trim.omega_b, trim.delta;
    Vector6d plus, minus;
    Eigen::Matrix<double, 10, 1> xp = x, xm = x;
    xp[input] += h;
    xm[input] -= h;
    if (!loads(xp.head<3>(), xp.segment<3>(3), xp.tail<4>(), &plus) ||
        !loads(xm.head<3>(), xm.segment<3>(3), xm.tail<4>(), &minus)) {
      return false;
    }
    *out = (plus - minus) / (2.0 * h);
    return true;
  };
  Vector6d dw, dp, dq, dth0, dth1s, dth1c, dth0t;
  if (!derivative(2, 1e-3, &dw) || !derivative(3, 1e-4, &dp) ||
      !derivative(4, 1e-4, &dq) || !derivative(6, 1e-5, &dth0) ||
      !derivative(7, 1e-5, &dth1s) || !derivative(8, 1e-5, &dth1c) ||
      !derivative(9, 1e-5, &dth0t)) {
    return false;
  }
  d->z_th0 = dth0[2];
  d->m_th1s = dth1s[4];
  d->l_th1c = dth1c[3];
  d->y_th0t = dth0t[1];
  d->n_th0t = dth0t[5];
  d->m_q = dq[4];
  d->l_p = dp[3];
  d->z_w = dw[2];
  return true;
}

}  // namespace ifd
