#include "ifd/maneuvers/files/maneuver_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "Eigen/Geometry"
#include "ceres/problem.h"
#include "glog/logging.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/name_table.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"
#include "ifd/core/trajectory.h"
#include "ifd/io/csv.h"
#include "ifd/io/data_paths.h"
#include "ifd/io/yaml_reader.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"
#include "ifd/maneuvers/constraints/specification.h"
#include "ifd/maneuvers/files/motion_terms.h"
#include "ifd/maneuvers/reference_motion.h"

namespace ifd {
namespace {

const std::vector<std::string> kTopKeys = {
    "name", "description", "aircraft", "period_s", "period_guess_s", "elements",
    "speed_m_s", "offset_m", "motion", "constraints",
    // Issue 11 (docs/maneuvers.md, "Limits and the soft form").
    "limits", "form", "regularization", "regularization_rate"};
const std::vector<std::string> kMotionKeys = {
    "position", "roll_deg", "heading_deg", "angular_velocity"};
// Periodicity is checked to this relative tolerance (the expressions'
// derivatives are differences, good to about 1e-8).
constexpr double kPeriodicTolerance = 1e-6;

// A vector of a message, "(x, y, z)".
std::string FormatVector(const Eigen::Vector3d& v) {
  return "(" +
         Join({FormatNumber(v[0], 10), FormatNumber(v[1], 10),
               FormatNumber(v[2], 10)}) +
         ")";
}

// The laws of the motion section, shared by the reference motion and the
// constraints' time laws. Angles in degrees as in the file.
struct Laws {
  VectorLaw position;  // [m]
  std::optional<ScalarLaw> roll_deg, heading_deg;
  std::optional<VectorLaw> omega;  // explicit [rad/s]; none: derived
};

// The trim reference of a file maneuver (docs/maneuvers.md): v = x_dot;
// omega given, or derived as the turn rate of the velocity plus the roll
// rate about it, omega = v x a / |v|^2 + phi_dot v / |v|.
class FileMotion final : public ReferenceMotion {
 public:
  FileMotion(std::shared_ptr<const Laws> laws, bool path_prescribed,
             double gravity)
      : laws_(std::move(laws)),
        path_prescribed_(path_prescribed),
        gravity_(gravity) {}

  Eigen::Vector3d Velocity(double t) const override {
    return laws_->position.At(t).rate;
  }
  Eigen::Vector3d AngularVelocity(double t) const override {
    if (laws_->omega) return laws_->omega->At(t).value;
    const VectorSample x = laws_->position.At(t);
    return PathAngularVelocity(
        x.rate, x.acceleration,
        laws_->roll_deg ? laws_->roll_deg->At(t).rate * kDegree : 0.0);
  }
  std::optional<Eigen::Vector3d> Position(double t) const override {
    if (!path_prescribed_) return std::nullopt;
    return laws_->position.At(t).value;
  }
  // The roll law, or the bank that tilts the lift onto the required
  // specific force (CoordinatedRollGuess).
  double RollGuess(double t) const override {
    if (laws_->roll_deg) return laws_->roll_deg->At(t).value * kDegree;
    const VectorSample x = laws_->position.At(t);
    return CoordinatedRollGuess(x.rate, x.acceleration, gravity_);
  }
  std::optional<double> HeadingGuess(double t) const override {
    if (!laws_->heading_deg) return std::nullopt;
    return laws_->heading_deg->At(t).value * kDegree;
  }

 private:
  std::shared_ptr<const Laws> laws_;
  bool path_prescribed_;
  double gravity_;
};

// Walks a maneuver document for one period and speed.
class Builder {
 public:
  // `amplitude` scales the position law's terms other than line, helix and
  // circle (the path's departures from steady flight), which also go to
  // departures().
  Builder(YamlReader* reader, double period, double speed,
          std::string directory, double amplitude = 1.0)
      : r_(*reader),
        T_(period),
        V_(speed),
        directory_(std::move(directory)),
        amplitude_(amplitude) {}

  // The position law's departures from steady flight, unscaled.
  const VectorLaw& departures() const { return departures_; }

  // A sequence of `size` plain numbers (size < 0: at least one).
  bool ReadNumbers(const YAML::Node& node, const YAML::Mark& mark,
                   const std::string& path, int size,
                   std::vector<double>* values) {
    const std::string what =
        size < 0 ? "a sequence of numbers"
                 : "a sequence of " + std::to_string(size) + " numbers";
    if (!node.IsSequence() ||
        (size >= 0 && static_cast<int>(node.size()) != size) ||
        node.size() == 0) {
      r_.Fail(mark, path, "must be " + what);
      return false;
    }
    values->clear();
    for (const YAML::Node& item : node) {
      double value = 0;
      const std::string problem = item.IsScalar() && item.Tag() != "!"
                                      ? ParseYamlDouble(item.Scalar(), &value)
                                      : "not a plain number";
      if (!problem.empty()) {
        r_.Fail(item.Mark(), path, problem + " (" + what + ")");
        return false;
      }
      values->push_back(value);
    }
    return true;
  }

  bool ReadVector3(const YamlEntries& entries, const YAML::Mark& mark,
                   const std::string& path, const std::string& key,
                   Eigen::Vector3d* v) {
    YAML::Node node;
    if (!r_.Find(entries, mark, path, key, &node)) return false;
    std::vector<double> values;
    if (!ReadNumbers(node, node.Mark(), JoinKeyPath(path, key), 3, &values)) {
      return false;
    }
    *v << values[0], values[1], values[2];
    return true;
  }

  double Number(const YamlEntries& entries, const YAML::Mark& mark,
                const std::string& path, const std::string& key,
                double fallback, bool* ok) {
    if (entries.count(key) == 0 && !std::isnan(fallback)) return fallback;
    double value = 0;
    YAML::Mark value_mark;
    if (!r_.ReadNumber(entries, mark, path, key, &value, &value_mark)) {
      *ok = false;
    }
    return value;
  }

