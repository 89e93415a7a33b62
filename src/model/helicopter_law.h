// Quasi-steady helicopter force law ("level 1" physics of
// docs/helicopter.md, after Padfield, Helicopter Flight Dynamics,
// 2nd ed. 2007, ch. 3): main rotor with harmonic-balance flapping and
// Glauert inflow, tail rotor, fuselage polynomials, tailplane and fin. The
// interface of src/model/linear_aero_law.h, with delta = (th0, th1s, th1c,
// th0T) [rad]: collective, longitudinal cyclic, lateral cyclic, tail-rotor
// collective. vdot_b is not used (no rotor states).
//
// Notation (body axes x fwd, y right, z down; shaft axes s tilted forward by
// gamma_s; psi the blade azimuth from the tail, anticlockwise from above;
// r the blade radius, rb = r / R):
//   hub velocity     v_h = v + omega x r_h, r_h = (-x_cg, 0, -h_R)
//   shaft components u_s = u_h cos gs + w_h sin gs, v_s = v_h,
//                    w_s = -u_h sin gs + w_h cos gs, p_s = p cos gs + r sin gs,
//                    q_s = q
//   blade pitch      theta = th0 + th_tw rb + th1c cos psi + th1s sin psi
//   flapping         beta = b0 + b1c cos psi + b1s sin psi
//   velocities       U_T = Omega r + u_s sin psi + v_s cos psi
//                    U_R = u_s cos psi - v_s sin psi   (radial, outward)
//                    U_P = v_i(r, psi) - w_s + r beta_dot + beta U_R
//                          - r (p_s sin psi + q_s cos psi)
//   inflow           v_i(r, psi) = v_0 (1 + g rb U_R), where g = k_x / V_ip
//                    = 1 / (sqrt(V_ip^2 + W^2) + W), W = v_0 - w_s,
//                    V_ip^2 = u_s^2 + v_s^2 (tan(chi/2) / V_ip written
//                    without V_ip in a denominator: smooth at hover);
//                    g = 0 for uniform inflow
//   blade loads/span dL = K (U_T^2 theta - U_T U_P), K = rho c a0 / 2,
//                    F_n = dL - K_d delta U_T U_P (normal, up),
//                    F_t = K (U_T U_P theta - U_P^2) + K_d delta U_T^2
//                    (in plane, against the rotation), K_d = rho c / 2,
//                    delta = d0 + d2 C_T^2
//   flap equation    beta'' + lb2 beta = M_a / (I_beta Omega^2)
//                    + 2 (p_s cos psi - q_s sin psi) / Omega,
//                    M_a = int_0^R r dL dr, lb2 = 1 + K_beta / (I_beta Om^2)
//                    (the gyroscopic term derived for this sign convention
//                    from the blade's inertial acceleration in the rotating
//                    shaft frame; Padfield eq. 3.x form)
//   Glauert          T = 2 rho pi R^2 v_0 sqrt(V_ip^2 + (v_0 - w_s)^2)
//                    (V_ip^2 with a floor (1e-8 Omega R)^2: differentiable
//                    at zero thrust in hover; same for the tail rotor)
//   hub loads        F_s = Nb < int (F_n (k - beta e_r) - F_t e_t) dr >,
//                    e_r = (-cos psi, sin psi, 0), e_t = (sin psi, cos psi,
//                    0), k = (0, 0, -1) (small flap angles), < > the
//                    revolution average; Q = Nb < int r F_t dr >;
//                    hub moment (L, M, N)_s = (-(Nb/2) K_beta b1s,
//                    -(Nb/2) K_beta b1c, +Q); body moment adds r_h x F.
//
// How the implicit parts are solved (Newton on the trim stays quadratic):
// at fixed inflow v_0 everything above is affine in (1, v_0, v_0 g, b0, b1c,
// b1s), so ONE quadrature pass accumulates the flap equations' 3x3 matrix
// and right-hand sides and the thrust's coefficients; the flap equations are
// solved exactly (adjugate, no pivoting) for b as an affine function of
// (v_0, v_0 g); then the scalar inflow equation
//   F(v_0) = T_Glauert(v_0) - T_blade(v_0) = 0
// (with delta(C_T) and g(v_0) inside) is solved by a FIXED number
// (kInflowNewtonSteps) of Newton steps with its exact derivative F'(v_0),
// done on the Jets themselves. Newton on the exact F' converges
// quadratically in the value and, once the value has converged, the Jet
// part of v_0 equals -F_x / F_v: the derivatives are those of the converged
// implicit function. A convergence check (|F| <= kInflowTolerance * rho A
// (Omega R)^2) after the fixed steps makes the law return false instead of
// an unconverged value (e.g. in the vortex-ring/windmill region, outside
// the model). A second pass evaluates the hub loads at the solved v_0, b.
// The tail rotor's inflow is solved the same way (closed-form C_T).
//
// Quadrature: azimuth_points uniform in psi, radial_points Gauss-Legendre on
// [0, R]. The integrands are trigonometric polynomials of degree <= 6 in psi
// and polynomials of degree <= 4 in r, so any rule with >= 8 azimuth and >= 3
// radial points is exact (the Bo105 file keeps docs/helicopter.md's 24 x 12).
//
// Hover smoothness: no division by the airspeed. The rotor needs only
// V_ip^2 and sqrt(V_ip^2 + W^2) with W > 0. The fuselage and empennage
// loads scale with V^2 and are written as products in the small-angle
// (sine) form V^2 sin(a) = V w, V^2 sin^2(a) = w^2, V^2 sin^3(a) = w^2 (w/V),
// with V and w/V from the one guarded helper AirspeedAndDirection (below).
// That is: the fuselage polynomials are evaluated in sin(alpha_f) = w / V
// and sin(beta_f) = v / V instead of the angles (equal to 0.5 % at 10 deg,
// 2 % at 20 deg), the tailplane angle as alpha_tp0 + (w + q l_tp) / V and
// the fin's as beta_fn0 + (v - r l_fn + p h_fn) / V.
#ifndef IFD_MODEL_HELICOPTER_LAW_H_
#define IFD_MODEL_HELICOPTER_LAW_H_

