// The time laws of a maneuver file (docs/maneuvers.md): a scalar law (roll
// angle, heading) or a vector law (position, angular velocity) is a sum of
// terms, each an analytic primitive or a muParser expression of t and T.
// Every term gives its value and its first two time derivatives: exactly for
// the primitives, by 5-point central differences for expressions and tables
// (those derivatives seed only the trims, unless a constraint takes a
// velocity from a law, see docs/maneuvers.md).
//
// Notation: t [s] time in the period, T [s] the period, V [m/s] the
// reference speed; s = (t - t0) / (t1 - t0) clamped to [0, 1] for the
// transition primitives. Units are those of the law (m for positions, deg
// for the scalar angle laws, rad/s for an angular velocity).
#ifndef IFD_MANEUVERS_FILES_MOTION_TERMS_H_
#define IFD_MANEUVERS_FILES_MOTION_TERMS_H_

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"

namespace ifd {

// Value, rate and acceleration of a law at one time.
struct ScalarSample {
  double value = 0, rate = 0, acceleration = 0;
};
struct VectorSample {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

class ScalarTerm {
 public:
  virtual ~ScalarTerm() = default;
  virtual ScalarSample At(double t) const = 0;
};

class VectorTerm {
 public:
  virtual ~VectorTerm() = default;
  virtual VectorSample At(double t) const = 0;
};

// A sum of terms (an empty law is zero).
class ScalarLaw {
 public:
  void Add(std::shared_ptr<const ScalarTerm> term);
  ScalarSample At(double t) const;
  bool empty() const { return terms_.empty(); }

 private:
  std::vector<std::shared_ptr<const ScalarTerm>> terms_;
};

class VectorLaw {
 public:
  void Add(std::shared_ptr<const VectorTerm> term);
  VectorSample At(double t) const;
  bool empty() const { return terms_.empty(); }

 private:
  std::vector<std::shared_ptr<const VectorTerm>> terms_;
};

// --- Scalar primitives -----------------------------------------------------

// sum_k c_k t^k.
std::shared_ptr<const ScalarTerm> MakePolynomial(std::vector<double> c);
// change t / T: a uniform change over the period.
std::shared_ptr<const ScalarTerm> MakeRamp(double change, double period);
// a sin(2 pi cycles t / T + phase), phase [rad].
std::shared_ptr<const ScalarTerm> MakeSinusoid(double amplitude, double cycles,
                                               double phase, double period);
// a (1 - cos(2 pi s)) / 2 on [t0, t1], zero outside (C1, back to zero).
std::shared_ptr<const ScalarTerm> MakeCosineBump(double amplitude, double t0,
                                                 double t1);
// a (10 s^3 - 15 s^4 + 6 s^5): from 0 before t0 to a after t1, with zero
// rate and acceleration at both ends (C2).
std::shared_ptr<const ScalarTerm> MakeQuintic(double amplitude, double t0,
                                              double t1);

// A muParser expression of t, T and V (and muParser's constants and
// functions: pi (also _pi), _e, sin, cos, ...). Returns nullptr with *error
// "position P: <muParser message>" (P counted from 1) when it does not parse
// or does not evaluate to a finite number at t = 0.
std::shared_ptr<const ScalarTerm> MakeExpression(const std::string& text,
                                                 double period, double speed,
                                                 std::string* error);

// A table (t_k, y_k), strictly increasing t_k, interpolated by the cubic
// Hermite spline with Catmull-Rom (finite-difference) slopes, the end slopes
// one-sided; constant beyond the ends. At least 2 points. Returns nullptr
// with *error ("row R: ...") if the times do not increase.
std::shared_ptr<const ScalarTerm> MakeTable(const std::vector<double>& t,
                                            const std::vector<double>& y,
                                            std::string* error);

// factor * term (value, rate and acceleration): the amplitude continuation
// of docs/maneuvers.md scales a path's departures from steady flight so.
std::shared_ptr<const ScalarTerm> MakeScaled(
    std::shared_ptr<const ScalarTerm> term, double factor);

// --- Vector primitives -----------------------------------------------------

// e_axis s(t): a scalar term on one inertial axis (0, 1, 2).
std::shared_ptr<const VectorTerm> MakeOnAxis(
    int axis, std::shared_ptr<const ScalarTerm> term);
// start + v t: a straight line at constant velocity.
std::shared_ptr<const VectorTerm> MakeLine(const Eigen::Vector3d& start,
                                           const Eigen::Vector3d& velocity);
// The helix about i_1 of radius R advancing `pitch` per turn:
//   ((pitch turns / T) t, R cos chi, R sin chi), chi = 2 pi turns t / T + phi0.
std::shared_ptr<const VectorTerm> MakeHelix(double radius, double pitch,
                                            double turns, double phase,
                                            double period);
// A horizontal circle of radius R from the origin, tangent to i_1, turning
// right (sense +1) or left (-1): (R sin chi, sense R (1 - cos chi), 0),
// chi = 2 pi turns t / T.
std::shared_ptr<const VectorTerm> MakeCircle(double radius, double turns,
                                             int sense, double period);
// A level turn at speed V from the origin along i_1 between straight legs:
// the heading changes by `change` [rad] (positive to the right) between t0
// and t1, its rate rising over the first `entry` seconds by the quintic
// step 10 s^3 - 15 s^4 + 6 s^5, holding change / (t1 - t0 - entry), and
// falling over the last `entry` seconds (2 entry <= t1 - t0): the roll-in,
// the steady turn and the roll-out of a coordinated turn. The position is
// the integral of V (cos psi, sin psi, 0); before t0 and after t1 straight
// legs at V.
std::shared_ptr<const VectorTerm> MakeTurn(double change, double t0, double t1,
                                           double entry, double speed);

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_MOTION_TERMS_H_