  // One term of a law: a mapping with one key, the term's type.
  // `vector`: a term of a vector law (scalar terms then name an axis);
  // `geometric`: the position law (line, helix and circle allowed).
  void ReadTerm(const YAML::Node& item, const std::string& path, bool vector,
                bool geometric, ScalarLaw* scalar_law, VectorLaw* vector_law) {
    std::vector<std::string> types = {"polynomial",  "ramp",    "sinusoid",
                                      "cosine_bump", "quintic", "expression",
                                      "table"};
    if (geometric) {
      for (const char* g : {"line", "helix", "circle"}) types.push_back(g);
    }
    YamlEntries term;
    if (!r_.ReadMap(item, item.Mark(), path, types, &term)) return;
    if (term.size() != 1) {
      r_.Fail(item.Mark(), path,
              "a term is a mapping with exactly one key, its type (one of: " +
                  Join(types) + ")");
      return;
    }
    const std::string type = term.begin()->first;
    const YAML::Node params = term.begin()->second.value;
    const YAML::Mark mark = term.begin()->second.key_mark;
    const std::string p = JoinKeyPath(path, type);
    if (type == "line" || type == "helix" || type == "circle") {
      ReadGeometricTerm(type, params, mark, p, vector_law);
      return;
    }
    std::vector<std::string> keys;
    if (type == "polynomial") keys = {"coefficients"};
    if (type == "ramp") keys = {"change"};
    if (type == "sinusoid") keys = {"amplitude", "cycles", "phase_deg"};
    if (type == "cosine_bump" || type == "quintic") {
      keys = {"amplitude", "start_s", "end_s"};
    }
    if (type == "expression") keys = {"value"};
    if (type == "table") keys = {"file"};
    if (vector) keys.push_back("axis");
    YamlEntries e;
    if (!r_.ReadMap(params, mark, p, keys, &e)) return;
    bool ok = true;
    int axis = 0;
    if (vector) {
      std::string name;
      if (r_.ReadString(e, mark, p, "axis", &name)) {
        axis = name == "x" ? 0 : name == "y" ? 1 : name == "z" ? 2 : -1;
        if (axis < 0) {
          r_.Fail(e.at("axis").key_mark, JoinKeyPath(p, "axis"),
                  "must be x, y or z, got '" + name + "'");
          ok = false;
        }
      } else {
        ok = false;
      }
    }
    std::shared_ptr<const ScalarTerm> s;
    const double kRequired = std::nan("");
    if (type == "polynomial") {
      YAML::Node c;
      std::vector<double> values;
      if (r_.Find(e, mark, p, "coefficients", &c) &&
          ReadNumbers(c, c.Mark(), JoinKeyPath(p, "coefficients"), -1,
                      &values)) {
        s = MakePolynomial(values);
      }
    } else if (type == "ramp") {
      const double change = Number(e, mark, p, "change", kRequired, &ok);
      if (ok) s = MakeRamp(change, T_);
    } else if (type == "sinusoid") {
      const double a = Number(e, mark, p, "amplitude", kRequired, &ok);
      const double cycles = Number(e, mark, p, "cycles", kRequired, &ok);
      const double phase = Number(e, mark, p, "phase_deg", 0.0, &ok);
      if (ok) s = MakeSinusoid(a, cycles, phase * kDegree, T_);
    } else if (type == "cosine_bump" || type == "quintic") {
      const double a = Number(e, mark, p, "amplitude", kRequired, &ok);
      const double t0 = Number(e, mark, p, "start_s", kRequired, &ok);
      const double t1 = Number(e, mark, p, "end_s", kRequired, &ok);
      if (ok && !(0.0 <= t0 && t0 < t1 && t1 <= T_)) {
        r_.Fail(mark, p,
                "needs 0 <= start_s < end_s <= T = " + FormatNumber(T_, 10) +
                    " s, got start_s = " + FormatNumber(t0, 10) +
                    ", end_s = " + FormatNumber(t1, 10));
        ok = false;
      }
      if (ok) {
        s = type == "quintic" ? MakeQuintic(a, t0, t1)
                              : MakeCosineBump(a, t0, t1);
      }
    } else if (type == "expression") {
      std::string text, problem;
      if (r_.ReadString(e, mark, p, "value", &text)) {
        s = MakeExpression(text, T_, V_, &problem);
        if (s == nullptr) {
          r_.Fail(e.at("value").value.Mark(), JoinKeyPath(p, "value"), problem);
        }
      }
    } else if (type == "table") {
      std::string file;
      if (r_.ReadString(e, mark, p, "file", &file)) {
        s = ReadTable(file, e.at("file").key_mark, JoinKeyPath(p, "file"));
      }
    }
    if (!ok || s == nullptr) return;
    if (geometric) {
      departures_.Add(MakeOnAxis(axis, s));
      if (amplitude_ != 1.0) s = MakeScaled(s, amplitude_);
    }
    if (vector) {
      vector_law->Add(MakeOnAxis(axis, s));
    } else {
      scalar_law->Add(s);
    }
  }

