#include "ifd/maneuvers/files/law_reader.h"

#include <cmath>
#include <filesystem>

#include "ifd/core/name_table.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"
#include "ifd/io/csv.h"

namespace ifd {
namespace {

// The scalar term types and their parameters (docs/maneuvers.md).
struct TermType {
  const char* name;
  std::vector<std::string> keys;
};

const std::vector<TermType>& ScalarTermTypes() {
  static const std::vector<TermType> types = {
      {"polynomial", {"coefficients"}},
      {"ramp", {"change"}},
      {"sinusoid", {"amplitude", "cycles", "phase_deg"}},
      {"cosine_bump", {"amplitude", "start_s", "end_s"}},
      {"quintic", {"amplitude", "start_s", "end_s"}},
      {"expression", {"value"}},
      {"table", {"file"}},
  };
  return types;
}

// The position law's own terms.
const char* const kGeometricTerms[] = {"line", "helix", "circle", "turn"};

bool IsGeometric(const std::string& type) {
  return type == "line" || type == "helix" || type == "circle" ||
         type == "turn";
}

// A required number (LawReader::Number's fallback).
const double kRequired = std::nan("");

}  // namespace

bool LawReader::ReadNumbers(const YAML::Node& node, const YAML::Mark& mark,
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

bool LawReader::ReadVector3(const YamlEntries& entries, const YAML::Mark& mark,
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

double LawReader::Number(const YamlEntries& entries, const YAML::Mark& mark,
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

bool LawReader::ReadLaw(const YAML::Node& node, const YAML::Mark& mark,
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

bool LawReader::ReadNumberOrLaw(const YamlEntry& entry, const std::string& path,
                                ScalarLaw* law) {
  if (entry.value.IsScalar()) {
    double value = 0;
    const std::string problem =
        entry.value.Tag() != "!" ? ParseYamlDouble(entry.value.Scalar(), &value)
                                 : "not a plain number";
    if (!problem.empty()) {
      r_.Fail(entry.key_mark, path,
              problem + " (a number, or a list of terms)");
      return false;
    }
    law->Add(MakePolynomial({value}));
    return true;
  }
  return ReadLaw(entry.value, entry.key_mark, path, false, false, law, nullptr);
}

// One term of a law: a mapping with one key, the term's type. `vector`: a
// term of a vector law (scalar terms then name an axis); `geometric`: the
// position law (line, helix and circle allowed).
void LawReader::ReadTerm(const YAML::Node& item, const std::string& path,
                         bool vector, bool geometric, ScalarLaw* scalar_law,
                         VectorLaw* vector_law) {
  std::vector<std::string> types;
  for (const TermType& t : ScalarTermTypes()) types.push_back(t.name);
  if (geometric)
    types.insert(types.end(), std::begin(kGeometricTerms),
                 std::end(kGeometricTerms));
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
  if (IsGeometric(type)) {
    ReadGeometricTerm(type, params, mark, p, vector_law);
    return;
  }
  std::vector<std::string> keys = FindByName(ScalarTermTypes(), type)->keys;
  if (vector) keys.push_back("axis");
  YamlEntries e;
  if (!r_.ReadMap(params, mark, p, keys, &e)) return;
  bool ok = true;
  const int axis = vector ? ReadAxis(e, mark, p, &ok) : 0;
  std::shared_ptr<const ScalarTerm> s = ReadScalarTerm(type, e, mark, p, &ok);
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

int LawReader::ReadAxis(const YamlEntries& e, const YAML::Mark& mark,
                        const std::string& p, bool* ok) {
  std::string name;
  if (!r_.ReadString(e, mark, p, "axis", &name)) {
    *ok = false;
    return 0;
  }
  const int axis = name == "x" ? 0 : name == "y" ? 1 : name == "z" ? 2 : -1;
  if (axis < 0) {
    r_.Fail(e.at("axis").key_mark, JoinKeyPath(p, "axis"),
            "must be x, y or z, got '" + name + "'");
    *ok = false;
    return 0;
  }
  return axis;
}

std::shared_ptr<const ScalarTerm> LawReader::ReadScalarTerm(
    const std::string& type, const YamlEntries& e, const YAML::Mark& mark,
    const std::string& p, bool* ok) {
  if (type == "polynomial") {
    YAML::Node c;
    std::vector<double> values;
    if (r_.Find(e, mark, p, "coefficients", &c) &&
        ReadNumbers(c, c.Mark(), JoinKeyPath(p, "coefficients"), -1, &values)) {
      return MakePolynomial(values);
    }
  } else if (type == "ramp") {
    const double change = Number(e, mark, p, "change", kRequired, ok);
    if (*ok) return MakeRamp(change, T_);
  } else if (type == "sinusoid") {
    const double a = Number(e, mark, p, "amplitude", kRequired, ok);
    const double cycles = Number(e, mark, p, "cycles", kRequired, ok);
    const double phase = Number(e, mark, p, "phase_deg", 0.0, ok);
    if (*ok) return MakeSinusoid(a, cycles, phase * kDegree, T_);
  } else if (type == "cosine_bump" || type == "quintic") {
    return ReadTransition(type, e, mark, p, ok);
  } else if (type == "expression") {
    std::string text, problem;
    if (r_.ReadString(e, mark, p, "value", &text)) {
      std::shared_ptr<const ScalarTerm> s =
          MakeExpression(text, T_, V_, &problem);
      if (s == nullptr) {
        r_.Fail(e.at("value").value.Mark(), JoinKeyPath(p, "value"), problem);
      }
      return s;
    }
  } else if (type == "table") {
    std::string file;
    if (r_.ReadString(e, mark, p, "file", &file)) {
      return ReadTable(file, e.at("file").key_mark, JoinKeyPath(p, "file"));
    }
  }
  return nullptr;
}

// cosine_bump, quintic: amplitude over [start_s, end_s] within [0, T].
std::shared_ptr<const ScalarTerm> LawReader::ReadTransition(
    const std::string& type, const YamlEntries& e, const YAML::Mark& mark,
    const std::string& p, bool* ok) {
  const double a = Number(e, mark, p, "amplitude", kRequired, ok);
  const double t0 = Number(e, mark, p, "start_s", kRequired, ok);
  const double t1 = Number(e, mark, p, "end_s", kRequired, ok);
  if (*ok && !(0.0 <= t0 && t0 < t1 && t1 <= T_)) {
    r_.Fail(mark, p,
            "needs 0 <= start_s < end_s <= T = " + FormatNumber(T_, 10) +
                " s, got start_s = " + FormatNumber(t0, 10) +
                ", end_s = " + FormatNumber(t1, 10));
    *ok = false;
  }
  if (!*ok) return nullptr;
  return type == "quintic" ? MakeQuintic(a, t0, t1) : MakeCosineBump(a, t0, t1);
}

std::shared_ptr<const ScalarTerm> LawReader::ReadTable(
    const std::string& file, const YAML::Mark& mark, const std::string& path) {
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

void LawReader::ReadGeometricTerm(const std::string& type,
                                  const YAML::Node& params,
                                  const YAML::Mark& mark, const std::string& p,
                                  VectorLaw* law) {
  if (type == "line") {
    ReadLine(params, mark, p, law);
  } else if (type == "helix") {
    ReadHelix(params, mark, p, law);
  } else if (type == "turn") {
    ReadTurn(params, mark, p, law);
  } else {
    ReadCircle(params, mark, p, law);
  }
}

// line: start_m + velocity t, the velocity given or V along a direction.
void LawReader::ReadLine(const YAML::Node& params, const YAML::Mark& mark,
                         const std::string& p, VectorLaw* law) {
  YamlEntries e;
  if (!r_.ReadMap(params, mark, p, {"velocity_m_s", "direction", "start_m"},
                  &e)) {
    return;
  }
  bool ok = true;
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
}

void LawReader::ReadHelix(const YAML::Node& params, const YAML::Mark& mark,
                          const std::string& p, VectorLaw* law) {
  YamlEntries e;
  if (!r_.ReadMap(params, mark, p,
                  {"radius_m", "pitch_m", "turns", "phase_deg"}, &e)) {
    return;
  }
  bool ok = true;
  const double radius = Number(e, mark, p, "radius_m", kRequired, &ok);
  const double pitch = Number(e, mark, p, "pitch_m", kRequired, &ok);
  const double turns = Number(e, mark, p, "turns", 1.0, &ok);
  const double phase = Number(e, mark, p, "phase_deg", 0.0, &ok);
  if (ok) law->Add(MakeHelix(radius, pitch, turns, phase * kDegree, T_));
}

void LawReader::ReadCircle(const YAML::Node& params, const YAML::Mark& mark,
                           const std::string& p, VectorLaw* law) {
  YamlEntries e;
  if (!r_.ReadMap(params, mark, p, {"radius_m", "turns", "direction"}, &e)) {
    return;
  }
  bool ok = true;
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
  const double radius = Number(e, mark, p, "radius_m",
                               V_ * T_ / (2.0 * kPi * std::abs(turns)), &ok);
  if (ok) {
    law->Add(MakeCircle(radius, turns, direction == "right" ? 1 : -1, T_));
  }
}

// turn: a level turn at V between straight legs (MakeTurn).
void LawReader::ReadTurn(const YAML::Node& params, const YAML::Mark& mark,
                         const std::string& p, VectorLaw* law) {
  YamlEntries e;
  if (!r_.ReadMap(params, mark, p,
                  {"change_deg", "start_s", "end_s", "entry_s"}, &e)) {
    return;
  }
  bool ok = true;
  const double change = Number(e, mark, p, "change_deg", kRequired, &ok);
  const double t0 = Number(e, mark, p, "start_s", kRequired, &ok);
  const double t1 = Number(e, mark, p, "end_s", kRequired, &ok);
  const double entry = Number(e, mark, p, "entry_s", kRequired, &ok);
  if (!ok) return;
  if (!(change != 0.0)) {
    r_.Fail(mark, JoinKeyPath(p, "change_deg"), "must not be zero");
  } else if (!(t0 >= 0 && t0 < t1 && t1 <= T_)) {
    r_.Fail(mark, p,
            "needs 0 <= start_s < end_s <= T = " + FormatNumber(T_, 10) +
                ", got " + FormatNumber(t0, 10) + " and " +
                FormatNumber(t1, 10));
  } else if (!(entry > 0 && 2 * entry <= t1 - t0)) {
    r_.Fail(mark, JoinKeyPath(p, "entry_s"),
            "must be in (0, (end_s - start_s) / 2], got " +
                FormatNumber(entry, 10));
  } else if (!(V_ > 0)) {
    r_.Fail(mark, p, "needs a positive speed_m_s, its speed");
  } else {
    law->Add(MakeTurn(change * kDegree, t0, t1, entry, V_));
  }
}

}  // namespace ifd
