// Aircraft data files (YAML). The format is documented key by key at the top
// of data/aircraft/a4d.yaml:
//
//   name: <string>
//   mass_kg: <number>
//   inertia_kg_m2: {Ixx: , Iyy: , Izz: , Ixz: }
//   geometry: {wing_area_m2: , span_m: , chord_m: }
//   thrust: {max_thrust_N: }
//   flight_condition: {altitude_m: , airspeed_m_s: , density_kg_m3: }
//   coefficients: {CL0: , CLa: , ... the 23 LinearAeroCoefficients}
//
// Every key is required and no other key is accepted. All problems found in
// a file are reported together, one per line, each as
//   <source>:<line>: <full.key.path>: <problem>
// (the line is omitted where the input has no position). yaml-cpp exceptions
// are caught here and never leave this file. On failure *aircraft is left
// untouched; on success *error is left untouched.
#include "src/aircraft.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "Eigen/Eigenvalues"
#include "glog/logging.h"
#include "yaml-cpp/yaml.h"

namespace ifd {
namespace {

constexpr double kMinAltitude = 0.0;      // ISA troposphere [m]
constexpr double kMaxAltitude = 11000.0;  // [m]

// A coefficient's key in the file and its member in LinearAeroCoefficients.
struct CoefficientKey {
  const char* name;
  double LinearAeroCoefficients::*member;
};

constexpr CoefficientKey kCoefficientKeys[] = {
    {"CL0", &LinearAeroCoefficients::CL0},
    {"CLa", &LinearAeroCoefficients::CLa},
    {"CLde", &LinearAeroCoefficients::CLde},
    {"CD0", &LinearAeroCoefficients::CD0},
    {"K", &LinearAeroCoefficients::K},
    {"CYb", &LinearAeroCoefficients::CYb},
    {"CYda", &LinearAeroCoefficients::CYda},
    {"CYdr", &LinearAeroCoefficients::CYdr},
    {"Clb", &LinearAeroCoefficients::Clb},
    {"Clp", &LinearAeroCoefficients::Clp},
    {"Clr", &LinearAeroCoefficients::Clr},
    {"Clda", &LinearAeroCoefficients::Clda},
    {"Cldr", &LinearAeroCoefficients::Cldr},
    {"Cm0", &LinearAeroCoefficients::Cm0},
    {"Cma", &LinearAeroCoefficients::Cma},
    {"Cmq", &LinearAeroCoefficients::Cmq},
    {"Cmad", &LinearAeroCoefficients::Cmad},
    {"Cmde", &LinearAeroCoefficients::Cmde},
    {"Cnb", &LinearAeroCoefficients::Cnb},
    {"Cnp", &LinearAeroCoefficients::Cnp},
    {"Cnr", &LinearAeroCoefficients::Cnr},
    {"Cnda", &LinearAeroCoefficients::Cnda},
    {"Cndr", &LinearAeroCoefficients::Cndr},
};
static_assert(sizeof(LinearAeroCoefficients) ==
                  sizeof(kCoefficientKeys) / sizeof(kCoefficientKeys[0]) *
                      sizeof(double),
              "every LinearAeroCoefficients member needs a key in the file");

std::string JoinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

const char* NodeKind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "an undefined node";
}

// Parses a YAML plain scalar as a double, locale-independently. Accepts the
// decimal forms of the YAML 1.2 core schema with an optional sign; reports
// the special values (.inf, .nan and the C spellings nan, inf) as
// non-finite. Returns an empty string on success, otherwise the problem.
std::string ParseDouble(const std::string& text, double* value) {
  static const char* const kSpecial[] = {".inf", ".Inf", ".INF",
                                         ".nan", ".NaN", ".NAN"};
  const bool has_sign = !text.empty() && (text[0] == '+' || text[0] == '-');
  const std::string unsigned_text = has_sign ? text.substr(1) : text;
  for (const char* special : kSpecial) {
    if (unsigned_text == special) return "non-finite value '" + text + "'";
  }
  // std::from_chars takes a leading '-' but no '+'.
  if (!unsigned_text.empty() &&
      (unsigned_text[0] == '+' || unsigned_text[0] == '-')) {
    return "value '" + text + "' is not a number";
  }
  const std::string digits =
      (has_sign && text[0] == '+') ? unsigned_text : text;
  const char* const end = digits.data() + digits.size();
  double parsed = 0.0;
  const std::from_chars_result result =
      std::from_chars(digits.data(), end, parsed, std::chars_format::general);
  if (result.ec == std::errc::result_out_of_range) {
    return "value '" + text + "' is out of the range of a double";
  }
  if (result.ec != std::errc() || result.ptr != end) {
    return "value '" + text + "' is not a number";
  }
  if (!std::isfinite(parsed)) return "non-finite value '" + text + "'";
  *value = parsed;
  return "";
}

// A mapping's entries by key: where the key is written and its value.
struct Entry {
  YAML::Mark key_mark;
  YAML::Node value;
};
using Entries = std::map<std::string, Entry>;

// Reads one aircraft document and collects every problem it finds.
class AircraftReader {
 public:
  explicit AircraftReader(std::string source) : source_(std::move(source)) {}