  void ReadGeometricTerm(const std::string& type, const YAML::Node& params,
                         const YAML::Mark& mark, const std::string& p,
                         VectorLaw* law) {
    YamlEntries e;
    bool ok = true;
    const double kRequired = std::nan("");
    if (type == "line") {
      if (!r_.ReadMap(params, mark, p, {"velocity_m_s", "direction", "start_m"},
                      &e)) {
        return;
      }
      Eigen::Vector3d start = Eigen::Vector3d::Zero(), velocity;
      if (e.count("start_m") && !ReadVector3(e, mark, p, "start_m", &start)) {
        ok = false;
      }
      if ((e.count("velocity_m_s") > 0) == (e.count("direction") > 0)) {
        r_.Fail(mark, p, "needs exactly one of velocity_m_s, direction");
        return;
      }
      if (e.count("direction")) {
        Eigen::Vector3d d;
        if (!ReadVector3(e, mark, p, "direction", &d)) return;
        if (!(d.norm() > 0)) {
          r_.Fail(e.at("direction").key_mark, JoinKeyPath(p, "direction"),
                  "must not be zero");
          return;
        }
        velocity = V_ * d / d.norm();
      } else if (!ReadVector3(e, mark, p, "velocity_m_s", &velocity)) {
        return;
      }
      if (ok) law->Add(MakeLine(start, velocity));
    } else if (type == "helix") {
      if (!r_.ReadMap(params, mark, p,
                      {"radius_m", "pitch_m", "turns", "phase_deg"}, &e)) {
        return;
      }
      const double radius = Number(e, mark, p, "radius_m", kRequired, &ok);
      const double pitch = Number(e, mark, p, "pitch_m", kRequired, &ok);
      const double turns = Number(e, mark, p, "turns", 1.0, &ok);
      const double phase = Number(e, mark, p, "phase_deg", 0.0, &ok);
      if (ok) law->Add(MakeHelix(radius, pitch, turns, phase * kDegree, T_));
    } else {  // circle
      if (!r_.ReadMap(params, mark, p, {"radius_m", "turns", "direction"},
                      &e)) {
        return;
      }
      const double turns = Number(e, mark, p, "turns", 1.0, &ok);
      std::string direction;
      if (!r_.ReadString(e, mark, p, "direction", &direction)) return;
      if (direction != "right" && direction != "left") {
        r_.Fail(e.at("direction").key_mark, JoinKeyPath(p, "direction"),
                "must be right or left, got '" + direction + "'");
        return;
      }
      if (ok && !(turns != 0.0)) {
        r_.Fail(mark, JoinKeyPath(p, "turns"), "must not be zero");
        return;
      }
      // By default the radius that the reference speed flies in T.
      const double radius = Number(
          e, mark, p, "radius_m", V_ * T_ / (2.0 * kPi * std::abs(turns)), &ok);
      if (ok) {
        law->Add(MakeCircle(radius, turns, direction == "right" ? 1 : -1, T_));
      }
    }
  }

  std::shared_ptr<const ScalarTerm> ReadTable(const std::string& file,
                                              const YAML::Mark& mark,
                                              const std::string& path) {
    const std::string full =
        std::filesystem::path(file).is_absolute() || directory_.empty()
            ? file
            : (std::filesystem::path(directory_) / file).string();
    CsvTable table;
    std::string problem;
    if (!ReadCsv(full, &table, &problem)) {
      r_.Fail(mark, path, problem);
      return nullptr;
    }
    const int ct = table.Column("t"), cv = table.Column("value");
    if (ct < 0 || cv < 0) {
      r_.Fail(mark, path, full + ": needs the columns t, value");
      return nullptr;
    }
    std::vector<double> t, y;
    for (const std::vector<double>& row : table.rows) {
      t.push_back(row[ct]);
      y.push_back(row[cv]);
    }
    std::shared_ptr<const ScalarTerm> term = MakeTable(t, y, &problem);
    if (term == nullptr) {
      // MakeTable numbers the data rows from 1; the header is line 1.
      for (size_t k = 1; k < t.size(); ++k) {
        if (!(t[k] > t[k - 1])) {
          problem = full + ":" + std::to_string(k + 2) +
                    ": t: the times must increase, got " +
                    FormatNumber(t[k], 10) + " after " +
                    FormatNumber(t[k - 1], 10);
          break;
        }
      }
      r_.Fail(mark, path, problem);
    }
    return term;
  }

  // A law: a sequence of terms.
  bool ReadLaw(const YAML::Node& node, const YAML::Mark& mark,
               const std::string& path, bool vector, bool geometric,
               ScalarLaw* scalar_law, VectorLaw* vector_law) {
    if (!node.IsSequence() || node.size() == 0) {
      r_.Fail(mark, path, "must be a sequence of terms (docs/maneuvers.md)");
      return false;
    }
    const int errors = static_cast<int>(r_.errors().size());
    for (size_t k = 0; k < node.size(); ++k) {
      ReadTerm(node[k], path + "[" + std::to_string(k) + "]", vector, geometric,
               scalar_law, vector_law);
    }
    return static_cast<int>(r_.errors().size()) == errors;
  }

