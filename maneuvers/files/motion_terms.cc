#include "ifd/maneuvers/files/motion_terms.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "muParser.h"

namespace ifd {

void ScalarLaw::Add(std::shared_ptr<const ScalarTerm> term) {
  CHECK(term != nullptr);
  terms_.push_back(std::move(term));
}

ScalarSample ScalarLaw::At(double t) const {
  ScalarSample sum;
  for (const auto& term : terms_) {
    const ScalarSample s = term->At(t);
    sum.value += s.value;
    sum.rate += s.rate;
    sum.acceleration += s.acceleration;
  }
  return sum;
}

void VectorLaw::Add(std::shared_ptr<const VectorTerm> term) {
  CHECK(term != nullptr);
  terms_.push_back(std::move(term));
}

VectorSample VectorLaw::At(double t) const {
  VectorSample sum;
  for (const auto& term : terms_) {
    const VectorSample s = term->At(t);
    sum.value += s.value;
    sum.rate += s.rate;
    sum.acceleration += s.acceleration;
  }
  return sum;
}

namespace {

class Polynomial final : public ScalarTerm {
 public:
  explicit Polynomial(std::vector<double> c) : c_(std::move(c)) {}
  ScalarSample At(double t) const override {
    // Horner for the value and both derivatives.
    ScalarSample s;
    for (int k = static_cast<int>(c_.size()) - 1; k >= 0; --k) {
      s.acceleration = s.acceleration * t + 2.0 * s.rate;
      s.rate = s.rate * t + s.value;
      s.value = s.value * t + c_[k];
    }
    return s;
  }

 private:
  std::vector<double> c_;
};

class Ramp final : public ScalarTerm {
 public:
  Ramp(double change, double period) : change_(change), period_(period) {}
  ScalarSample At(double t) const override {
    return {change_ * t / period_, change_ / period_, 0.0};
  }

 private:
  double change_, period_;
};

class Sinusoid final : public ScalarTerm {
 public:
  Sinusoid(double amplitude, double cycles, double phase, double period)
      : a_(amplitude), w_(2.0 * kPi * cycles / period), phase_(phase) {}
  ScalarSample At(double t) const override {
    const double x = w_ * t + phase_;
    return {a_ * std::sin(x), a_ * w_ * std::cos(x),
            -a_ * w_ * w_ * std::sin(x)};
  }

 private:
  double a_, w_, phase_;
};

class CosineBump final : public ScalarTerm {
 public:
  CosineBump(double amplitude, double t0, double t1)
      : a_(amplitude), t0_(t0), t1_(t1) {}
  ScalarSample At(double t) const override {
    if (t <= t0_ || t >= t1_) return {};
    const double w = 2.0 * kPi / (t1_ - t0_);
    const double x = w * (t - t0_);
    return {0.5 * a_ * (1.0 - std::cos(x)), 0.5 * a_ * w * std::sin(x),
            0.5 * a_ * w * w * std::cos(x)};
  }

 private:
  double a_, t0_, t1_;
};

class Quintic final : public ScalarTerm {
 public:
  Quintic(double amplitude, double t0, double t1)
      : a_(amplitude), t0_(t0), t1_(t1) {}
  ScalarSample At(double t) const override {
    if (t <= t0_) return {};
    if (t >= t1_) return {a_, 0.0, 0.0};
    const double d = t1_ - t0_;
    const double s = (t - t0_) / d;
    const double s2 = s * s;
    return {a_ * s2 * s * (10.0 - 15.0 * s + 6.0 * s2),
            a_ / d * 30.0 * s2 * (1.0 - 2.0 * s + s2),
            a_ / (d * d) * 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2)};
  }

 private:
  double a_, t0_, t1_;
};

// muParser holds a pointer to the variable t: the parser and t live
// together, never copied. At() is not thread-safe (it sets t).
class Expression final : public ScalarTerm {
 public:
  Expression(double period) : h_(1e-3 * period) {}
  bool Parse(const std::string& text, double period, double speed,
             std::string* error) {
    try {
      parser_.DefineVar("t", &t_);
      parser_.DefineConst("T", period);
      parser_.DefineConst("V", speed);
      parser_.DefineConst("pi", kPi);  // muParser itself names it _pi
      parser_.SetExpr(text);
      t_ = 0.0;
      const double value = parser_.Eval();
      if (!std::isfinite(value)) {
        *error = "the expression '" + text + "' is not finite at t = 0";
        return false;
      }
    } catch (const mu::Parser::exception_type& e) {
      *error = "position " + std::to_string(e.GetPos() + 1) +
               " of the expression '" + text + "': " + e.GetMsg();
      return false;
    }
    return true;
  }
  ScalarSample At(double t) const override {
    const double f0 = Eval(t), fp1 = Eval(t + h_), fm1 = Eval(t - h_);
    const double fp2 = Eval(t + 2 * h_), fm2 = Eval(t - 2 * h_);
    return {
        f0, (-fp2 + 8.0 * fp1 - 8.0 * fm1 + fm2) / (12.0 * h_),
        (-fp2 + 16.0 * fp1 - 30.0 * f0 + 16.0 * fm1 - fm2) / (12.0 * h_ * h_)};
  }

