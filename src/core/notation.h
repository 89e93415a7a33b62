// ifd notation legend: read this once, every other file follows it.
//
// Units: SI throughout (m, kg, s, N, rad). Degrees only in human-facing
// tables and plots.
//
// Frames
//   Inertial (O, i_k): i_1 along the reference flight direction, i_2 to the
//     right, i_3 down (NED-like). Gravity is +g i_3, g = 9.80665 m/s^2.
//   Body (P, e_k), P at the centre of mass: e_1 nose (body reference line),
//     e_2 right wing (normal to the plane of symmetry), e_3 down.
//
// Orientation
//   alpha (direction cosine matrix) maps body components to inertial ones:
//   a = alpha * a_bar. In code it is the unit quaternion `q_ib` stored
//   **[w, x, y, z]** (scalar first, Hamilton product, the order of
//   ceres/rotation.h). Its Ceres manifold is `ceres::QuaternionManifold`
//   (Ceres 2.1): a LEFT perturbation with HALF-ANGLE tangent,
//     Plus(q, d) = [cos|d|, sin|d| d/|d|] * q,
//   i.e. the tangent d is half the inertial-frame rotation vector applied on
//   the left of q. q and -q are the same rotation; every defect between
//   orientations in this project is invariant to either sign (rotation.h).
//   R(psi) is the rotation tensor of the rotation vector psi (exponential
//   map: angle |psi| about psi/|psi|).
//   Euler angles are the aerospace 3-2-1 set: alpha = R3(psi) R2(theta)
//   R1(phi) (yaw psi, pitch theta, roll phi).
//
// Symbols (bar = body components, no bar = inertial components)
//   v, v_bar      velocity of P                               [m/s]
//   omega         angular velocity                            [rad/s]
//   l = m v       linear momentum                             [kg m/s]
//   h = J omega   angular momentum about P, J = alpha J_bar alpha^T
//                                                             [kg m^2/s]
//   lb, hb        boundary (nodal) momenta of the time elements
//   x             position of P in the inertial frame         [m]
//   J_bar         body inertia matrix [[Ixx,0,-Ixz],[0,Iyy,0],[-Ixz,0,Izz]]
//   delta         controls (aileron, elevator, rudder [rad], throttle [-])
//   A_bar, G_bar  body force (aerodynamic + thrust) and moment about P
//   f, m          generalized force on an element: f = m g i_3 + alpha A_bar
//   (u, v, w)     body velocity components; (p, q, r) body rates
//   alpha_aoa     angle of attack atan2(w, u); beta = asin(v / V)
//
// Time grid
//   Nodes t_1 < ... < t_{n+1} (0-based in code: node j = 0..n), element i is
//   [t_i, t_{i+1}] with dt_i = t_{i+1} - t_i. A periodic problem identifies
//   node n+1 with node 1 for alpha and the boundary momenta.
//
// Parameter blocks (what Ceres sees)
//   Element block (13): [v (3), omega (3), h (3), delta (4)], inertial.
//   Node blocks: q_ib (4, QuaternionManifold), x (3), pb = [lb (3), hb (3)].
#ifndef IFD_CORE_NOTATION_H_
#define IFD_CORE_NOTATION_H_

namespace ifd {

inline constexpr double kStandardGravity = 9.80665;  // [m/s^2]
inline constexpr double kFoot = 0.3048;              // [m]
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;    // [rad]
inline constexpr double kKnot = 1852.0 / 3600.0;  // [m/s]

// Layout of the element parameter block.
struct ElementLayout {
  static constexpr int kVelocity = 0;  // v_i, inertial [m/s]
  static constexpr int kOmega = 3;     // omega_i, inertial [rad/s]
  static constexpr int kH = 6;         // h_i, inertial [kg m^2/s]
  static constexpr int kDelta = 9;     // aileron, elevator, rudder, throttle
  static constexpr int kSize = 13;
};

// Layout of the boundary-momentum node block.
struct MomentumLayout {
  static constexpr int kLinear = 0;   // lb_j, inertial [kg m/s]
  static constexpr int kAngular = 3;  // hb_j, inertial [kg m^2/s]
  static constexpr int kSize = 6;
};

inline constexpr int kQuaternionSize = 4;  // [w, x, y, z]
inline constexpr int kPositionSize = 3;
inline constexpr int kNumControls = 4;

}  // namespace ifd

#endif  // IFD_CORE_NOTATION_H_
