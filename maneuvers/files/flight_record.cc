#include "ifd/maneuvers/files/flight_record.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "Eigen/Dense"
#include "glog/logging.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/notation.h"
#include "ifd/core/rotation.h"
#include "ifd/core/text.h"
#include "ifd/io/csv.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"

namespace ifd {
namespace {

bool IsAngle(int c) { return c == kRoll || c == kPitch || c == kHeading; }

// Linear interpolation of (t, y) at s, clamped to the record's span.
double Interpolate(const std::vector<double>& t, const std::vector<double>& y,
                   double s) {
  if (s <= t.front()) return y.front();
  if (s >= t.back()) return y.back();
  const size_t k = std::upper_bound(t.begin(), t.end(), s) - t.begin();
  const double w = (s - t[k - 1]) / (t[k] - t[k - 1]);
  return (1.0 - w) * y[k - 1] + w * y[k];
}

// The motion that seeds the trims: the columns' periodic fits.
class RecordMotion final : public ReferenceMotion {
 public:
  RecordMotion(std::shared_ptr<const FlightRecord> record, double gravity)
      : record_(std::move(record)), gravity_(gravity) {
    const FlightRecord& r = *record_;
    const int k = RecordHarmonics(r.rows());
    for (int c = 0; c < kNumRecordColumns; ++c) {
      if (!r.has[c]) continue;
      // Roll and heading drift by whole turns, pitch and airspeed not at
      // all; the position's drift (the offset) is fitted.
      double drift = 0;
      const bool fixed = c >= kRoll;
      if (c == kRoll || c == kHeading) {
        drift =
            2 * kPi *
            std::round((r.value[c].back() - r.value[c].front()) / (2 * kPi));
      }
      fit_[c] = PeriodicFit::ByCrossValidation(r.t, r.value[c], r.period(), k,
                                               fixed ? &drift : nullptr);
    }
  }

  Eigen::Vector3d Velocity(double t) const override {
    return {fit_[kX].Rate(t), fit_[kY].Rate(t), fit_[kZ].Rate(t)};
  }
  Eigen::Vector3d Acceleration(double t) const {
    return {fit_[kX].Acceleration(t), fit_[kY].Acceleration(t),
            fit_[kZ].Acceleration(t)};
  }
  // All three angles: the attitude's own rate, psi_dot k + R3(psi) theta_dot
  // j + R3(psi) R2(theta) phi_dot i. Otherwise as a maneuver file's: the
  // path's turn rate v x a / |v|^2 plus the roll rate about the velocity.
  Eigen::Vector3d AngularVelocity(double t) const override {
    const FlightRecord& r = *record_;
    if (r.has[kRoll] && r.has[kPitch] && r.has[kHeading]) {
      const double psi = fit_[kHeading].Value(t);
      const double theta = fit_[kPitch].Value(t);
      const Eigen::Matrix3d r3 =
          Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Matrix3d r2 =
          Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
      return fit_[kHeading].Rate(t) * Eigen::Vector3d::UnitZ() +
             fit_[kPitch].Rate(t) * (r3 * Eigen::Vector3d::UnitY()) +
             fit_[kRoll].Rate(t) * (r3 * r2 * Eigen::Vector3d::UnitX());
    }
    return PathAngularVelocity(Velocity(t), Acceleration(t),
                               r.has[kRoll] ? fit_[kRoll].Rate(t) : 0.0);
  }
  // The record itself, interpolated (exact at its rows): node 1 is held
  // there.
  std::optional<Eigen::Vector3d> Position(double t) const override {
    const FlightRecord& r = *record_;
    return Eigen::Vector3d(Interpolate(r.t, r.value[kX], t),
                           Interpolate(r.t, r.value[kY], t),
                           Interpolate(r.t, r.value[kZ], t));
  }
  double RollGuess(double t) const override {
    if (record_->has[kRoll]) return fit_[kRoll].Value(t);
    return CoordinatedRollGuess(Velocity(t), Acceleration(t), gravity_);
  }
  std::optional<double> HeadingGuess(double t) const override {
    if (!record_->has[kHeading]) return std::nullopt;
    return fit_[kHeading].Value(t);
  }