 private:
  YamlReader& r_;
  double T_, V_;
  std::string directory_;
  double amplitude_;
  VectorLaw departures_;
};

// The keys of issue 11 (docs/maneuvers.md): limits (all, none, or a list of
// control names), form (nominal | soft) and regularization (<control limit
// key>: reference in display units). *regularized counts the regularized
// controls.
void ReadSpecification(const AircraftModel& aircraft, const YamlEntries& top,
                       const YAML::Mark& top_mark, YamlReader* reader,
                       Specification* spec, int* regularized) {
  YamlReader& r = *reader;
  std::vector<std::string> names, keys;
  for (const ControlInfo& c : aircraft.controls()) {
    names.push_back(c.name);
    keys.push_back(c.LimitKey());
  }
  if (top.count("limits")) {
    const YamlEntry& entry = top.at("limits");
    const YAML::Node& node = entry.value;
    if (node.IsScalar() &&
        (node.Scalar() == "all" || node.Scalar() == "none")) {
      spec->limits.fill(node.Scalar() == "all");
    } else if (node.IsSequence() && node.size() > 0) {
      for (const YAML::Node& item : node) {
        const std::string name = item.IsScalar() ? item.Scalar() : "?";
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) {
          r.Fail(item.Mark(), "limits",
                 "unknown control '" + name + "' of " + aircraft.name() +
                     " (known: " + Join(names) + ")");
        } else {
          spec->limits[it - names.begin()] = true;
        }
      }
    } else {
      r.Fail(entry.key_mark, "limits",
             "must be all, none or a list of controls (" + Join(names) + ")");
    }
    for (int k = 0; k < kNumControls; ++k) {
      if (spec->limits[k] && !aircraft.controls()[k].limited()) {
        r.Fail(entry.key_mark, "limits",
               "the aircraft file of " + aircraft.name() +
                   " gives no control_limits for " + names[k]);
        break;
      }
    }
  }
  if (top.count("form")) {
    std::string form;
    if (r.ReadString(top, top_mark, "", "form", &form)) {
      if (form == "soft") {
        spec->form = SpecificationForm::kSoft;
      } else if (form != "nominal") {
        r.Fail(top.at("form").key_mark, "form",
               "must be nominal or soft, got '" + form + "'");
      }
    }
  }
  *regularized = 0;
  if (top.count("regularization")) {
    YamlEntries e;
    YAML::Mark mark;
    if (r.ReadSection(top, top_mark, "", "regularization", keys, &e, &mark)) {
      for (int k = 0; k < kNumControls; ++k) {
        if (!e.count(keys[k])) continue;
        double ref = 0;
        r.ReadBounded(e, mark, "regularization", keys[k], 0.0, true, &ref, 1e6);
        spec->regularization[k] = ref * aircraft.controls()[k].display_scale;
      }
    }
    if (spec->form != SpecificationForm::kSoft && !spec->any_limits()) {
      r.Fail(top.at("regularization").key_mark, "regularization",
             "is a term of the soft form only (form: soft, or limits)");
    }
  }
  // regularization_rate: <control limit key>_s: reference rate in display
  // units per second.
  if (top.count("regularization_rate")) {
    std::vector<std::string> rate_keys;
    for (const std::string& key : keys) rate_keys.push_back(key + "_s");
    YamlEntries e;
    YAML::Mark mark;
    if (r.ReadSection(top, top_mark, "", "regularization_rate", rate_keys, &e,
                      &mark)) {
      for (int k = 0; k < kNumControls; ++k) {
        if (!e.count(rate_keys[k])) continue;
        double ref = 0;
        r.ReadBounded(e, mark, "regularization_rate", rate_keys[k], 0.0, true,
                      &ref, 1e6);
        spec->rate_regularization[k] =
            ref * aircraft.controls()[k].display_scale;
      }
    }
    if (spec->form != SpecificationForm::kSoft && !spec->any_limits()) {
      r.Fail(top.at("regularization_rate").key_mark, "regularization_rate",
             "is a term of the soft form only (form: soft, or limits)");
    }
  }
  for (int k = 0; k < kNumControls; ++k) {
    *regularized +=
        spec->regularization[k] > 0.0 || spec->rate_regularization[k] > 0.0;
  }
}

// The keys of a constraint and the parameters of each type.
// "reference" (the soft form's weight, docs/maneuvers.md) is a key of every
// type.
const std::vector<std::string> kConstraintKeys = {
    "type", "control",     "value",    "speed_m_s", "gamma_deg",
    "node", "heading_deg", "beta_deg", "reference"};
const std::vector<std::string>& ConstraintParameters(const std::string& type) {
  static const std::map<std::string, std::vector<std::string>> table = {
      {"fixed_control", {"control", "value"}}, {"airspeed", {"speed_m_s"}},
      {"flight_path_angle", {"gamma_deg"}},    {"sideslip", {"beta_deg"}},
      {"phase", {"node", "heading_deg"}},
  };
  static const std::vector<std::string> none;
  const auto it = table.find(type);
  return it == table.end() ? none : it->second;
}

// A constraint's own law, checked once the motion is known.
struct LawCheck {
  YAML::Mark mark;
  std::string path, type;
  std::function<double(double)> law;  // [m/s] or [rad]
};

// A scalar law given as a plain number (a constant) or a list of terms.
bool ReadNumberOrLaw(Builder* b, YamlReader* r, const YamlEntry& entry,
                     const std::string& path, ScalarLaw* law) {
  if (entry.value.IsScalar()) {
    double value = 0;
    const std::string problem =
        entry.value.Tag() != "!" ? ParseYamlDouble(entry.value.Scalar(), &value)
                                 : "not a plain number";
    if (!problem.empty()) {
      r->Fail(entry.key_mark, path,
              problem + " (a number, or a list of terms)");
      return false;
    }
    law->Add(MakePolynomial({value}));
    return true;
  }
  return b->ReadLaw(entry.value, entry.key_mark, path, false, false, law,
                    nullptr);
}

// The equations a constraint adds on a grid of n elements, through the
// real ConstraintBuilder.
int Equations(const Constraint& constraint, const Scales& scales, int n) {
  Trajectory traj;
  traj.t = UniformGrid(1.0, n);
  traj.nodes.resize(n + 1);
  traj.elements.assign(n, ElementVector::Zero());
  ceres::Problem problem;
  ConstraintBuilder builder(&traj, scales, &problem);
  constraint.AddTo(&builder);
  return builder.equations();
}

// A constraint's count a n + b: a per element and node, b in all (the
// phase condition), from the counts on grids of 3 and 5 elements.
struct EquationCount {
  int per_element = 0;
  int in_all = 0;
};
EquationCount CountEquations(const Constraint& constraint,
                             const Scales& scales) {
  const int e3 = Equations(constraint, scales, 3);
  const int e5 = Equations(constraint, scales, 5);
  EquationCount count;
  count.per_element = (e5 - e3) / 2;
  count.in_all = e3 - 3 * count.per_element;
  return count;
}

}  // namespace

std::unique_ptr<ManeuverFile> ManeuverFile::Load(const std::string& path,
                                                 std::string* error) {
  std::string text;
  if (!ReadTextFile(path, "maneuver file", &text, error)) return nullptr;
  return Parse(text, path, std::filesystem::path(path).parent_path().string(),
               error);
}