  const std::vector<std::string>& errors() const { return errors_; }

  void Fail(const YAML::Mark& mark, const std::string& path,
            const std::string& problem) {
    std::string message = source_;
    if (!mark.is_null()) message += ":" + std::to_string(mark.line + 1);
    message += ": ";
    if (!path.empty()) message += path + ": ";
    message += problem;
    errors_.push_back(std::move(message));
  }

  // The entries of the mapping `node` (at `path`; empty for the top level),
  // by key. Reports a node that is not a mapping, keys that are not plain
  // names, duplicate keys and keys outside `allowed`. Returns false if
  // `node` is not a mapping.
  bool ReadMap(const YAML::Node& node, const YAML::Mark& mark,
               const std::string& path, const std::vector<std::string>& allowed,
               Entries* entries) {
    if (!node.IsMap()) {
      Fail(mark, path,
           std::string(path.empty() ? "the document" : "the value") +
               " must be a mapping of keys, got " + NodeKind(node));
      return false;
    }
    for (YAML::const_iterator it = node.begin(); it != node.end(); ++it) {
      // *it is a temporary (key, value) pair: keep copies (cheap handles),
      // never references into it.
      const YAML::Node key_node = it->first;
      const YAML::Node value_node = it->second;
      if (!key_node.IsScalar()) {
        Fail(key_node.Mark(), path,
             std::string("a key must be a plain name, got ") +
                 NodeKind(key_node));
        continue;
      }
      const std::string key = key_node.Scalar();
      const std::string key_path = JoinPath(path, key);
      bool known = false;
      for (const std::string& name : allowed) known = known || name == key;
      if (!known) {
        std::string expected;
        for (const std::string& name : allowed) {
          expected += (expected.empty() ? "" : ", ") + name;
        }
        Fail(key_node.Mark(), key_path,
             "unknown key (expected one of: " + expected + ")");
        continue;
      }
      if (!entries->emplace(key, Entry{key_node.Mark(), value_node}).second) {
        Fail(key_node.Mark(), key_path, "duplicate key");
      }
    }
    return true;
  }

  // Looks up `key` in `entries` of the mapping at `path` (written at
  // `map_mark`); reports it missing. Sets *key_mark, if given, to where the
  // key is written.
  bool Find(const Entries& entries, const YAML::Mark& map_mark,
            const std::string& path, const std::string& key, YAML::Node* node,
            YAML::Mark* key_mark = nullptr) {
    const auto it = entries.find(key);
    if (it == entries.end()) {
      Fail(map_mark, JoinPath(path, key), "missing key");
      return false;
    }
    *node = it->second.value;
    if (key_mark != nullptr) *key_mark = it->second.key_mark;
    return true;
  }

  // Reads the finite number at `key` of the mapping at `path`.
  bool ReadNumber(const Entries& entries, const YAML::Mark& map_mark,
                  const std::string& path, const std::string& key,
                  double* value, YAML::Mark* value_mark) {
    YAML::Node node;
    if (!Find(entries, map_mark, path, key, &node)) return false;
    const std::string key_path = JoinPath(path, key);
    *value_mark = node.Mark();
    if (node.IsNull()) {
      Fail(node.Mark(), key_path, "has no value (a number is required)");
      return false;
    }
    if (!node.IsScalar()) {
      Fail(node.Mark(), key_path,
           std::string("must be a number, got ") + NodeKind(node));
      return false;
    }
    // "?" is a plain scalar; "!" a quoted one. Explicit numeric tags are
    // accepted, anything else (e.g. a quoted "7973.26") is an error.
    const std::string& tag = node.Tag();
    if (tag != "?" && tag != "tag:yaml.org,2002:float" &&
        tag != "tag:yaml.org,2002:int") {
      Fail(node.Mark(), key_path,
           "must be a plain number, got the " +
               std::string(tag == "!" ? "quoted string" : "tagged scalar") +
               " '" + node.Scalar() + "'");
      return false;
    }
    const std::string problem = ParseDouble(node.Scalar(), value);
    if (!problem.empty()) {
      Fail(node.Mark(), key_path, problem + " (a finite number is required)");
      return false;
    }
    return true;
  }