 private:
  std::shared_ptr<const FlightRecord> record_;
  double gravity_;
  std::array<PeriodicFit, kNumRecordColumns> fit_;
};

}  // namespace

const std::array<const char*, kNumRecordColumns>& RecordColumnNames() {
  static const std::array<const char*, kNumRecordColumns> names = {
      "x", "y", "z", "roll", "pitch", "heading", "airspeed"};
  return names;
}

bool ReadFlightRecord(const std::string& path, FlightRecord* record,
                      std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot read the trajectory file";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseFlightRecord(text.str(), path, record, error);
}

namespace {

// The columns of a record: t and those of RecordColumnNames(), for
// messages.
std::string KnownColumns() {
  std::vector<std::string> known = {"t"};
  for (const char* name : RecordColumnNames()) known.push_back(name);
  return Join(known);
}

// The header: known columns only; t, x, y, z; a roll or a heading (the
// trims' piloting condition). "" if sound, else the problem.
std::string CheckColumns(const CsvTable& table) {
  const auto& names = RecordColumnNames();
  for (const std::string& column : table.columns) {
    if (column != "t" &&
        std::find_if(names.begin(), names.end(), [&](const char* n) {
          return column == n;
        }) == names.end()) {
      return "line 1: unknown column '" + column +
             "' (known: " + KnownColumns() + "; units s, m, deg, m/s)";
    }
  }
  std::vector<std::string> absent;
  if (table.Column("t") < 0) absent.push_back("t");
  for (int c = kX; c <= kZ; ++c) {
    if (table.Column(names[c]) < 0) absent.push_back(names[c]);
  }
  if (!absent.empty()) {
    return "line 1: missing column(s) " + Join(absent) +
           " (a record needs t, x, y, z; columns: " + KnownColumns() + ")";
  }
  if (table.Column("roll") < 0 && table.Column("heading") < 0) {
    return "line 1: neither roll nor heading: the trims need a piloting "
           "condition on the attitude (a roll or a heading column)";
  }
  return "";
}

// The times: at least 4 rows, increasing, bounded; into r->t from 0.
std::string ReadTimes(const CsvTable& table, FlightRecord* r) {
  const int t_column = table.Column("t");
  const int rows = static_cast<int>(table.rows.size());
  if (rows < 4) {
    return std::to_string(rows) +
           " data rows: a record needs at least 4 (and one per node of "
           "the grid)";
  }
  for (int i = 0; i < rows; ++i) {
    const double t = table.rows[i][t_column];
    if (i > 0 && !(t > table.rows[i - 1][t_column])) {
      return "line " + std::to_string(i + 2) + ": t = " + FormatNumber(t) +
             " s does not increase (the line before has t = " +
             FormatNumber(table.rows[i - 1][t_column]) + " s)";
    }
    if (std::abs(t) > limits::kMaxAbsTime) {
      return "line " + std::to_string(i + 2) + ": |t| = " + FormatNumber(t) +
             " s exceeds " + FormatNumber(limits::kMaxAbsTime) + " s";
    }
  }
  const double t0 = table.rows[0][t_column];
  for (int i = 0; i < rows; ++i) r->t.push_back(table.rows[i][t_column] - t0);
  return "";
}

// The raw value of column c at line `where` in range; "" if so.
std::string CheckValue(int c, double raw, const std::string& where) {
  if (c <= kZ && std::abs(raw) > limits::kMaxPosition) {
    return where + " m exceeds " + FormatNumber(limits::kMaxPosition) + " m";
  }
  if (c == kPitch && !(std::abs(raw) < 90.0)) {
    return where +
           " deg: a pitch angle is within (-90, 90) deg (3-2-1 "
           "Euler angles)";
  }
  if (c == kAirspeed &&
      !(raw >= limits::kMinSpeed && raw <= limits::kMaxSpeed)) {
    return where + " m/s is outside [" + FormatNumber(limits::kMinSpeed) +
           ", " + FormatNumber(limits::kMaxSpeed) + "] m/s";
  }
  if ((c == kRoll || c == kHeading) && std::abs(raw) > limits::kMaxAngleDeg) {
    return where + " deg is not an angle of a flight";
  }
  return "";
}

// Column c (present in the table) into r->value[c], SI, the angles
// unwrapped and closing over the period.
std::string ReadColumn(const CsvTable& table, int c, FlightRecord* r) {
  const auto& names = RecordColumnNames();
  const int column = table.Column(names[c]);
  std::vector<double>& y = r->value[c];
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const double raw = table.rows[i][column];
    const std::string where = "line " + std::to_string(i + 2) + ": " +
                              names[c] + " = " + FormatNumber(raw);
    const std::string problem = CheckValue(c, raw, where);
    if (!problem.empty()) return problem;
    double value = IsAngle(c) ? raw * kDegree : raw;
    // Unwrap: a step over 180 deg between rows is a wrap.
    if (IsAngle(c) && i > 0) {
      value += 2 * kPi * std::round((y.back() - value) / (2 * kPi));
    }
    y.push_back(value);
  }
  if (!IsAngle(c)) return "";
  const double change = y.back() - y.front();
  const double turns = c == kPitch ? 0.0 : std::round(change / (2 * kPi));
  const double gap = (change - 2 * kPi * turns) / kDegree;
  if (std::abs(gap) <= 10.0) return "";
  return std::string("the ") + names[c] + " does not close over " +
         "the period (T = " + FormatNumber(r->period()) +
         " s): it changes by " + FormatNumber(change / kDegree) +
         " deg from the first row to " + "the last, " + FormatNumber(gap) +
         " deg from " +
         (c == kPitch ? std::string("zero") : "a whole number of turns") +
         " (the record must span one period)";
}

}  // namespace