std::unique_ptr<ManeuverFile> ManeuverFile::Parse(const std::string& text,
                                                  const std::string& source,
                                                  const std::string& directory,
                                                  std::string* error) {
  std::unique_ptr<ManeuverFile> file(new ManeuverFile());
  file->source_ = source;
  file->directory_ = directory;
  if (!ParseYamlText(text, source, &file->document_, error)) return nullptr;
  YamlReader r(source);
  YamlEntries top;
  const YAML::Mark mark = file->document_.Mark();
  if (r.ReadMap(file->document_, mark, "", kTopKeys, &top)) {
    r.ReadString(top, mark, "", "name", &file->name_);
    if (top.count("description")) {
      r.ReadString(top, mark, "", "description", &file->description_);
    }
    if (top.count("aircraft") &&
        r.ReadString(top, mark, "", "aircraft", &file->aircraft_)) {
      // A plain name of a shipped aircraft file, nothing outside the folder.
      const std::string& a = file->aircraft_;
      const std::filesystem::path path = DataPath("aircraft/" + a + ".yaml");
      std::error_code ec;
      if (a.empty() || a.find_first_of("/\\.") != std::string::npos) {
        r.Fail(top.at("aircraft").key_mark, "aircraft",
               "must be the name of a shipped aircraft file (e.g. bo105 for "
               "data/aircraft/bo105.yaml), got '" +
                   a + "'");
      } else if (!std::filesystem::is_regular_file(path, ec)) {
        r.Fail(top.at("aircraft").key_mark, "aircraft",
               "no shipped aircraft '" + a + "' (" + path.string() +
                   " does not exist)");
      } else {
        file->aircraft_path_ = path.string();
      }
    }
    // The period: seconds, or "unknown" with a first guess.
    YAML::Node period;
    YAML::Mark period_mark;
    if (r.Find(top, mark, "", "period_s", &period, &period_mark) &&
        period.IsScalar() && period.Scalar() == "unknown") {
      file->period_unknown_ = true;
      if (!top.count("period_guess_s")) {
        r.Fail(period_mark, "period_s",
               "an unknown period needs a first guess, period_guess_s");
      } else {
        r.ReadBounded(top, mark, "", "period_guess_s", limits::kMinPeriod,
                      false, &file->period_, limits::kMaxPeriod);
      }
    } else {
      r.ReadBounded(top, mark, "", "period_s", limits::kMinPeriod, false,
                    &file->period_, limits::kMaxPeriod);
      if (top.count("period_guess_s")) {
        r.Fail(top.at("period_guess_s").key_mark, "period_guess_s",
               "a first guess is for an unknown period (period_s: unknown); "
               "the period here is given");
      }
    }
    double elements = 0;
    YAML::Mark elements_mark;
    if (r.ReadNumber(top, mark, "", "elements", &elements, &elements_mark)) {
      if (!(elements >= 3 && elements <= limits::kMaxElements &&
            elements == std::floor(elements) &&
            static_cast<int>(elements) % 2 == 1)) {
        r.Fail(elements_mark, "elements",
               "must be an odd whole number in [3, " +
                   std::to_string(limits::kMaxElements) + "], got " +
                   FormatNumber(elements, 10) +
                   " (an even n makes the periodic problem singular, "
                   "docs/method.md section 4.1)");
      } else {
        file->elements_ = static_cast<int>(elements);
      }
    }
  }
  if (!r.ok()) {
    *error = r.ErrorText();
    return nullptr;
  }
  return file;
}

