// Rigid-body data shared by every residual, and the reference scales that
// make one tolerance mean the same for every residual block.
#ifndef IFD_CORE_RIGID_BODY_H_
#define IFD_CORE_RIGID_BODY_H_

#include "Eigen/Core"
#include "ifd/core/notation.h"

namespace ifd {

struct RigidBody {
  double mass = 0;                                    // m [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // J_bar, body [kg m^2]
  double gravity = kStandardGravity;  // g, along +i_3 [m/s^2] (0: free body)
};

// Reference scales. Every residual is divided by one of these:
//   linear momentum   m V_ref                (element eqs. (a), (b))
//   angular momentum  J_ref V_ref / c_ref    (element eqs. (a), (b), (e))
//   speed             V_ref; position defects are divided by V_ref dt (c)
//   angle             1 rad                  (orientation defects, angles)
//   force, moment     m g0, m g0 c_ref       (trim equilibrium)
// with J_ref = trace(J_bar) / 3 and g0 = 9.80665 m/s^2 (a constant scale,
// also for a body without gravity).
struct Scales {
  double linear_momentum = 1;   // [kg m/s]
  double angular_momentum = 1;  // [kg m^2/s]
  double speed = 1;             // [m/s]
  double angle = 1;             // [rad]
  double force = 1;             // [N]
  double moment = 1;            // [N m]

  static Scales For(const RigidBody& body, double reference_speed,
                    double reference_length) {
    Scales s;
    const double j_ref = body.inertia.trace() / 3.0;
    s.linear_momentum = body.mass * reference_speed;
    s.angular_momentum = j_ref * reference_speed / reference_length;
    s.speed = reference_speed;
    s.angle = 1.0;
    s.force = body.mass * kStandardGravity;
    s.moment = body.mass * kStandardGravity * reference_length;
    return s;
  }
};

}  // namespace ifd

#endif  // IFD_CORE_RIGID_BODY_H_