bool ParseFlightRecord(const std::string& text, const std::string& source,
                       FlightRecord* record, std::string* error) {
  CsvTable table;
  if (!ParseCsv(text, source, &table, error)) return false;
  FlightRecord r;
  r.source = source;
  std::string problem = CheckColumns(table);
  if (problem.empty()) problem = ReadTimes(table, &r);
  for (int c = 0; c < kNumRecordColumns && problem.empty(); ++c) {
    r.has[c] = table.Column(RecordColumnNames()[c]) >= 0;
    if (r.has[c]) problem = ReadColumn(table, c, &r);
  }
  if (!problem.empty()) {
    *error = source + ": " + problem;
    return false;
  }
  *record = std::move(r);
  return true;
}

std::string FlightRecordCsv(const Trajectory& trajectory, bool airspeed,
                            double mass) {
  std::string csv = "t,x,y,z,roll,pitch,heading";
  if (airspeed) csv += ",airspeed";
  csv += "\n";
  const auto append = [&](double value, bool first = false) {
    AppendExact(value, &csv, !first);
  };
  for (size_t j = 0; j < trajectory.nodes.size(); ++j) {
    const NodeState& node = trajectory.nodes[j];
    const Eigen::Vector3d e = QuaternionToEuler321(node.q.data());
    append(trajectory.t[j], true);
    for (int k = 0; k < 3; ++k) append(node.x[k]);
    for (int k = 0; k < 3; ++k) append(e[k] / kDegree);
    if (airspeed) append(node.pb.head<3>().norm() / mass);
    csv += "\n";
  }
  return csv;
}

bool CheckRecordForGrid(const FlightRecord& record, int n, std::string* error) {
  if (record.rows() >= n + 1) return true;
  *error = record.source + ": " + std::to_string(record.rows()) +
           " data rows are too few for a grid of " + std::to_string(n) +
           " elements (at least n + 1 = " + std::to_string(n + 1) +
           ", one per node; or fewer --elements)";
  return false;
}

int RecordHarmonics(int rows) {
  return std::max(1, std::min(16, (rows - 3) / 4));
}

PeriodicFit::PeriodicFit(const std::vector<double>& t,
                         const std::vector<double>& y, double period,
                         int harmonics, const double* fixed_drift)
    : period_(period) {
  CHECK_EQ(t.size(), y.size());
  CHECK_GT(period, 0.0);
  const int rows = static_cast<int>(t.size());
  const bool fit_drift = fixed_drift == nullptr;
  const int columns = 1 + (fit_drift ? 1 : 0) + 2 * harmonics;
  CHECK_GE(rows, columns);
  Eigen::MatrixXd a(rows, columns);
  Eigen::VectorXd b(rows);
  for (int i = 0; i < rows; ++i) {
    const double s = t[i] / period;
    int col = 0;
    a(i, col++) = 1.0;
    if (fit_drift) a(i, col++) = s;
    for (int k = 1; k <= harmonics; ++k) {
      a(i, col++) = std::cos(2 * kPi * k * s);
      a(i, col++) = std::sin(2 * kPi * k * s);
    }
    b[i] = y[i] - (fit_drift ? 0.0 : *fixed_drift * s);
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  int col = 0;
  mean_ = c[col++];
  drift_ = fit_drift ? c[col++] : *fixed_drift;
  for (int k = 1; k <= harmonics; ++k) {
    a_.push_back(c[col++]);
    b_.push_back(c[col++]);
  }
}

PeriodicFit PeriodicFit::ByCrossValidation(const std::vector<double>& t,
                                           const std::vector<double>& y,
                                           double period, int max_harmonics,
                                           const double* fixed_drift) {
  const int rows = static_cast<int>(t.size());
  PeriodicFit best;
  double best_score = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= max_harmonics; ++k) {
    const int p = 1 + (fixed_drift == nullptr ? 1 : 0) + 2 * k;
    if (k > 1 && p >= rows) break;  // k = 1 fits 4 rows exactly
    PeriodicFit fit(t, y, period, k, fixed_drift);
    double rss = 0;
    for (int i = 0; i < rows; ++i) {
      const double e = y[i] - fit.Value(t[i]);
      rss += e * e;
    }
    const double score =
        p < rows ? rows * rss / ((rows - p) * static_cast<double>(rows - p))
                 : std::numeric_limits<double>::infinity();
    if (k == 1 || score < best_score) {
      best_score = score;
      best = std::move(fit);
    }
  }
  return best;
}

