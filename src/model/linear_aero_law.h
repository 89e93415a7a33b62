// Force laws: body force A_bar and moment G_bar about the centre of mass as
// functions of body velocity, body angular velocity, body (corotational)
// acceleration and controls. A force law is any copyable type with
//
//   template <typename T>
//   bool operator()(const T* v_b,      // (u, v, w) [m/s]
//                   const T* omega_b,  // (p, q, r) [rad/s]
//                   const T* vdot_b,   // d(v_bar)/dt [m/s^2]
//                   const T* delta,    // aileron, elevator, rudder [rad],
//                                      // throttle [-]
//                   T* force_b,        // A_bar [N]
//                   T* moment_b)       // G_bar [N m]
//       const;
//
// returning false where the state cannot be evaluated. Gravity is not part
// of the law: the element and trim residuals add m g i_3 themselves.
#ifndef IFD_MODEL_LINEAR_AERO_LAW_H_
#define IFD_MODEL_LINEAR_AERO_LAW_H_

#include <cmath>

#include "ifd/model/aircraft.h"

namespace ifd {

// The linear stability-derivative model of docs/aircraft.md:
//   V = |v_bar|, alpha = atan2(w, u), beta = asin(v / V), qbar = rho V^2 / 2
//   p^ = p b/(2V), q^ = q c/(2V), r^ = r b/(2V), alpha_dot^ = alpha_dot c/(2V)
//   alpha_dot = (u w_dot - w u_dot) / (u^2 + w^2)
//   CL = CL0 + CLa alpha + CLde de           CD = CD0 + K CL^2
//   CY = CYb beta + CYda da + CYdr dr
//   Cl = Clb beta + Clp p^ + Clr r^ + Clda da + Cldr dr
//   Cm = Cm0 + Cma alpha + Cmq q^ + Cmad alpha_dot^ + Cmde de
//   Cn = Cnb beta + Cnp p^ + Cnr r^ + Cnda da + Cndr dr
//   X = qbar S (CL sin(alpha) - CD cos(alpha)) + T_max dT
//   Y = qbar S CY
//   Z = qbar S (-CL cos(alpha) - CD sin(alpha))
//   L = qbar S b Cl,  M = qbar S c Cm,  N = qbar S b Cn
struct LinearAeroLaw {
  LinearAeroCoefficients c;
  double density = 0;     // rho [kg/m^3]
  double wing_area = 0;   // S [m^2]
  double span = 0;        // b [m]
  double chord = 0;       // c [m]
  double max_thrust = 0;  // T_max [N]

  static LinearAeroLaw FromAircraft(const AircraftData& a) {
    LinearAeroLaw law;
    law.c = a.coefficients;
    law.density = a.density;
    law.wing_area = a.wing_area;
    law.span = a.span;
    law.chord = a.chord;
    law.max_thrust = a.max_thrust;
    return law;
  }

  template <typename T>
  bool operator()(const T* v_b, const T* omega_b, const T* vdot_b,
                  const T* delta, T* force_b, T* moment_b) const {
    using std::asin;
    using std::atan2;
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T& u = v_b[0];
    const T& v = v_b[1];
    const T& w = v_b[2];
    const T uw2 = u * u + w * w;
    if (!(uw2 > T(0.0))) return false;  // no airflow in the symmetry plane
    const T V2 = uw2 + v * v;
    const T V = sqrt(V2);
    const T alpha = atan2(w, u);
    const T beta = asin(v / V);
    const T alpha_dot = (u * vdot_b[2] - w * vdot_b[0]) / uw2;
    const T qbar_S = T(0.5 * density * wing_area) * V2;
    const T half_b_over_V = T(0.5 * span) / V;
    const T half_c_over_V = T(0.5 * chord) / V;
    const T p_hat = omega_b[0] * half_b_over_V;
    const T q_hat = omega_b[1] * half_c_over_V;
    const T r_hat = omega_b[2] * half_b_over_V;
    const T ad_hat = alpha_dot * half_c_over_V;
    const T& da = delta[0];
    const T& de = delta[1];
    const T& dr = delta[2];
    const T& dT = delta[3];

    const T CL = c.CL0 + c.CLa * alpha + c.CLde * de;
    const T CD = c.CD0 + c.K * CL * CL;
    const T CY = c.CYb * beta + c.CYda * da + c.CYdr * dr;
    const T Cl = c.Clb * beta + c.Clp * p_hat + c.Clr * r_hat + c.Clda * da +
                 c.Cldr * dr;
    const T Cm =
        c.Cm0 + c.Cma * alpha + c.Cmq * q_hat + c.Cmad * ad_hat + c.Cmde * de;
    const T Cn = c.Cnb * beta + c.Cnp * p_hat + c.Cnr * r_hat + c.Cnda * da +
                 c.Cndr * dr;
    const T sa = sin(alpha);
    const T ca = cos(alpha);
    force_b[0] = qbar_S * (CL * sa - CD * ca) + max_thrust * dT;
    force_b[1] = qbar_S * CY;
    force_b[2] = qbar_S * (-CL * ca - CD * sa);
    moment_b[0] = qbar_S * span * Cl;
    moment_b[1] = qbar_S * chord * Cm;
    moment_b[2] = qbar_S * span * Cn;
    return true;
  }
};

// No force, no moment: with g = 0 the torque-free rigid body, with g > 0 the
// body under gravity alone. For tests of the time element.
struct ZeroForceLaw {
  template <typename T>
  bool operator()(const T*, const T*, const T*, const T*, T* force_b,
                  T* moment_b) const {
    for (int k = 0; k < 3; ++k) {
      force_b[k] = T(0.0);
      moment_b[k] = T(0.0);
    }
    return true;
  }
};

}  // namespace ifd

#endif  // IFD_MODEL_LINEAR_AERO_LAW_H_