std::unique_ptr<Maneuver> ManeuverFile::Make(const AircraftModel& aircraft,
                                             double period, std::string* error,
                                             double amplitude) const {
  CHECK(amplitude >= 0.0 && amplitude <= 1.0) << amplitude;
  const double T = period > 0 ? period : period_;
  YamlReader r(source_);
  YamlEntries top;
  const YAML::Mark top_mark = document_.Mark();
  CHECK(r.ReadMap(document_, top_mark, "", kTopKeys, &top));  // as in Parse
  // The reference speed: a number, or "aircraft" (its file's airspeed).
  double V = aircraft.reference_speed();
  {
    YAML::Node node;
    if (r.Find(top, top_mark, "", "speed_m_s", &node) &&
        !(node.IsScalar() && node.Scalar() == "aircraft")) {
      r.ReadBounded(top, top_mark, "", "speed_m_s", limits::kMinSpeed, false,
                    &V, limits::kMaxSpeed);
    }
  }
  Builder b(&r, T, V, directory_, amplitude);
  auto laws = std::make_shared<Laws>();
  // Motion.
  YamlEntries motion;
  YAML::Mark motion_mark;
  std::map<std::string, YAML::Mark> law_marks;
  bool motion_ok = false;
  if (r.ReadSection(top, top_mark, "", "motion", kMotionKeys, &motion,
                    &motion_mark)) {
    motion_ok = true;
    YAML::Node node;
    if (r.Find(motion, motion_mark, "motion", "position", &node,
               &law_marks["position"])) {
      motion_ok &= b.ReadLaw(node, law_marks["position"], "motion.position",
                             true, true, nullptr, &laws->position);
    } else {
      motion_ok = false;
    }
    for (const char* key : {"roll_deg", "heading_deg"}) {
      if (!motion.count(key)) continue;
      ScalarLaw law;
      law_marks[key] = motion.at(key).key_mark;
      motion_ok &=
          b.ReadLaw(motion.at(key).value, law_marks[key],
                    std::string("motion.") + key, false, false, &law, nullptr);
      (std::string(key) == "roll_deg" ? laws->roll_deg : laws->heading_deg) =
          law;
    }
    if (motion.count("angular_velocity")) {
      const YamlEntry& entry = motion.at("angular_velocity");
      law_marks["angular_velocity"] = entry.key_mark;
      if (!(entry.value.IsScalar() && entry.value.Scalar() == "derived")) {
        VectorLaw omega;
        motion_ok &=
            b.ReadLaw(entry.value, entry.key_mark, "motion.angular_velocity",
                      true, false, nullptr, &omega);
        laws->omega = omega;
      }
    }
  }
  // Offset over the period.
  std::optional<Eigen::Vector3d> offset;
  if (top.count("offset_m")) {
    Eigen::Vector3d d;
    if (b.ReadVector3(top, top_mark, "", "offset_m", &d)) offset = d;
  }
  // Limits and the form (issue 11).
  Specification spec;
  int regularized = 0;
  ReadSpecification(aircraft, top, top_mark, &r, &spec, &regularized);
  // Constraints, each a type of the library with its parameters.
  std::vector<std::unique_ptr<Constraint>> constraints;
  std::vector<std::string> names;
  std::vector<LawCheck> law_checks;
  bool path_prescribed = false;
  YAML::Node list;
  YAML::Mark list_mark;
  if (r.Find(top, top_mark, "", "constraints", &list, &list_mark)) {
    if (!list.IsSequence() || list.size() == 0) {
      r.Fail(list_mark, "constraints",
             "must be a sequence of constraints, each {type: ...}");
    } else {
      for (size_t k = 0; k < list.size(); ++k) {
        const std::string p = "constraints[" + std::to_string(k) + "]";
        const YAML::Node item = list[k];
        YamlEntries e;
        std::string type;
        if (!r.ReadMap(item, item.Mark(), p, kConstraintKeys, &e) ||
            !r.ReadString(e, item.Mark(), p, "type", &type)) {
          continue;
        }
        const ConstraintKind* kind = FindConstraintKind(type);
        const YAML::Mark type_mark = e.at("type").key_mark;
        if (kind == nullptr) {
          r.Fail(type_mark, p + ".type",
                 "unknown constraint type '" + type +
                     "' (known: " + NamesOf(ConstraintKinds()) + ")");
          continue;
        }
        const bool control = type == "fixed_control";
        const std::vector<std::string>& params = ConstraintParameters(type);
        bool params_ok = true;
        for (const auto& [key, entry] : e) {
          if (key == "type" || key == "reference" ||
              std::find(params.begin(), params.end(), key) != params.end()) {
            continue;
          }
          r.Fail(
              entry.key_mark, p + "." + key,
              "is not a parameter of " + type +
                  (params.empty() ? " (it has none)"
                                  : " (its parameters: " + Join(params) + ")"));
          params_ok = false;
        }
        if (!params_ok) continue;
        ConstraintLaws c;
        auto needs = [&](const std::optional<ScalarLaw>& law, const char* key) {
          if (law) return true;
          r.Fail(type_mark, p + ".type", type + " needs the law motion." + key);
          return false;
        };
        if (type == "roll_angle" && needs(laws->roll_deg, "roll_deg")) {
          c.scalar = [laws](double t) {
            return laws->roll_deg->At(t).value * kDegree;
          };
        } else if (type == "wing_axis" && needs(laws->roll_deg, "roll_deg")) {
          // e_0 = R(chi i_1) i_3 with chi the roll law.
          c.vector = [laws](double t) {
            const double chi = laws->roll_deg->At(t).value * kDegree;
            return Eigen::Vector3d(0.0, -std::sin(chi), std::cos(chi));
          };
        } else if (type == "heading" &&
                   needs(laws->heading_deg, "heading_deg")) {
          c.scalar = [laws](double t) {
            return laws->heading_deg->At(t).value * kDegree;
          };
        } else if (type == "element_velocity" || type == "symmetric_flight") {
          c.vector = [laws](double t) { return laws->position.At(t).rate; };
        } else if (type == "path") {
          path_prescribed = true;
          c.vector = [laws](double t) { return laws->position.At(t).value; };
        } else if (type == "altitude") {
          c.scalar = [laws](double t) {
            return -laws->position.At(t).value[2];
          };
        } else if (type == "sideslip") {
          // beta: the law given (a number or terms) [deg], else zero; the
          // trims' velocity is the path's rate.
          std::optional<ScalarLaw> given;
          if (e.count("beta_deg")) {
            ScalarLaw law;
            if (!ReadNumberOrLaw(&b, &r, e.at("beta_deg"), p + ".beta_deg",
                                 &law)) {
              continue;
            }
            given = law;
          }
          c.scalar = [given](double t) {
            return given ? given->At(t).value * kDegree : 0.0;
          };
          c.vector = [laws](double t) { return laws->position.At(t).rate; };
          if (given) {
            law_checks.push_back(
                {e.at("beta_deg").key_mark, p + ".beta_deg", type, c.scalar});
          }
        } else if (type == "airspeed" || type == "flight_path_angle") {
          // The law given (a number or terms), else the path's.
          const bool speed = type == "airspeed";
          const char* key = speed ? "speed_m_s" : "gamma_deg";
          std::optional<ScalarLaw> given;
          if (e.count(key)) {
            ScalarLaw law;
            if (!ReadNumberOrLaw(&b, &r, e.at(key), p + "." + key, &law)) {
              continue;
            }
            given = law;
          }
          const std::string where = p + "." + (given ? key : "type");
          const YAML::Mark mark =
              given ? e.at(key).key_mark : e.at("type").key_mark;
          if (speed) {
            c.scalar = [laws, given](double t) {
              return given ? given->At(t).value
                           : laws->position.At(t).rate.norm();
            };
          } else {
            c.scalar = [laws, given](double t) {
              if (given) return given->At(t).value * kDegree;
              const Eigen::Vector3d v = laws->position.At(t).rate;
              return std::atan2(-v[2], std::hypot(v[0], v[1]));
            };
          }
          law_checks.push_back({mark, where, type, c.scalar});
        } else if (type == "phase") {
          c.index = 0;
          c.scalar = [](double) { return 0.0; };
          if (e.count("node")) {
            double node = 0;
            YAML::Mark node_mark;
            if (!r.ReadNumber(e, item.Mark(), p, "node", &node, &node_mark)) {
              continue;
            }
            if (!(node >= 1 && node <= limits::kMaxElements &&
                  node == std::floor(node))) {
              r.Fail(e.at("node").key_mark, p + ".node",
                     "must be a whole number in [1, n], got " +
                         FormatNumber(node, 10) + " (node 1 is the first)");
              continue;
            }
            c.index = static_cast<int>(node) - 1;
            c.origin = source_ + ":" +
                       std::to_string(e.at("node").key_mark.line + 1) + ": " +
                       p + ".node";
          }
          if (e.count("heading_deg")) {
            double psi = 0;
            YAML::Mark psi_mark;
            if (!r.ReadNumber(e, item.Mark(), p, "heading_deg", &psi,
                              &psi_mark)) {
              continue;
            }
            c.scalar = [psi](double) { return psi * kDegree; };
          }
        } else if (control) {
          std::string name;
          double value = 0;
          YAML::Mark value_mark;
          if (!r.ReadString(e, item.Mark(), p, "control", &name) ||
              !r.ReadNumber(e, item.Mark(), p, "value", &value, &value_mark)) {
            continue;
          }
          std::vector<std::string> controls;
          for (int i = 0; i < kNumControls; ++i) {
            const ControlInfo& info = aircraft.controls()[i];
            controls.push_back(info.name);
            if (info.name == name) {
              c.index = i;
              c.scalar = [value, info](double) {
                return value * info.display_scale;
              };
            }
          }
          if (c.index < 0) {
            r.Fail(e.at("control").key_mark, p + ".control",
                   "unknown control '" + name + "' of " + aircraft.name() +
                       " (known: " + Join(controls) + ")");
          }
        }
        if (!c.scalar && !c.vector) continue;
        // The soft form's reference, in the output's display unit.
        double reference = 0;
        if (e.count("reference")) {
          const SoftOutputKind* soft = FindSoftOutputKind(type);
          YAML::Mark reference_mark;
          if (soft == nullptr) {
            r.Fail(e.at("reference").key_mark, p + ".reference",
                   type + " has no soft form");
          } else if (r.ReadNumber(e, item.Mark(), p, "reference", &reference,
                                  &reference_mark)) {
            if (!(reference > 0.0 && reference <= 1e9)) {
              r.Fail(reference_mark, p + ".reference",
                     "must be a positive number (in " +
                         std::string(*soft->display_unit ? soft->display_unit
                                                         : "the control's SI "
                                                           "unit") +
                         "), got " + FormatNumber(reference, 10));
            }
            reference *= soft->display_scale;
          }
        }
        spec.references.push_back(reference);
        constraints.push_back(kind->make(c));
        names.push_back(type);
      }
    }
  }
  // The laws of airspeed and flight_path_angle: finite, in range and
  // periodic in value (sampled at 257 times over the period).
  if (motion_ok) {
    for (const LawCheck& check : law_checks) {
      const bool speed = check.type == "airspeed";
      constexpr int kSamples = 256;
      for (int k = 0; k <= kSamples; ++k) {
        const double t = T * k / kSamples;
        const double value = check.law(t);
        const double shown = speed ? value : value / kDegree;
        const bool in_range =
            speed ? value >= limits::kMinSpeed && value <= limits::kMaxSpeed
                  : std::abs(value) <= 0.5 * kPi;
        if (!in_range) {
          r.Fail(check.mark, check.path,
                 check.type + " " + FormatNumber(shown, 10) +
                     (speed ? " m/s" : " deg") +
                     " at t = " + FormatNumber(t, 10) + " s is outside " +
                     (speed ? "[" + FormatNumber(limits::kMinSpeed, 10) + ", " +
                                  FormatNumber(limits::kMaxSpeed, 10) + "] m/s"
                            : std::string("[-90, 90] deg")));
          break;
        }
      }
      const double a = check.law(0.0), c = check.law(T);
      if (!(std::abs(c - a) <= kPeriodicTolerance * (1.0 + std::abs(a)))) {
        const double scale = speed ? 1.0 : 1.0 / kDegree;
        const char* unit = speed ? " m/s" : " deg";
        r.Fail(check.mark, check.path,
               "the " + check.type +
                   " law is not periodic: " + FormatNumber(a * scale, 10) +
                   unit + " at 0, " + FormatNumber(c * scale, 10) + unit +
                   " at T = " + FormatNumber(T, 10) + " s");
      }
    }
  }
  // The count: kNumControls equations per element and node, and as many
  // in all (phase conditions) as the problem has unknowns besides the grid's
  // (counted where the laws are sound: the count evaluates them).
  if (r.ok() && !constraints.empty()) {
    int total = 0, total_in_all = 0;
    std::vector<std::string> terms, terms_in_all;
    bool piloting = false;
    for (size_t k = 0; k < constraints.size(); ++k) {
      const EquationCount count =
          CountEquations(*constraints[k], aircraft.scales());
      if (count.per_element != 0 || count.in_all == 0) {
        total += count.per_element;
        terms.push_back(names[k] + " " + std::to_string(count.per_element));
      }
      if (count.in_all != 0) {
        total_in_all += count.in_all;
        terms_in_all.push_back(names[k] + " " + std::to_string(count.in_all));
      }
      std::unique_ptr<ceres::CostFunction> pilot(
          constraints[k]->CreatePilotingResidual(0.0, aircraft.scales()));
      piloting |= pilot != nullptr;
    }
    // The unknowns besides the grid's: none while the period is given; an
    // unknown period adds one, which a phase condition balances.
    const std::string counts = Join(terms, " + ");
    const std::string counts_in_all = Join(terms_in_all, " + ");
    const int extra_unknowns = period_unknown_ ? 1 : 0;
    const bool soft = spec.form == SpecificationForm::kSoft;
    if (soft && total + regularized < kNumControls) {
      r.Fail(list_mark, "constraints",
             "the constraints give " + counts + " = " + std::to_string(total) +
                 " equations per element and node and the regularization " +
                 std::to_string(regularized) +
                 "; the soft form needs at least " +
                 std::to_string(kNumControls) +
                 " (fewer outputs than controls: regularize the others)");
    } else if (!soft && total != kNumControls) {
      std::vector<std::string> controls;
      for (const ControlInfo& c : aircraft.controls()) {
        controls.push_back(c.name);
      }
      r.Fail(list_mark, "constraints",
             "the constraints give " + counts + " = " + std::to_string(total) +
                 " equations per element and node; a periodic problem needs " +
                 std::to_string(kNumControls) + ", one per control (" +
                 Join(controls) +
                 "); or form: soft for a redundant specification");
    } else if (total_in_all != extra_unknowns) {
      r.Fail(list_mark, "constraints",
             "the constraints give " +
                 (counts_in_all.empty()
                      ? std::string("no equation")
                      : counts_in_all + " = " + std::to_string(total_in_all) +
                            " equations") +
                 " in all besides those per element and node; " +
                 (period_unknown_
                      ? std::string("an unknown period (period_s: unknown) "
                                    "needs exactly 1, a phase condition that "
                                    "fixes it (type: phase)")
                      : std::string("a problem with a given period (period_s) "
                                    "has no unknown more to balance them (a "
                                    "phase condition belongs to a problem "
                                    "whose period is an unknown)")));
    } else if (!piloting) {
      r.Fail(list_mark, "constraints",
             "no constraint gives the trims a piloting condition on the "
             "attitude (roll_angle, wing_axis, heading or symmetric_flight)");
    }
  }
  // Periodicity: velocity, roll and heading modulo 360 deg, a given angular
  // velocity and the attitude it turns through, the offset.
  if (motion_ok) {
    const VectorSample x0 = laws->position.At(0.0), x1 = laws->position.At(T);
    const auto close = [](double a, double b, double scale) {
      return std::abs(a - b) <= kPeriodicTolerance * (1.0 + scale);
    };
    if (!((x1.rate - x0.rate).norm() <=
          kPeriodicTolerance * (1.0 + x0.rate.norm()))) {
      r.Fail(
          law_marks["position"], "motion.position",
          "the velocity is not periodic: x_dot(0) = " + FormatVector(x0.rate) +
              " m/s, x_dot(T) = " + FormatVector(x1.rate) +
              " m/s (T = " + FormatNumber(T, 10) + " s)");
    }
    if (offset && amplitude != 1.0) {
      // The offset of the scaled path: the departures' part scales too.
      const Eigen::Vector3d departure =
          b.departures().At(T).value - b.departures().At(0.0).value;
      *offset -= (1.0 - amplitude) * departure;
    }
    if (offset && !((x1.value - x0.value - *offset).norm() <=
                    kPeriodicTolerance * (1.0 + offset->norm()))) {
      r.Fail(top.at("offset_m").key_mark, "offset_m",
             "the path moves by x(T) - x(0) = " +
                 FormatVector(Eigen::Vector3d(x1.value - x0.value)) +
                 " m over the period, not by the offset " +
                 FormatVector(*offset) + " m");
    }
    for (const char* key : {"roll_deg", "heading_deg"}) {
      const std::optional<ScalarLaw>& law =
          std::string(key) == "roll_deg" ? laws->roll_deg : laws->heading_deg;
      if (!law) continue;
      const ScalarSample a = law->At(0.0), c = law->At(T);
      const double change = c.value - a.value;
      const double turns = std::round(change / 360.0);
      if (!close(change, 360.0 * turns, 0.0)) {
        r.Fail(law_marks[key], std::string("motion.") + key,
               "changes by " + FormatNumber(change, 10) +
                   " deg over the period, not a multiple of 360 deg: the "
                   "attitude does not close");
      } else if (!close(a.rate, c.rate, std::abs(a.rate))) {
        r.Fail(law_marks[key], std::string("motion.") + key,
               "the rate is not periodic: " + FormatNumber(a.rate, 10) +
                   " deg/s at 0, " + FormatNumber(c.rate, 10) + " deg/s at T");
      }
    }
    if (laws->omega) {
      // The attitude the given angular velocity turns through in T
      // (midpoint exponentials) must be the identity.
      constexpr int kSteps = 4096;
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      for (int k = 0; k < kSteps; ++k) {
        const Eigen::Vector3d w =
            laws->omega->At((k + 0.5) * T / kSteps).value * (T / kSteps);
        if (w.norm() > 0) {
          q = Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized())) *
              q;
        }
      }
      const double angle =
          2.0 * std::atan2(q.vec().norm(), std::abs(q.w())) / kDegree;
      if (!(angle <= 1e-3)) {
        r.Fail(law_marks["angular_velocity"], "motion.angular_velocity",
               "turns the attitude by " + FormatNumber(angle, 10) +
                   " deg over the period: the attitude does not close");
      }
    }
  }
  if (!r.ok()) {
    *error = r.ErrorText();
    return nullptr;
  }
  auto maneuver = std::make_unique<Maneuver>(
      name_, T,
      std::make_unique<FileMotion>(laws, path_prescribed,
                                   aircraft.body().gravity));
  maneuver->SetPeriodUnknown(period_unknown_);
  for (std::unique_ptr<Constraint>& c : constraints) {
    maneuver->AddConstraint(std::move(c));
  }
  maneuver->set_specification(spec);
  return maneuver;
}

bool ManeuverFile::HasDepartures() const {
  const YAML::Node motion = document_["motion"];
  if (!motion.IsMap() || !motion["position"].IsSequence()) return false;
  for (const YAML::Node& term : motion["position"]) {
    if (!term.IsMap() || term.size() != 1) continue;
    const std::string type = term.begin()->first.as<std::string>();
    if (type != "line" && type != "helix" && type != "circle") return true;
  }
  return false;
}

std::string ShippedManeuverFile(const std::string& name) {
  // Only plain names: no path outside the folder.
  if (name.empty() || name.find_first_of("/\\.") != std::string::npos) {
    return "";
  }
  // The installed (or build-tree) data, as for the aircraft files.
  const std::filesystem::path path = DataPath("maneuvers/" + name + ".yaml");
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) ? path.string() : "";
}

}  // namespace ifd