#include <cmath>
#include <vector>

#include "ifd/core/notation.h"
#include "ifd/model/helicopter_data.h"

namespace ifd {

// The one guard of this law (audited): airspeed V = |v| and direction
// e = v / V of a velocity that vanishes in hover. At v = 0 exactly, V and e
// are 0 with zero derivatives. The law uses them only in the products V^2,
// V v_k and v_k v_l e_m, whose values and first derivatives all tend to 0 as
// v -> 0, so the guard returns the exact limit; any v != 0, however small,
// takes the smooth branch.
template <typename T>
void AirspeedAndDirection(const T* v, T* speed, T* direction) {
  using std::sqrt;
  const T v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (v2 > T(0.0)) {
    *speed = sqrt(v2);
    for (int k = 0; k < 3; ++k) direction[k] = v[k] / *speed;
  } else {
    *speed = T(0.0);
    for (int k = 0; k < 3; ++k) direction[k] = T(0.0);
  }
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n, doubles).
inline void GaussLegendre(int n, std::vector<double>* nodes,
                          std::vector<double>* weights) {
  nodes->assign(n, 0.0);
  weights->assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    (*nodes)[i] = x;
    (*weights)[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
}

class HelicopterLaw {
 public:
  static constexpr int kInflowNewtonSteps = 12;
  static constexpr double kInflowTolerance = 1e-11;  // of rho A (Omega R)^2
  static constexpr double kGlauertFloor = 1e-8;      // of Omega R

  HelicopterLaw() = default;
  HelicopterLaw(const HelicopterData& data, double density)
      : data_(data), density_(density) {
    const MainRotorData& mr = data_.main_rotor;
    std::vector<double> nodes, weights;
    GaussLegendre(mr.radial_points, &nodes, &weights);
    const int n_psi = mr.azimuth_points;
    for (int j = 0; j < n_psi; ++j) {
      const double psi = 2.0 * kPi * j / n_psi;
      for (int i = 0; i < mr.radial_points; ++i) {
        QuadraturePoint point;
        point.rb = 0.5 * (nodes[i] + 1.0);
        point.r = point.rb * mr.radius;
        // Revolution average times the radial integral.
        point.weight = 0.5 * mr.radius * weights[i] / n_psi;
        point.cos_psi = std::cos(psi);
        point.sin_psi = std::sin(psi);
        points_.push_back(point);
      }
    }
  }

  const HelicopterData& data() const { return data_; }
  double density() const { return density_; }

  // Main-rotor state at a solved evaluation (doubles, for reports/tests).
  struct RotorState {
    double inflow = 0;                // v_0 [m/s]
    double gradient = 0;              // g [s/m] (k_x = g V_ip)
    double b0 = 0, b1c = 0, b1s = 0;  // [rad]
    double thrust = 0;                // T [N] (Glauert)
    double torque = 0;                // Q [N m]
    double tail_thrust = 0;           // Y_T [N]
  };

  template <typename T>
  bool operator()(const T* v_b, const T* omega_b, const T* /*vdot_b*/,
                  const T* delta, T* force_b, T* moment_b) const {
    return Evaluate(v_b, omega_b, delta, force_b, moment_b,
                    static_cast<RotorState*>(nullptr));
  }

  // The same, with the rotor state (doubles).
  bool EvaluateWithState(const double* v_b, const double* omega_b,
                         const double* delta, double* force_b, double* moment_b,
                         RotorState* state) const {
    return Evaluate(v_b, omega_b, delta, force_b, moment_b, state);
  }

 private:
  struct QuadraturePoint {
    double r = 0, rb = 0, weight = 0, cos_psi = 1, sin_psi = 0;
  };

  template <typename T>
  static double Value(const T& x) {
    return x.a;
  }
  static double Value(const double& x) { return x; }

  // The steps of Evaluate, in order (the notation at the top of the file).
  // 1. The hub's velocity and the body rates in shaft axes.
  template <typename T>
  struct Shaft {
    T us, vs, ws, ps, qs;
  };
  template <typename T>
  Shaft<T> ShaftKinematics(const T* v_b, const T* omega_b) const {
    const MainRotorData& mr = data_.main_rotor;
    const T& u = v_b[0];
    const T& v = v_b[1];
    const T& w = v_b[2];
    const T& p = omega_b[0];
    const T& q = omega_b[1];
    const T& r = omega_b[2];
    // r_h = (xh, 0, zh).
    const double xh = -mr.cg_ahead_of_hub, zh = -mr.hub_height;
    const T uh = u + q * zh;
    const T vh = v + r * xh - p * zh;
    const T wh = w - q * xh;
    const double cg = std::cos(mr.shaft_tilt), sg = std::sin(mr.shaft_tilt);
    return {uh * cg + wh * sg, vh, -uh * sg + wh * cg, p * cg + r * sg, q};
  }

  // 2. One quadrature pass: the flap equations A b = c + c_v v0 + c_g (v0 g)
  // and the revolution averages the thrust needs.
  template <typename T>
  struct FlapTerms {
    T A[3][3], c[3], c_v[3], c_g[3];
    T s0, qc, q1, qg, qb[3];
  };
  template <typename T>
  FlapTerms<T> AccumulateFlapTerms(const Shaft<T>& s, const T* delta) const {
    const MainRotorData& mr = data_.main_rotor;
    const double omega = mr.rotor_speed;
    const double K = 0.5 * density_ * mr.chord * mr.lift_slope;
    const double inv_io2 =
        1.0 / (mr.flap_inertia * omega * omega);  // 1/(I_beta Omega^2)
    const double lb2 = 1.0 + mr.flap_stiffness * inv_io2;
    const T& th0 = delta[0];
    const T& th1s = delta[1];
    const T& th1c = delta[2];
    FlapTerms<T> f;
    for (int i = 0; i < 3; ++i) {
      f.c[i] = f.c_v[i] = f.c_g[i] = T(0.0);
      for (int j = 0; j < 3; ++j) f.A[i][j] = T(0.0);
    }
    f.s0 = f.qc = f.q1 = f.qg = T(0.0);
    for (int j = 0; j < 3; ++j) f.qb[j] = T(0.0);
    for (const QuadraturePoint& pt : points_) {
      const double cp = pt.cos_psi, sp = pt.sin_psi;
      const T ut = omega * pt.r + s.us * sp + s.vs * cp;
      const T ur = s.us * cp - s.vs * sp;
      const T pc = -s.ws - pt.r * (s.ps * sp + s.qs * cp);
      const T th = th0 + mr.twist * pt.rb + th1c * cp + th1s * sp;
      const T e[3] = {ur, cp * ur - pt.r * omega * sp,
                      sp * ur + pt.r * omega * cp};
      const T evg = pt.rb * ur;
      const T wut = pt.weight * ut;
      const T lever = (K * inv_io2 * pt.r) * wut;  // flap moment per U_P
      const T forcing = lever * (ut * th - pc);
      const double h[3] = {1.0, 2.0 * cp, 2.0 * sp};
      for (int i = 0; i < 3; ++i) {
        const T hl = h[i] * lever;
        for (int j = 0; j < 3; ++j) f.A[i][j] += hl * e[j];
        f.c[i] += h[i] * forcing;
        f.c_v[i] -= hl;
        f.c_g[i] -= hl * evg;
      }
      f.s0 += wut * ut * th;
      f.qc += wut * pc;
      f.q1 += wut;
      f.qg += wut * evg;
      for (int j = 0; j < 3; ++j) f.qb[j] += wut * e[j];
    }
    f.A[0][0] += lb2;
    f.A[1][1] += lb2 - 1.0;
    f.A[2][2] += lb2 - 1.0;
    f.c[1] += 2.0 * s.ps / omega;
    f.c[2] -= 2.0 * s.qs / omega;
    return f;
  }

  // 3. Flapping b = b_c + b_v v0 + b_g v0 g, B = A^-1 by the adjugate, and
  // U(v0) = <U_T U_P> = u0 + u1 v0 + u2 v0 g.
  template <typename T>
  struct Flapping {
    T b_c[3], b_v[3], b_g[3];
    T u0, u1, u2;
  };
  template <typename T>
  static Flapping<T> SolveFlapping(const FlapTerms<T>& f) {
    T adj[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        adj[i][j] = f.A[j1][i1] * f.A[j2][i2] - f.A[j1][i2] * f.A[j2][i1];
      }
    }
    const T det =
        f.A[0][0] * adj[0][0] + f.A[0][1] * adj[1][0] + f.A[0][2] * adj[2][0];
    Flapping<T> b;
    for (int i = 0; i < 3; ++i) {
      b.b_c[i] = b.b_v[i] = b.b_g[i] = T(0.0);
      for (int j = 0; j < 3; ++j) {
        b.b_c[i] += adj[i][j] * f.c[j];
        b.b_v[i] += adj[i][j] * f.c_v[j];
        b.b_g[i] += adj[i][j] * f.c_g[j];
      }
      b.b_c[i] /= det;
      b.b_v[i] /= det;
      b.b_g[i] /= det;
    }
    b.u0 = f.qc;
    b.u1 = f.q1;
    b.u2 = f.qg;
    for (int j = 0; j < 3; ++j) {
      b.u0 += f.qb[j] * b.b_c[j];
      b.u1 += f.qb[j] * b.b_v[j];
      b.u2 += f.qb[j] * b.b_g[j];
    }
    return b;
  }

  // 4. The inflow: F(v0) = T_G(v0) - Nb (K s0 - (K + Kd delta(T_G)) U(v0))
  // by kInflowNewtonSteps Newton steps; false where it has not converged.
  template <typename T>
  struct Inflow {
    T v0, g, t_glauert, blade_delta;
  };
  template <typename T>
  bool SolveInflow(const Shaft<T>& s, const T& s0, const Flapping<T>& b,
                   Inflow<T>* inflow) const {
    using std::abs;
    using std::sqrt;
    const MainRotorData& mr = data_.main_rotor;
    const double rho = density_;
    const double K = 0.5 * rho * mr.chord * mr.lift_slope;
    const double Kd = 0.5 * rho * mr.chord;
    const double nb = mr.blades;
    const double area = kPi * mr.radius * mr.radius;
    const double tip = mr.rotor_speed * mr.radius;
    const double t_ref = rho * area * tip * tip;
    const double gradient_on =
        mr.inflow == InflowModel::kLinearGradient ? 1.0 : 0.0;
    // V_ip^2 plus a floor (kGlauertFloor Omega R)^2 that keeps
    // sqrt(V_ip^2 + W^2) differentiable at zero thrust in hover (the
    // relative change of v_0 is below 1e-14 elsewhere).
    const T vip2 = s.us * s.us + s.vs * s.vs +
                   (kGlauertFloor * tip) * (kGlauertFloor * tip);
    const T t_zero = nb * (K * s0 - (K + Kd * mr.drag_d0) * b.u0);
    // Start: momentum theory at the no-inflow thrust, smooth in its sign.
    T v0 =
        t_zero / sqrt(2.0 * rho * area *
                      sqrt(t_zero * t_zero + (1e-3 * t_ref) * (1e-3 * t_ref)));
    T f_value(0.0), g(0.0), t_glauert(0.0), blade_delta(0.0);
    for (int step = 0; step < kInflowNewtonSteps; ++step) {
      const T W = v0 - s.ws;
      const T S = sqrt(vip2 + W * W);
      g = gradient_on / (S + W);
      const T dg = -g * g * (W / S + 1.0);
      t_glauert = 2.0 * rho * area * v0 * S;
      const T dt_glauert = 2.0 * rho * area * (S + v0 * W / S);
      const T ct = t_glauert / t_ref;
      blade_delta = mr.drag_d0 + mr.drag_d2 * ct * ct;
      const T d_delta = 2.0 * mr.drag_d2 * ct / t_ref * dt_glauert;
      const T U = b.u0 + b.u1 * v0 + b.u2 * v0 * g;
      const T dU = b.u1 + b.u2 * (g + v0 * dg);
      f_value = t_glauert - nb * (K * s0 - (K + Kd * blade_delta) * U);
      const T df =
          dt_glauert + nb * (Kd * d_delta * U + (K + Kd * blade_delta) * dU);
      v0 -= f_value / df;
    }
    if (!(abs(Value(f_value)) <= kInflowTolerance * t_ref)) return false;
    {
      // g, T and delta at the final v0.
      const T W = v0 - s.ws;
      const T S = sqrt(vip2 + W * W);
      g = gradient_on / (S + W);
      t_glauert = 2.0 * rho * area * v0 * S;
      const T ct = t_glauert / t_ref;
      blade_delta = mr.drag_d0 + mr.drag_d2 * ct * ct;
    }
    *inflow = {v0, g, t_glauert, blade_delta};
    return true;
  }

  // 5. The main rotor's hub loads (a second pass) at the solved v0 and b,
  // in body axes about the centre of gravity; *torque is Q.
  template <typename T>
  void HubLoads(const Shaft<T>& s, const T* delta, const Inflow<T>& inflow,
                const T* b, T* force, T* moment, T* torque) const {
    const MainRotorData& mr = data_.main_rotor;
    const double omega = mr.rotor_speed;
    const double K = 0.5 * density_ * mr.chord * mr.lift_slope;
    const double Kd = 0.5 * density_ * mr.chord;
    const double nb = mr.blades;
    const T& th0 = delta[0];
    const T& th1s = delta[1];
    const T& th1c = delta[2];
    const T& v0 = inflow.v0;
    const T vg = v0 * inflow.g;
    T xs(0.0), ys(0.0), zs(0.0), q_rotor(0.0);
    for (const QuadraturePoint& pt : points_) {
      const double cp = pt.cos_psi, sp = pt.sin_psi;
      const T ut = omega * pt.r + s.us * sp + s.vs * cp;
      const T ur = s.us * cp - s.vs * sp;
      const T th = th0 + mr.twist * pt.rb + th1c * cp + th1s * sp;
      const T beta = b[0] + b[1] * cp + b[2] * sp;
      const T rbeta_dot = pt.r * omega * (b[2] * cp - b[1] * sp);
      const T up = v0 + vg * pt.rb * ur - s.ws + rbeta_dot + beta * ur -
                   pt.r * (s.ps * sp + s.qs * cp);
      const T fn = K * ut * (ut * th - up) - Kd * inflow.blade_delta * ut * up;
      const T ft = K * up * (ut * th - up) + Kd * inflow.blade_delta * ut * ut;
      xs += pt.weight * (fn * beta * cp - ft * sp);
      ys += pt.weight * (-fn * beta * sp - ft * cp);
      zs -= pt.weight * fn;
      q_rotor += pt.weight * pt.r * ft;
    }
    xs *= nb;
    ys *= nb;
    zs *= nb;
    q_rotor *= nb;
    const T ls = -0.5 * nb * mr.flap_stiffness * b[2];
    const T ms = -0.5 * nb * mr.flap_stiffness * b[1];
    // Shaft -> body: (a, b, c)_s -> (a cg - c sg, b, a sg + c cg).
    const double cg = std::cos(mr.shaft_tilt), sg = std::sin(mr.shaft_tilt);
    force[0] = xs * cg - zs * sg;
    force[1] = ys;
    force[2] = xs * sg + zs * cg;
    moment[0] = ls * cg - q_rotor * sg;
    moment[1] = ms;
    moment[2] = ls * sg + q_rotor * cg;
    // + r_h x F, r_h = (xh, 0, zh).
    const double xh = -mr.cg_ahead_of_hub, zh = -mr.hub_height;
    moment[0] += -zh * force[1];
    moment[1] += zh * force[0] - xh * force[2];
    moment[2] += xh * force[1];
    *torque = q_rotor;
  }

  // 6. The tail rotor's thrust Y_T along +y, hub at (-l_T, 0, -h_T), its
  // inflow solved as the main rotor's; false where it has not converged.
  template <typename T>
  bool TailRotorThrust(const T* v_b, const T* omega_b, const T& th0T,
                       T* y_tail) const {
    using std::abs;
    using std::sqrt;
    const TailRotorData& tr = data_.tail_rotor;
    const double tip_t = tr.rotor_speed * tr.radius;
    const T ut_t = v_b[0] - omega_b[1] * tr.height;
    const T vt_t = v_b[1] - omega_b[2] * tr.arm + omega_b[0] * tr.height;
    const T wt_t = v_b[2] + omega_b[1] * tr.arm;
    const T mu2 = (ut_t * ut_t + wt_t * wt_t) / (tip_t * tip_t) +
                  kGlauertFloor * kGlauertFloor;
    const T muz = -vt_t / tip_t;
    const double solidity = tr.blades * tr.chord / (kPi * tr.radius);
    const double half_as = 0.5 * tr.lift_slope * solidity;
    // C_T(lambda) = ct_zero - half_as lambda / 2.
    const T ct_zero = half_as * (th0T * (1.0 / 3.0 + 0.5 * mu2) + 0.5 * muz);
    T lambda = ct_zero / sqrt(2.0 * sqrt(ct_zero * ct_zero + 1e-8));
    T ft_value(0.0);
    for (int step = 0; step < kInflowNewtonSteps; ++step) {
      const T W = lambda - muz;
      const T S = sqrt(mu2 + W * W);
      ft_value = 2.0 * lambda * S - (ct_zero - 0.5 * half_as * lambda);
      const T df = 2.0 * S + 2.0 * lambda * W / S + 0.5 * half_as;
      lambda -= ft_value / df;
    }
    if (!(abs(Value(ft_value)) <= kInflowTolerance)) return false;
    const T ct_tail = ct_zero - 0.5 * half_as * lambda;
    *y_tail =
        ct_tail * (density_ * kPi * tr.radius * tr.radius * tip_t * tip_t);
    return true;
  }

  // 7. Fuselage, tailplane and fin (small-angle products, no division by
  // V): their forces X_f, Y_f, Z_f, Z_tp, Y_fn and moments M_f, N_f.
  template <typename T>
  struct Airframe {
    T x_f, y_f, z_f, m_f, n_f, z_tp, y_fn;
  };
  template <typename T>
  Airframe<T> AirframeLoads(const T* v_b, const T* omega_b) const {
    const double rho = density_;
    const T& u = v_b[0];
    const T& v = v_b[1];
    const T& w = v_b[2];
    const T& p = omega_b[0];
    const T& q = omega_b[1];
    const T& r = omega_b[2];
    T speed, e[3];
    AirspeedAndDirection(v_b, &speed, e);
    const T v2 = u * u + v * v + w * w;
    const FuselageData& fu = data_.fuselage;
    const double f_scale = (rho / fu.reference_density) /
                           (fu.reference_speed * fu.reference_speed);
    // V^2 sin^k(a) for sin(a) = w / V and sin(b) = v / V, k = 0..3.
    const T qa[4] = {v2, speed * w, w * w, w * w * e[2]};
    const T qb[4] = {v2, speed * v, v * v, v * v * e[1]};
    Airframe<T> a;
    a.x_f = a.z_f = a.m_f = a.y_f = T(0.0);
    for (int k = 0; k < 4; ++k) {
      a.x_f += fu.x[k] * qa[k];
      a.z_f += fu.z[k] * qa[k];
      a.m_f += fu.m[k] * qa[k];
      a.y_f += fu.y[k] * qb[k];
    }
    a.x_f *= f_scale;
    a.z_f *= f_scale;
    a.m_f *= f_scale;
    a.y_f *= f_scale;
    a.n_f = f_scale * fu.n_beta * qb[1];
    const SurfaceData& tp = data_.tailplane;
    a.z_tp = -0.5 * rho * tp.area * tp.lift_slope *
             (tp.incidence * v2 + speed * (w + q * tp.arm));
    const SurfaceData& fin = data_.fin;
    a.y_fn = -0.5 * rho * fin.area * fin.lift_slope *
             (fin.incidence * v2 + speed * (v - r * fin.arm + p * fin.height));
    return a;
  }

  // The law: steps 1-7, then the sums about the centre of gravity.
  template <typename T>
  bool Evaluate(const T* v_b, const T* omega_b, const T* delta, T* force_b,
                T* moment_b, RotorState* state) const {
    const Shaft<T> shaft = ShaftKinematics(v_b, omega_b);
    const FlapTerms<T> terms = AccumulateFlapTerms(shaft, delta);
    const Flapping<T> flapping = SolveFlapping(terms);
    Inflow<T> inflow;
    if (!SolveInflow(shaft, terms.s0, flapping, &inflow)) return false;
    const T vg = inflow.v0 * inflow.g;
    T b[3];
    for (int i = 0; i < 3; ++i) {
      b[i] =
          flapping.b_c[i] + flapping.b_v[i] * inflow.v0 + flapping.b_g[i] * vg;
    }
    T rotor_force[3], rotor_moment[3], torque;
    HubLoads(shaft, delta, inflow, b, rotor_force, rotor_moment, &torque);
    T y_tail;
    if (!TailRotorThrust(v_b, omega_b, delta[3], &y_tail)) return false;
    const Airframe<T> a = AirframeLoads(v_b, omega_b);
    const TailRotorData& tr = data_.tail_rotor;
    const SurfaceData& tp = data_.tailplane;
    const SurfaceData& fin = data_.fin;
    force_b[0] = rotor_force[0] + a.x_f;
    force_b[1] = rotor_force[1] + y_tail + a.y_f + a.y_fn;
    force_b[2] = rotor_force[2] + a.z_f + a.z_tp;
    moment_b[0] = rotor_moment[0] + tr.height * y_tail + fin.height * a.y_fn;
    moment_b[1] = rotor_moment[1] + a.m_f + tp.arm * a.z_tp;
    moment_b[2] = rotor_moment[2] - tr.arm * y_tail + a.n_f - fin.arm * a.y_fn;
    if (state != nullptr) {
      state->inflow = Value(inflow.v0);
      state->gradient = Value(inflow.g);
      state->b0 = Value(b[0]);
      state->b1c = Value(b[1]);
      state->b1s = Value(b[2]);
      state->thrust = Value(inflow.t_glauert);
      state->torque = Value(torque);
      state->tail_thrust = Value(y_tail);
    }
    return true;
  }

  HelicopterData data_;
  double density_ = 0;  // rho [kg/m^3], held constant
  std::vector<QuadraturePoint> points_;
};

}  // namespace ifd

#endif  // IFD_MODEL_HELICOPTER_LAW_H_