double PeriodicFit::Evaluate(double t, int derivative) const {
  const double s = t / period_;
  double value = derivative == 0   ? mean_ + drift_ * s
                 : derivative == 1 ? drift_ / period_
                                   : 0.0;
  for (size_t k = 1; k <= a_.size(); ++k) {
    const double w = 2 * kPi * k / period_;
    const double c = std::cos(w * t), sn = std::sin(w * t);
    const double ak = a_[k - 1], bk = b_[k - 1];
    if (derivative == 0) value += ak * c + bk * sn;
    if (derivative == 1) value += w * (-ak * sn + bk * c);
    if (derivative == 2) value += -w * w * (ak * c + bk * sn);
  }
  return value;
}

namespace {

// The least-squares slope of the position against t over rows [a, b).
Eigen::Vector3d SlopeOver(const FlightRecord& r, int a, int b) {
  double st = 0, stt = 0;
  Eigen::Vector3d sx = Eigen::Vector3d::Zero(), stx = Eigen::Vector3d::Zero();
  for (int i = a; i < b; ++i) {
    const Eigen::Vector3d x(r.value[kX][i], r.value[kY][i], r.value[kZ][i]);
    st += r.t[i], stt += r.t[i] * r.t[i], sx += x, stx += r.t[i] * x;
  }
  const double m = b - a;
  return (m * stx - st * sx) / (m * stt - st * st);
}

}  // namespace

std::string RecordClosureWarning(const FlightRecord& record) {
  const int rows = record.rows();
  if (rows < 6) return "";
  int k = 3;
  while (k < rows / 2 && record.t[k] - record.t[0] < 0.25) ++k;
  const Eigen::Vector3d v0 = SlopeOver(record, 0, k);
  const Eigen::Vector3d v1 = SlopeOver(record, rows - k, rows);
  const double speed = 0.5 * (v0.norm() + v1.norm());
  if ((v1 - v0).norm() <= std::max(1.0, 0.02 * speed)) return "";
  auto format = [](const Eigen::Vector3d& v) {
    return "(" + FormatNumber(v[0]) + ", " + FormatNumber(v[1]) + ", " +
           FormatNumber(v[2]) + ") m/s";
  };
  return record.source + ": the record does not close: its velocity is " +
         format(v0) + " at the start and " + format(v1) +
         " at the end; a record is posed as periodic, so the soft form's "
         "closure bends the fit near both ends (see the outputs' deviations); "
         "records between two trims are not posed yet";
}

std::unique_ptr<Maneuver> MakeRecordedManeuver(const AircraftModel& aircraft,
                                               const FlightRecord& record,
                                               std::string* error) {
  if (!(record.period() > 0.0)) {
    *error = record.source + ": the record spans no time";
    return nullptr;
  }
  auto shared = std::make_shared<const FlightRecord>(record);
  std::string name = record.source;
  const size_t slash = name.find_last_of('/');
  if (slash != std::string::npos) name = name.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  auto maneuver = std::make_unique<Maneuver>(
      name, record.period(),
      std::make_unique<RecordMotion>(shared, aircraft.body().gravity));
  const auto at = [shared](int c) {
    return [shared, c](double t) {
      return Interpolate(shared->t, shared->value[c], t);
    };
  };
  ConstraintLaws path;
  path.vector = [x = at(kX), y = at(kY), z = at(kZ)](double t) {
    return Eigen::Vector3d(x(t), y(t), z(t));
  };
  maneuver->AddConstraint(FindConstraintKind("path")->make(path));
  if (record.has[kRoll]) {
    ConstraintLaws roll;
    roll.scalar = at(kRoll);
    maneuver->AddConstraint(FindConstraintKind("roll_angle")->make(roll));
  }
  if (record.has[kPitch]) {
    ConstraintLaws pitch;
    pitch.scalar = at(kPitch);
    maneuver->AddConstraint(FindConstraintKind("pitch_angle")->make(pitch));
  }
  if (record.has[kHeading]) {
    ConstraintLaws heading;
    heading.scalar = at(kHeading);
    maneuver->AddConstraint(FindConstraintKind("heading")->make(heading));
  }
  if (record.has[kAirspeed]) {
    ConstraintLaws speed;
    speed.scalar = at(kAirspeed);
    maneuver->AddConstraint(FindConstraintKind("airspeed")->make(speed));
  }
  Specification spec;
  spec.form = SpecificationForm::kSoft;
  spec.references.assign(maneuver->constraints().size(), 0.0);
  maneuver->set_specification(spec);
  return maneuver;
}

}  // namespace ifd