  // A number that must lie in (lower, inf) if strict, else [lower, inf).
  void ReadBounded(const Entries& entries, const YAML::Mark& map_mark,
                   const std::string& path, const std::string& key,
                   double lower, bool strict, double* value) {
    YAML::Mark mark;
    double read = 0.0;
    if (!ReadNumber(entries, map_mark, path, key, &read, &mark)) return;
    const bool ok = strict ? read > lower : read >= lower;
    if (!ok) {
      Fail(mark, JoinPath(path, key),
           std::string(strict ? "must be > " : "must be >= ") +
               FormatNumber(lower) + ", got " + FormatNumber(read));
      return;
    }
    *value = read;
  }

  // Reads the nested mapping `key` of the top level, whose keys must be
  // `allowed`. Sets *mark to where `key` is written.
  bool ReadSection(const Entries& root, const YAML::Mark& root_mark,
                   const std::string& key,
                   const std::vector<std::string>& allowed, Entries* entries,
                   YAML::Mark* mark) {
    // Problems of the section as a whole are reported at its key's line.
    YAML::Node node;
    if (!Find(root, root_mark, "", key, &node, mark)) return false;
    // An empty section ("thrust:" and nothing under it) has all keys missing.
    if (node.IsNull()) return true;
    return ReadMap(node, *mark, key, allowed, entries);
  }

  bool Read(const YAML::Node& document, AircraftData* aircraft) {
    Entries root;
    const YAML::Mark root_mark = YAML::Mark::null_mark();
    if (!ReadMap(document, document.Mark(), "",
                 {"name", "mass_kg", "inertia_kg_m2", "geometry", "thrust",
                  "flight_condition", "coefficients"},
                 &root)) {
      return false;
    }

    // name
    YAML::Node name;
    if (Find(root, root_mark, "", "name", &name)) {
      if (!name.IsScalar() || name.Scalar().empty()) {
        Fail(name.Mark(), "name", "must be a non-empty string");
      } else {
        aircraft->name = name.Scalar();
      }
    }

    // mass_kg
    ReadBounded(root, root_mark, "", "mass_kg", 0.0, /*strict=*/true,
                &aircraft->mass);

    // inertia_kg_m2
    {
      Entries entries;
      YAML::Mark mark;
      if (ReadSection(root, root_mark, "inertia_kg_m2",
                      {"Ixx", "Iyy", "Izz", "Ixz"}, &entries, &mark)) {
        const char* const kKeys[] = {"Ixx", "Iyy", "Izz", "Ixz"};
        double values[4] = {0, 0, 0, 0};
        bool all_read = true;
        for (int k = 0; k < 4; ++k) {
          YAML::Mark value_mark;
          all_read &= ReadNumber(entries, mark, "inertia_kg_m2", kKeys[k],
                                 &values[k], &value_mark);
        }
        if (all_read) {
          Eigen::Matrix3d inertia;
          inertia << values[0], 0.0, -values[3],  //
              0.0, values[1], 0.0,                //
              -values[3], 0.0, values[2];
          const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
              inertia, Eigen::EigenvaluesOnly);
          const Eigen::Vector3d eigenvalues = solver.eigenvalues();
          if (solver.info() != Eigen::Success ||
              !(eigenvalues.minCoeff() > 0)) {
            Fail(mark, "inertia_kg_m2",
                 "the inertia matrix J_bar = [[Ixx, 0, -Ixz], [0, Iyy, 0], "
                 "[-Ixz, 0, Izz]] is not positive definite (eigenvalues " +
                     FormatNumber(eigenvalues[0]) + ", " +
                     FormatNumber(eigenvalues[1]) + ", " +
                     FormatNumber(eigenvalues[2]) +
                     " kg m^2; it needs Ixx, Iyy, Izz > 0 and "
                     "Ixz^2 < Ixx Izz)");
          } else {
            aircraft->inertia = inertia;
          }
        }
      }
    }

    // geometry
    {
      Entries entries;
      YAML::Mark mark;
      if (ReadSection(root, root_mark, "geometry",
                      {"wing_area_m2", "span_m", "chord_m"}, &entries, &mark)) {
        ReadBounded(entries, mark, "geometry", "wing_area_m2", 0.0, true,
                    &aircraft->wing_area);
        ReadBounded(entries, mark, "geometry", "span_m", 0.0, true,
                    &aircraft->span);
        ReadBounded(entries, mark, "geometry", "chord_m", 0.0, true,
                    &aircraft->chord);
      }
    }