 private:
  double Eval(double t) const {
    t_ = t;
    try {
      return parser_.Eval();
    } catch (const mu::Parser::exception_type&) {
      return std::nan("");
    }
  }
  mutable mu::Parser parser_;
  mutable double t_ = 0;
  double h_;  // differencing step [s]
};

class Table final : public ScalarTerm {
 public:
  Table(std::vector<double> t, std::vector<double> y)
      : t_(std::move(t)), y_(std::move(y)), m_(t_.size()) {
    const int n = static_cast<int>(t_.size());
    for (int k = 0; k < n; ++k) {
      const int lo = std::max(k - 1, 0), hi = std::min(k + 1, n - 1);
      m_[k] = (y_[hi] - y_[lo]) / (t_[hi] - t_[lo]);
    }
  }
  ScalarSample At(double t) const override {
    const int n = static_cast<int>(t_.size());
    if (t <= t_[0]) return {y_[0], 0.0, 0.0};
    if (t >= t_[n - 1]) return {y_[n - 1], 0.0, 0.0};
    int k = 0;
    while (t > t_[k + 1]) ++k;
    const double h = t_[k + 1] - t_[k];
    const double s = (t - t_[k]) / h, s2 = s * s, s3 = s2 * s;
    const double y0 = y_[k], y1 = y_[k + 1], m0 = h * m_[k], m1 = h * m_[k + 1];
    return {(2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * m0 +
                (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * m1,
            ((6 * s2 - 6 * s) * y0 + (3 * s2 - 4 * s + 1) * m0 +
             (-6 * s2 + 6 * s) * y1 + (3 * s2 - 2 * s) * m1) /
                h,
            ((12 * s - 6) * y0 + (6 * s - 4) * m0 + (-12 * s + 6) * y1 +
             (6 * s - 2) * m1) /
                (h * h)};
  }

 private:
  std::vector<double> t_, y_, m_;
};

class Scaled final : public ScalarTerm {
 public:
  Scaled(std::shared_ptr<const ScalarTerm> term, double factor)
      : term_(std::move(term)), factor_(factor) {}
  ScalarSample At(double t) const override {
    ScalarSample s = term_->At(t);
    s.value *= factor_;
    s.rate *= factor_;
    s.acceleration *= factor_;
    return s;
  }

 private:
  std::shared_ptr<const ScalarTerm> term_;
  double factor_;
};

class OnAxis final : public VectorTerm {
 public:
  OnAxis(int axis, std::shared_ptr<const ScalarTerm> term)
      : axis_(axis), term_(std::move(term)) {}
  VectorSample At(double t) const override {
    const ScalarSample s = term_->At(t);
    VectorSample v;
    v.value[axis_] = s.value;
    v.rate[axis_] = s.rate;
    v.acceleration[axis_] = s.acceleration;
    return v;
  }

 private:
  int axis_;
  std::shared_ptr<const ScalarTerm> term_;
};

class Line final : public VectorTerm {
 public:
  Line(const Eigen::Vector3d& start, const Eigen::Vector3d& velocity)
      : start_(start), velocity_(velocity) {}
  VectorSample At(double t) const override {
    VectorSample v;
    v.value = start_ + velocity_ * t;
    v.rate = velocity_;
    return v;
  }

 private:
  Eigen::Vector3d start_, velocity_;
};

class Helix final : public VectorTerm {
 public:
  Helix(double radius, double pitch, double turns, double phase, double period)
      : radius_(radius),
        advance_(pitch * turns / period),
        turns_(turns),
        phase_(phase),
        period_(period) {}
  VectorSample At(double t) const override {
    // The same arithmetic as HelicoidalRollMotion (maneuvers/helicoidal_roll).
    const double chi = 2.0 * kPi * turns_ * t / period_ + phase_;
    const double chi_dot = 2.0 * kPi * turns_ / period_;
    VectorSample v;
    v.value << advance_ * t, radius_ * std::cos(chi), radius_ * std::sin(chi);
    v.rate << advance_, -radius_ * chi_dot * std::sin(chi),
        radius_ * chi_dot * std::cos(chi);
    v.acceleration << 0.0, -radius_ * chi_dot * chi_dot * std::cos(chi),
        -radius_ * chi_dot * chi_dot * std::sin(chi);
    return v;
  }

 private:
  double radius_, advance_, turns_, phase_, period_;
};

class Circle final : public VectorTerm {
 public:
  Circle(double radius, double turns, int sense, double period)
      : radius_(radius), w_(2.0 * kPi * turns / period), sense_(sense) {}
  VectorSample At(double t) const override {
    const double chi = w_ * t, r = radius_, s = sense_;
    VectorSample v;
    v.value << r * std::sin(chi), s * r * (1.0 - std::cos(chi)), 0.0;
    v.rate << r * w_ * std::cos(chi), s * r * w_ * std::sin(chi), 0.0;
    v.acceleration << -r * w_ * w_ * std::sin(chi),
        s * r * w_ * w_ * std::cos(chi), 0.0;
    return v;
  }

 private:
  double radius_, w_;
  int sense_;
};

// A level turn at speed V between straight legs (MakeTurn): the heading
// rate rises by a quintic step over the entry, holds, and falls by one over
// the exit; the heading psi(t) is its integral in closed form, the position
// the integral of V (cos psi, sin psi, 0), by 8-point Gauss-Legendre on a
// table of kTurnPanels panels across the turn (to rounding: psi is a
// polynomial of t on each piece).
class Turn final : public VectorTerm {
 public:
  Turn(double change, double t0, double t1, double entry, double speed)
      : change_(change), t0_(t0), t1_(t1), entry_(entry), speed_(speed) {
    rate_max_ = change / ((t1 - t0) - entry);
    const double h = (t1 - t0) / kTurnPanels;
    table_.resize(kTurnPanels + 1, Eigen::Vector2d::Zero());
    for (int k = 0; k < kTurnPanels; ++k) {
      table_[k + 1] = table_[k] + Integral(t0 + k * h, t0 + (k + 1) * h);
    }
  }

  VectorSample At(double t) const override {
    VectorSample v;
    const double psi = Heading(t), rate = rate_max_ * Shape(t);
    v.rate << speed_ * std::cos(psi), speed_ * std::sin(psi), 0.0;
    v.acceleration << -speed_ * rate * std::sin(psi),
        speed_ * rate * std::cos(psi), 0.0;
    Eigen::Vector2d xy;
    if (t <= t0_) {
      xy << speed_ * t, 0.0;
    } else if (t >= t1_) {
      xy = Eigen::Vector2d(speed_ * t0_, 0.0) + table_.back() +
           speed_ * (t - t1_) *
               Eigen::Vector2d(std::cos(change_), std::sin(change_));
    } else {
      const double h = (t1_ - t0_) / kTurnPanels;
      const int k = std::min(kTurnPanels - 1,
                             static_cast<int>(std::floor((t - t0_) / h)));
      xy = Eigen::Vector2d(speed_ * t0_, 0.0) + table_[k] +
           Integral(t0_ + k * h, t);
    }
    v.value << xy[0], xy[1], 0.0;
    return v;
  }

 private:
  static constexpr int kTurnPanels = 512;

  // The heading rate's shape in [0, 1]: 0 outside [t0, t1], the quintic
  // step w(s) = 10 s^3 - 15 s^4 + 6 s^5 over the entry and its mirror over
  // the exit, 1 between. Its integral from t0: W.
  double Shape(double t) const {
    if (t <= t0_ || t >= t1_) return 0.0;
    const double s = std::min(t - t0_, t1_ - t) / entry_;
    if (s >= 1.0) return 1.0;
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  }
  static double RampIntegral(double s) {  // int_0^s w, s in [0, 1]
    return s * s * s * s * (2.5 - 3.0 * s + s * s);
  }
  double Heading(double t) const {
    if (t <= t0_) return 0.0;
    if (t >= t1_) return change_;
    const double e = entry_;
    double w;
    if (t - t0_ <= e) {
      w = e * RampIntegral((t - t0_) / e);
    } else if (t1_ - t <= e) {
      w = (t1_ - t0_ - e) - e * RampIntegral((t1_ - t) / e);
    } else {
      w = 0.5 * e + (t - t0_ - e);
    }
    return rate_max_ * w;
  }
  // int_a^b V (cos psi, sin psi) dt, 8-point Gauss-Legendre.
  Eigen::Vector2d Integral(double a, double b) const {
    static const double x[4] = {0.1834346424956498, 0.5255324099163290,
                                0.7966664774136267, 0.9602898564975363};
    static const double w[4] = {0.3626837833783620, 0.3137066458778873,
                                0.2223810344533745, 0.1012285362903763};
    const double m = 0.5 * (a + b), r = 0.5 * (b - a);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int k = 0; k < 4; ++k) {
      for (double sign : {-1.0, 1.0}) {
        const double psi = Heading(m + sign * r * x[k]);
        sum += w[k] * Eigen::Vector2d(std::cos(psi), std::sin(psi));
      }
    }
    return speed_ * r * sum;
  }

  double change_, t0_, t1_, entry_, speed_, rate_max_;
  std::vector<Eigen::Vector2d> table_;
};

}  // namespace

std::shared_ptr<const ScalarTerm> MakePolynomial(std::vector<double> c) {
  return std::make_shared<Polynomial>(std::move(c));
}

std::shared_ptr<const ScalarTerm> MakeRamp(double change, double period) {
  CHECK_GT(period, 0.0);
  return std::make_shared<Ramp>(change, period);
}

std::shared_ptr<const ScalarTerm> MakeSinusoid(double amplitude, double cycles,
                                               double phase, double period) {
  CHECK_GT(period, 0.0);
  return std::make_shared<Sinusoid>(amplitude, cycles, phase, period);
}

std::shared_ptr<const ScalarTerm> MakeCosineBump(double amplitude, double t0,
                                                 double t1) {
  CHECK_LT(t0, t1);
  return std::make_shared<CosineBump>(amplitude, t0, t1);
}

std::shared_ptr<const ScalarTerm> MakeQuintic(double amplitude, double t0,
                                              double t1) {
  CHECK_LT(t0, t1);
  return std::make_shared<Quintic>(amplitude, t0, t1);
}

std::shared_ptr<const ScalarTerm> MakeExpression(const std::string& text,
                                                 double period, double speed,
                                                 std::string* error) {
  CHECK_GT(period, 0.0);
  auto expression = std::make_shared<Expression>(period);
  if (!expression->Parse(text, period, speed, error)) return nullptr;
  return expression;
}

std::shared_ptr<const ScalarTerm> MakeTable(const std::vector<double>& t,
                                            const std::vector<double>& y,
                                            std::string* error) {
  CHECK_EQ(t.size(), y.size());
  if (t.size() < 2) {
    *error = "a table needs at least 2 rows, got " + std::to_string(t.size());
    return nullptr;
  }
  for (size_t k = 1; k < t.size(); ++k) {
    if (!(t[k] > t[k - 1])) {
      std::ostringstream message;
      message.precision(10);
      message << "row " << k + 1
              << ": the times must increase, got t = " << t[k] << " after "
              << t[k - 1];
      *error = message.str();
      return nullptr;
    }
  }
  return std::make_shared<Table>(t, y);
}

std::shared_ptr<const ScalarTerm> MakeScaled(
    std::shared_ptr<const ScalarTerm> term, double factor) {
  CHECK(term != nullptr);
  return std::make_shared<Scaled>(std::move(term), factor);
}

std::shared_ptr<const VectorTerm> MakeOnAxis(
    int axis, std::shared_ptr<const ScalarTerm> term) {
  CHECK(axis >= 0 && axis < 3) << axis;
  CHECK(term != nullptr);
  return std::make_shared<OnAxis>(axis, std::move(term));
}

std::shared_ptr<const VectorTerm> MakeLine(const Eigen::Vector3d& start,
                                           const Eigen::Vector3d& velocity) {
  return std::make_shared<Line>(start, velocity);
}

std::shared_ptr<const VectorTerm> MakeHelix(double radius, double pitch,
                                            double turns, double phase,
                                            double period) {
  CHECK_GT(period, 0.0);
  return std::make_shared<Helix>(radius, pitch, turns, phase, period);
}

std::shared_ptr<const VectorTerm> MakeCircle(double radius, double turns,
                                             int sense, double period) {
  CHECK_GT(period, 0.0);
  CHECK(sense == 1 || sense == -1);
  return std::make_shared<Circle>(radius, turns, sense, period);
}

std::shared_ptr<const VectorTerm> MakeTurn(double change, double t0, double t1,
                                           double entry, double speed) {
  CHECK(t0 < t1 && entry > 0 && 2 * entry <= t1 - t0 && speed > 0);
  return std::make_shared<Turn>(change, t0, t1, entry, speed);
}

}  // namespace ifd