    // thrust
    {
      Entries entries;
      YAML::Mark mark;
      if (ReadSection(root, root_mark, "thrust", {"max_thrust_N"}, &entries,
                      &mark)) {
        ReadBounded(entries, mark, "thrust", "max_thrust_N", 0.0,
                    /*strict=*/false, &aircraft->max_thrust);
      }
    }

    // flight_condition
    {
      Entries entries;
      YAML::Mark mark;
      if (ReadSection(root, root_mark, "flight_condition",
                      {"altitude_m", "airspeed_m_s", "density_kg_m3"}, &entries,
                      &mark)) {
        double altitude = 0.0;
        YAML::Mark altitude_mark;
        if (ReadNumber(entries, mark, "flight_condition", "altitude_m",
                       &altitude, &altitude_mark)) {
          if (!(altitude >= kMinAltitude && altitude <= kMaxAltitude)) {
            Fail(altitude_mark, "flight_condition.altitude_m",
                 "must be within " + FormatNumber(kMinAltitude) + ".." +
                     FormatNumber(kMaxAltitude) +
                     " m (the ISA troposphere), got " + FormatNumber(altitude));
          } else {
            aircraft->altitude = altitude;
          }
        }
        ReadBounded(entries, mark, "flight_condition", "airspeed_m_s", 0.0,
                    true, &aircraft->airspeed);
        ReadBounded(entries, mark, "flight_condition", "density_kg_m3", 0.0,
                    true, &aircraft->density);
      }
    }

    // coefficients
    {
      std::vector<std::string> names;
      for (const CoefficientKey& key : kCoefficientKeys) {
        names.push_back(key.name);
      }
      Entries entries;
      YAML::Mark mark;
      if (ReadSection(root, root_mark, "coefficients", names, &entries,
                      &mark)) {
        for (const CoefficientKey& key : kCoefficientKeys) {
          YAML::Mark value_mark;
          ReadNumber(entries, mark, "coefficients", key.name,
                     &(aircraft->coefficients.*key.member), &value_mark);
        }
      }
    }
    return errors_.empty();
  }

 private:
  std::string source_;
  std::vector<std::string> errors_;
};

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) {
    if (!text.empty()) text += "\n";
    text += line;
  }
  return text;
}

}  // namespace

bool ParseAircraft(const std::string& yaml_text, const std::string& source,
                   AircraftData* aircraft, std::string* error) {
  CHECK(aircraft != nullptr);
  CHECK(error != nullptr);
  try {
    YAML::Node document;
    try {
      document = YAML::Load(yaml_text);
    } catch (const YAML::ParserException& e) {
      std::string message = source;
      if (!e.mark.is_null()) {
        message += ":" + std::to_string(e.mark.line + 1) + ":" +
                   std::to_string(e.mark.column + 1);
      }
      *error = message + ": YAML syntax error: " + e.msg;
      return false;
    }
    AircraftReader reader(source);
    AircraftData data;
    if (!reader.Read(document, &data)) {
      *error = JoinLines(reader.errors());
      return false;
    }
    *aircraft = std::move(data);
    return true;
  } catch (const YAML::Exception& e) {
    *error = source + ": cannot read the aircraft data: " + e.what();
  } catch (const std::exception& e) {
    *error = source + ": cannot read the aircraft data: " + e.what();
  } catch (...) {
    *error = source + ": cannot read the aircraft data: unknown error";
  }
  return false;
}

bool LoadAircraft(const std::string& path, AircraftData* aircraft,
                  std::string* error) {
  CHECK(aircraft != nullptr);
  CHECK(error != nullptr);
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec && status.type() != std::filesystem::file_type::not_found) {
    *error = path + ": cannot open the aircraft file: " + ec.message();
    return false;
  }
  if (!std::filesystem::exists(status)) {
    *error = path + ": cannot open the aircraft file: no such file";
    return false;
  }
  if (!std::filesystem::is_regular_file(status)) {
    *error = path + ": cannot open the aircraft file: not a regular file";
    return false;
  }
  std::ifstream file(path, std::ios::in | std::ios::binary);
  if (!file) {
    *error = path + ": cannot open the aircraft file: " + std::strerror(errno);
    return false;
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad() || text.fail()) {
    *error = path + ": cannot read the aircraft file";
    return false;
  }
  return ParseAircraft(text.str(), path, aircraft, error);
}

}  // namespace ifd
